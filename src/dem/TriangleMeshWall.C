#include "TriangleMeshWall.H"

#include "InputError.H"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

namespace dem
{

namespace
{

// Binary STL layout: an 80-byte header, a little-endian uint32 facet count,
// then per facet 12 little-endian floats (normal, three corners) and a
// uint16 attribute word.
constexpr std::size_t binaryHeaderBytes = 80;
constexpr std::size_t binaryPreambleBytes = binaryHeaderBytes + 4;
constexpr std::size_t binaryFacetBytes = 50;

static_assert
(
    std::numeric_limits<float>::is_iec559 && sizeof(float) == 4,
    "binary STL stores IEEE-754 single precision floats"
);

std::string formatNumber(double value)
{
    std::ostringstream text;
    text.imbue(std::locale::classic());
    text << std::setprecision(std::numeric_limits<double>::max_digits10)
        << value;
    return text.str();
}

std::string readWholeFile(const std::string& fileName)
{
    std::error_code error;
    const bool isFile = std::filesystem::is_regular_file(fileName, error);
    const std::uintmax_t size =
        isFile ? std::filesystem::file_size(fileName, error) : 0;
    std::ifstream file(fileName, std::ios::binary);
    if (!isFile || error || !file)
    {
        throw InputError
        (
            fileName, "file",
            "cannot open the file for reading (missing, not a regular file, "
            "or not readable)"
        );
    }
    std::string bytes(std::size_t(size), '\0');
    file.read(bytes.data(), std::streamsize(size));
    if (!file)
    {
        throw InputError(fileName, "file", "read error");
    }
    return bytes;
}

// Byte-wise little-endian coding, so the format does not depend on the host.
std::uint32_t getUint32(const char* bytes)
{
    const auto* u = reinterpret_cast<const unsigned char*>(bytes);
    return std::uint32_t(u[0]) | std::uint32_t(u[1]) << 8
        | std::uint32_t(u[2]) << 16 | std::uint32_t(u[3]) << 24;
}

void putUint32(std::uint32_t value, char* bytes)
{
    for (int i = 0; i < 4; ++i)
    {
        bytes[i] = char((value >> 8*i) & 0xffu);
    }
}

double getFloat(const char* bytes)
{
    const std::uint32_t bits = getUint32(bytes);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

void putVec3AsFloats(const Vec3& v, char* bytes)
{
    for (int i = 0; i < 3; ++i)
    {
        const float value = float(v[i]);
        std::uint32_t bits;
        std::memcpy(&bits, &value, sizeof bits);
        putUint32(bits, bytes + 4*i);
    }
}

bool equalsIgnoringCase(std::string_view text, std::string_view lowerCase)
{
    return text.size() == lowerCase.size()
        && std::equal
        (
            text.begin(), text.end(), lowerCase.begin(),
            [](char t, char k)
            {
                return std::tolower(static_cast<unsigned char>(t)) == k;
            }
        );
}

bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v'
        || c == '\f';
}

bool startsWithSolid(const std::string& bytes)
{
    std::size_t begin = 0;
    while (begin < bytes.size() && isBlank(bytes[begin]))
    {
        ++begin;
    }
    return equalsIgnoringCase
    (
        std::string_view(bytes).substr(begin, 5), "solid"
    );
}

// A token quoted for an error message: shortened, and with unprintable
// bytes (binary garbage) replaced, so the message stays readable.
std::string quoted(std::string_view token)
{
    if (token.empty())
    {
        return "end of file";
    }
    constexpr std::size_t longest = 32;
    std::string text(token.substr(0, longest));
    for (char& c : text)
    {
        if (!std::isprint(static_cast<unsigned char>(c)))
        {
            c = '?';
        }
    }
    return "'" + text + (token.size() > longest ? "...'" : "'");
}

// Whitespace-separated tokens of ASCII STL text, with their line numbers.
class StlTokenizer
{
public:

    explicit StlTokenizer(const std::string& text)
    :
        text_(text)
    {}

    // The next token, or an empty view at the end of the text. At the end,
    // tokenLine() stays at the last token, the line an error is about.
    std::string_view next()
    {
        while (pos_ < text_.size() && isBlank(text_[pos_]))
        {
            line_ += text_[pos_] == '\n';
            ++pos_;
        }
        if (pos_ < text_.size())
        {
            tokenLine_ = line_;
        }
        const std::size_t begin = pos_;
        while (pos_ < text_.size() && !isBlank(text_[pos_]))
        {
            ++pos_;
        }
        return std::string_view(text_).substr(begin, pos_ - begin);
    }

    // Skips the rest of the line: the free-form name after solid/endsolid.
    void skipRestOfLine()
    {
        while (pos_ < text_.size() && text_[pos_] != '\n')
        {
            ++pos_;
        }
    }

    int tokenLine() const { return tokenLine_; }

private:

    const std::string& text_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int tokenLine_ = 1;
};

// ASCII STL:  solid name / facet normal n n n / outer loop / vertex x y z
// (three times) / endloop / endfacet / ... / endsolid name. Keywords are
// matched ignoring case, and several solids may follow each other, as some
// exporters write.
class AsciiStlReader
{
public:

    AsciiStlReader(const std::string& fileName, const std::string& text)
    :
        fileName_(fileName),
        tokens_(text)
    {}

    // The corners of all facets, three per facet.
    std::vector<Vec3> corners()
    {
        std::vector<Vec3> result;
        expect("solid");
        tokens_.skipRestOfLine();
        for (;;)
        {
            const std::string_view word = tokens_.next();
            if (equalsIgnoringCase(word, "facet"))
            {
                expect("normal");
                // Stored normals are ignored (exporters write zeros, NaN or
                // stale values); the normal is recomputed from the corners.
                readPoint(false);
                expect("outer");
                expect("loop");
                for (int corner = 0; corner < 3; ++corner)
                {
                    expect("vertex");
                    result.push_back(readPoint(true));
                }
                expect("endloop");
                expect("endfacet");
            }
            else if (equalsIgnoringCase(word, "endsolid"))
            {
                tokens_.skipRestOfLine();
                const std::string_view after = tokens_.next();
                if (after.empty())
                {
                    return result;
                }
                if (!equalsIgnoringCase(after, "solid"))
                {
                    fail
                    (
                        "expected 'solid' or the end of the file after "
                        "'endsolid', found " + quoted(after)
                    );
                }
                tokens_.skipRestOfLine();
            }
            else
            {
                fail("expected 'facet' or 'endsolid', found " + quoted(word));
            }
        }
    }

private:

    [[noreturn]] void fail(const std::string& what) const
    {
        throw InputError
        (
            fileName_, "line " + std::to_string(tokens_.tokenLine()),
            "malformed ASCII STL: " + what
        );
    }

    void expect(std::string_view keyword)
    {
        const std::string_view word = tokens_.next();
        if (!equalsIgnoringCase(word, keyword))
        {
            fail
            (
                "expected '" + std::string(keyword) + "', found "
              + quoted(word)
            );
        }
    }

    double readNumber(bool mustBeFinite)
    {
        const std::string_view word = tokens_.next();
        // from_chars is locale-independent but rejects a leading '+'.
        const std::string_view digits =
            word.substr(!word.empty() && word.front() == '+');
        double value = 0;
        const char* end = digits.data() + digits.size();
        const auto [stop, error] = std::from_chars(digits.data(), end, value);
        if (digits.empty() || error != std::errc() || stop != end)
        {
            fail("expected a number, found " + quoted(word));
        }
        if (mustBeFinite && !std::isfinite(value))
        {
            fail("vertex coordinate " + quoted(word) + " is not finite");
        }
        return value;
    }

    Vec3 readPoint(bool mustBeFinite)
    {
        const double x = readNumber(mustBeFinite);
        const double y = readNumber(mustBeFinite);
        const double z = readNumber(mustBeFinite);
        return Vec3(x, y, z);
    }

    const std::string& fileName_;
    StlTokenizer tokens_;
};

std::vector<Vec3> readBinaryCorners
(
    const std::string& fileName, const std::string& bytes, std::size_t nFacets
)
{
    std::vector<Vec3> corners;
    corners.reserve(3*nFacets);
    for (std::size_t facet = 0; facet < nFacets; ++facet)
    {
        // The stored normal (first 12 bytes) is skipped, as in ASCII files.
        const char* record =
            bytes.data() + binaryPreambleBytes + facet*binaryFacetBytes + 12;
        for (int corner = 0; corner < 3; ++corner)
        {
            const char* xyz = record + 12*corner;
            const Vec3 p(getFloat(xyz), getFloat(xyz + 4), getFloat(xyz + 8));
            if (!p.allFinite())
            {
                throw InputError
                (
                    fileName, "facet " + std::to_string(facet),
                    "corner " + std::to_string(corner) + " is not finite"
                );
            }
            corners.push_back(p);
        }
    }
    return corners;
}

// Binary if the file size is exactly what the header's facet count
// announces. This accepts binary files whose header starts with "solid"
// (several exporters write that), and cannot take an ASCII file for binary:
// there bytes 80-83 are text characters (each >= 0x09), which would announce
// over 1.5e8 facets, i.e. a file of more than 7 GB.
std::vector<Vec3> readCorners
(
    const std::string& fileName, const std::string& bytes
)
{
    const bool hasPreamble = bytes.size() >= binaryPreambleBytes;
    const std::uint64_t announced =
        hasPreamble ? getUint32(bytes.data() + binaryHeaderBytes) : 0;
    const std::uint64_t binarySize =
        binaryPreambleBytes + binaryFacetBytes*announced;
    if (hasPreamble && bytes.size() == binarySize)
    {
        return readBinaryCorners(fileName, bytes, announced);
    }

    const std::string binaryMismatch = hasPreamble
      ? "as binary STL its header announces " + std::to_string(announced)
        + " facets, i.e. 84 + 50*" + std::to_string(announced) + " = "
        + std::to_string(binarySize) + " bytes, but the file has "
        + std::to_string(bytes.size()) + " bytes"
      : "it has " + std::to_string(bytes.size())
        + " bytes, fewer than the 84 of a binary STL header";
    if (!startsWithSolid(bytes))
    {
        throw InputError
        (
            fileName, "file",
            "neither ASCII STL (does not start with 'solid') nor binary STL: "
          + binaryMismatch + " (truncated, or not an STL file)"
        );
    }
    // Text never holds NUL bytes; binary STL nearly always does (zero
    // attribute words, zero coordinates). So this is a binary file whose
    // header starts with "solid", with a wrong size.
    if (bytes.find('\0') != std::string::npos)
    {
        throw InputError
        (
            fileName, "file",
            "starts with 'solid' but holds binary data, and "
          + binaryMismatch + " (truncated binary STL?)"
        );
    }
    return AsciiStlReader(fileName, bytes).corners();
}

// Merges vertices closer than 1e-12 of the bounding-box diagonal into the
// first of them and renumbers the triangles: exact duplicates in practice
// (STL stores each facet's corners), while the tolerance absorbs exporters
// that round the same corner differently in neighbouring facets.
void mergeDuplicateVertices
(
    std::vector<Vec3>& vertices,
    std::vector<TriangleMeshWall::Triangle>& triangles
)
{
    if (vertices.empty())
    {
        return;
    }
    Vec3 low = vertices.front();
    Vec3 high = vertices.front();
    for (const Vec3& p : vertices)
    {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
    }
    const double tolerance = 1e-12*(high - low).norm();

    // Hash cells 4 tolerances wide: the vertices within tolerance of p lie
    // in the cells that p's tolerance box overlaps, usually one or two.
    // Cells are counted from `low`, which keeps the cell indices in range.
    const double cellSize = tolerance > 0 ? 4*tolerance : 1;
    using Cell = std::array<std::int64_t, 3>;
    struct CellHash
    {
        // Unsigned, so that the mixing products may wrap around.
        std::size_t operator()(const Cell& cell) const
        {
            return std::hash<std::uint64_t>()
            (
                std::uint64_t(cell[0])*73856093u
              ^ std::uint64_t(cell[1])*19349663u
              ^ std::uint64_t(cell[2])*83492791u
            );
        }
    };
    auto cellIndex = [&](double coordinate, int axis)
    {
        return std::int64_t(std::floor((coordinate - low[axis])/cellSize));
    };

    // Kept vertices of each cell as a linked list: head in the map, then
    // nextInCell.
    std::vector<Vec3> kept;
    std::unordered_map<Cell, int, CellHash> firstInCell;
    firstInCell.reserve(vertices.size());
    std::vector<int> nextInCell;

    auto findNear = [&](const Vec3& p)
    {
        Cell from;
        Cell to;
        for (int axis = 0; axis < 3; ++axis)
        {
            from[axis] = cellIndex(p[axis] - tolerance, axis);
            to[axis] = cellIndex(p[axis] + tolerance, axis);
        }
        Cell cell;
        for (cell[0] = from[0]; cell[0] <= to[0]; ++cell[0])
        {
            for (cell[1] = from[1]; cell[1] <= to[1]; ++cell[1])
            {
                for (cell[2] = from[2]; cell[2] <= to[2]; ++cell[2])
                {
                    const auto head = firstInCell.find(cell);
                    if (head == firstInCell.end())
                    {
                        continue;
                    }
                    for (int v = head->second; v >= 0; v = nextInCell[v])
                    {
                        if ((kept[v] - p).norm() <= tolerance)
                        {
                            return v;
                        }
                    }
                }
            }
        }
        return -1;
    };

    std::vector<int> newIndex(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i)
    {
        const Vec3& p = vertices[i];
        int vertex = findNear(p);
        if (vertex < 0)
        {
            vertex = int(kept.size());
            kept.push_back(p);
            const Cell own
            {
                cellIndex(p[0], 0), cellIndex(p[1], 1), cellIndex(p[2], 2)
            };
            const auto [head, isNew] = firstInCell.try_emplace(own, vertex);
            nextInCell.push_back(isNew ? -1 : head->second);
            head->second = vertex;
        }
        newIndex[i] = vertex;
    }

    vertices = std::move(kept);
    for (TriangleMeshWall::Triangle& triangle : triangles)
    {
        for (int& index : triangle)
        {
            index = newIndex[index];
        }
    }
}

// Zero area in floating point: height below 1e-10 of the longest edge.
// Such a sliver has no usable normal, and dropping it leaves a gap far
// narrower than any particle. Repeated vertices give exactly zero.
bool hasZeroArea(const Vec3& a, const Vec3& b, const Vec3& c)
{
    const double longestSquared = std::max
    (
        {(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()}
    );
    return (b - a).cross(c - a).norm() <= 1e-10*longestSquared;
}

// Ericson, Real-Time Collision Detection, 5.1.5, written with ap = p - a and
// the edges ab, ac, as the packed triangles store them. The signs of the
// dot products d1..d6 and of the barycentric numerators va, vb, vc tell in
// which Voronoi region (vertex, edge or face) p lies; the result point is
// relative to a.
TriangleClosestPoint closestPointFromA
(
    const Vec3& ap, const Vec3& ab, const Vec3& ac
)
{
    using Feature = TriangleFeature;
    const double d1 = ab.dot(ap);
    const double d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
    {
        return {Vec3::Zero(), Feature::vertex, 0};              // a
    }

    const Vec3 bp = ap - ab;
    const double d3 = ab.dot(bp);
    const double d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
    {
        return {ab, Feature::vertex, 1};                        // b
    }

    const double vc = d1*d4 - d3*d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
    {
        // d1 - d3 = |ab|^2 > 0
        return {(d1/(d1 - d3))*ab, Feature::edge, 0};           // ab
    }

    const Vec3 cp = ap - ac;
    const double d5 = ab.dot(cp);
    const double d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
    {
        return {ac, Feature::vertex, 2};                        // c
    }

    const double vb = d5*d2 - d1*d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
    {
        // d2 - d6 = |ac|^2 > 0
        return {(d2/(d2 - d6))*ac, Feature::edge, 2};           // ca
    }

    const double va = d3*d6 - d5*d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    {
        // (d4 - d3) + (d5 - d6) = |bc|^2 > 0
        const double w = (d4 - d3)/((d4 - d3) + (d5 - d6));
        return {ab + w*(ac - ab), Feature::edge, 1};            // bc
    }

    const double scale = 1/(va + vb + vc);
    return {(vb*scale)*ab + (vc*scale)*ac, Feature::face, 0};
}

[[noreturn]] void throwBadRadius(double radius, double maxRadius)
{
    if (maxRadius == 0)
    {
        throw std::logic_error
        (
            "TriangleMeshWall::findTouches called before prepare()"
        );
    }
    throw std::invalid_argument
    (
        "TriangleMeshWall::findTouches: radius " + formatNumber(radius)
      + " is not in (0, " + formatNumber(maxRadius)
      + "], the range prepare() was called for"
    );
}

} // namespace


TriangleMeshWall TriangleMeshWall::readStl(const std::string& fileName)
{
    const std::string bytes = readWholeFile(fileName);
    std::vector<Vec3> corners = readCorners(fileName, bytes);
    if (corners.empty())
    {
        throw InputError(fileName, "facets", "the file holds no facets");
    }
    if (corners.size() > std::size_t(INT_MAX))
    {
        throw InputError
        (
            fileName, "facets",
            "more than " + std::to_string(INT_MAX/3) + " facets"
        );
    }

    // One triangle per facet, on its own three corners; the constructor
    // merges the corners that facets share.
    std::vector<Triangle> triangles(corners.size()/3);
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
        triangles[t] = {int(3*t), int(3*t + 1), int(3*t + 2)};
    }
    try
    {
        return TriangleMeshWall(std::move(corners), std::move(triangles));
    }
    catch (const std::invalid_argument& error)
    {
        throw InputError(fileName, "facets", error.what());
    }
}


TriangleMeshWall::TriangleMeshWall
(
    std::vector<Vec3> vertices,
    std::vector<Triangle> triangles
)
:
    vertices_(std::move(vertices))
{
    for (std::size_t v = 0; v < vertices_.size(); ++v)
    {
        if (!vertices_[v].allFinite())
        {
            throw std::invalid_argument
            (
                "vertex " + std::to_string(v) + " is not finite"
            );
        }
    }

    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
        for (const int index : triangles[t])
        {
            if (index < 0 || std::size_t(index) >= vertices_.size())
            {
                throw std::invalid_argument
                (
                    "triangle " + std::to_string(t) + " refers to vertex "
                  + std::to_string(index) + " of "
                  + std::to_string(vertices_.size())
                );
            }
        }
    }

    mergeDuplicateVertices(vertices_, triangles);

    triangles_.reserve(triangles.size());
    for (const Triangle& triangle : triangles)
    {
        if
        (
            hasZeroArea
            (
                vertices_[triangle[0]], vertices_[triangle[1]],
                vertices_[triangle[2]]
            )
        )
        {
            ++nDroppedDegenerate_;
        }
        else
        {
            triangles_.push_back(triangle);
        }
    }
    if (triangles_.empty())
    {
        throw std::invalid_argument
        (
            "no triangle of non-zero area (" + std::to_string(triangles.size())
          + " given, " + std::to_string(nDroppedDegenerate_) + " degenerate)"
        );
    }
    computeConnectivity();
    computeTriangleData();
}


void TriangleMeshWall::computeConnectivity()
{
    // Number the edges by their vertex pair, and collect for each edge the
    // vertex opposite it in every triangle sharing it.
    std::unordered_map<std::uint64_t, int> edgeOfPair;
    edgeOfPair.reserve(2*triangles_.size());
    std::vector<std::array<int, 2>> edgeVertices;
    std::vector<std::array<int, 2>> edgeAndOpposite;
    triangleEdges_.resize(triangles_.size());
    for (std::size_t t = 0; t < triangles_.size(); ++t)
    {
        const Triangle& v = triangles_[t];
        for (int i = 0; i < 3; ++i)
        {
            const int from = std::min(v[i], v[(i + 1) % 3]);
            const int to = std::max(v[i], v[(i + 1) % 3]);
            const std::uint64_t pair =
                std::uint64_t(std::uint32_t(from)) << 32 | std::uint32_t(to);
            const auto [entry, isNew] =
                edgeOfPair.try_emplace(pair, int(edgeVertices.size()));
            if (isNew)
            {
                edgeVertices.push_back({from, to});
            }
            triangleEdges_[t][i] = entry->second;
            edgeAndOpposite.push_back({entry->second, v[(i + 2) % 3]});
        }
    }

    // Compressed rows: count per row, prefix-sum, fill.
    auto compress = [](std::size_t nRows, const auto& rowAndValue,
        std::vector<int>& start, std::vector<int>& values)
    {
        start.assign(nRows + 1, 0);
        for (const auto& entry : rowAndValue)
        {
            ++start[entry[0] + 1];
        }
        for (std::size_t row = 0; row < nRows; ++row)
        {
            start[row + 1] += start[row];
        }
        std::vector<int> next(start.begin(), start.end() - 1);
        values.resize(rowAndValue.size());
        for (const auto& entry : rowAndValue)
        {
            values[next[entry[0]]++] = entry[1];
        }
    };
    compress(edgeVertices.size(), edgeAndOpposite, edgeStart_, edgeOpposite_);

    std::vector<std::array<int, 2>> vertexAndNeighbour;
    vertexAndNeighbour.reserve(2*edgeVertices.size());
    for (const auto& edge : edgeVertices)
    {
        vertexAndNeighbour.push_back({edge[0], edge[1]});
        vertexAndNeighbour.push_back({edge[1], edge[0]});
    }
    compress
    (
        vertices_.size(), vertexAndNeighbour, neighbourStart_,
        vertexNeighbours_
    );
}


void TriangleMeshWall::computeTriangleData()
{
    packed_.clear();
    packed_.reserve(triangles_.size());
    area_ = 0;
    boundingBoxMin_ = vertices_[triangles_.front()[0]];
    boundingBoxMax_ = boundingBoxMin_;

    for (const Triangle& triangle : triangles_)
    {
        const std::array<Vec3, 3> corner
        {
            vertices_[triangle[0]], vertices_[triangle[1]],
            vertices_[triangle[2]]
        };

        // Normal from the two shortest edges, which meet at the corner
        // opposite the longest edge: of the three equivalent cross products
        // theirs has the smallest rounding error. Taking the corners in
        // cyclic order keeps the right-hand orientation.
        int apex = 0;
        double longestSquared = -1;
        for (int i = 0; i < 3; ++i)
        {
            const double opposite =
                (corner[(i + 2) % 3] - corner[(i + 1) % 3]).squaredNorm();
            if (opposite > longestSquared)
            {
                longestSquared = opposite;
                apex = i;
            }
        }
        const Vec3 cross =
            (corner[(apex + 1) % 3] - corner[apex])
           .cross(corner[(apex + 2) % 3] - corner[apex]);
        const double twiceArea = cross.norm();
        area_ += 0.5*twiceArea;

        PackedTriangle packed;
        packed.a = corner[0];
        packed.ab = corner[1] - corner[0];
        packed.ac = corner[2] - corner[0];
        packed.normal = cross/twiceArea;
        packed.planeOffset = packed.normal.dot(packed.a);
        packed.centroid = (corner[0] + corner[1] + corner[2])/3;
        packed.boundingRadius = 0;
        for (const Vec3& p : corner)
        {
            packed.boundingRadius =
                std::max(packed.boundingRadius, (p - packed.centroid).norm());
            boundingBoxMin_ = boundingBoxMin_.cwiseMin(p);
            boundingBoxMax_ = boundingBoxMax_.cwiseMax(p);
        }
        packed_.push_back(packed);
    }
    coordinateScale_ = std::max
    (
        boundingBoxMin_.cwiseAbs().maxCoeff(),
        boundingBoxMax_.cwiseAbs().maxCoeff()
    );
}


TriangleClosestPoint TriangleMeshWall::closestPointOnTriangle
(
    const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c
)
{
    TriangleClosestPoint closest = closestPointFromA(p - a, b - a, c - a);
    closest.point += a;
    return closest;
}


void TriangleMeshWall::writeStl
(
    const std::string& fileName, const std::string& solidName
) const
{
    std::ofstream file(fileName);
    if (!file)
    {
        throw std::runtime_error(fileName + ": cannot open for writing");
    }
    file.imbue(std::locale::classic());
    file << std::setprecision(std::numeric_limits<double>::max_digits10);

    auto writePoint = [&file](const Vec3& p)
    {
        file << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    };
    file << "solid " << solidName << '\n';
    for (std::size_t t = 0; t < triangles_.size(); ++t)
    {
        file << "  facet normal ";
        writePoint(packed_[t].normal);
        file << "    outer loop\n";
        for (const int index : triangles_[t])
        {
            file << "      vertex ";
            writePoint(vertices_[index]);
        }
        file << "    endloop\n  endfacet\n";
    }
    file << "endsolid " << solidName << '\n';
    file.close();
    if (!file)
    {
        throw std::runtime_error(fileName + ": write failed");
    }
}


void TriangleMeshWall::writeStlBinary
(
    const std::string& fileName, const std::string& solidName
) const
{
    if (triangles_.size() > std::numeric_limits<std::uint32_t>::max())
    {
        throw std::runtime_error
        (
            fileName + ": too many triangles for binary STL"
        );
    }
    std::string bytes
    (
        binaryPreambleBytes + binaryFacetBytes*triangles_.size(), '\0'
    );
    const std::string header = "burdenFoam binary STL " + solidName;
    header.copy(bytes.data(), binaryHeaderBytes);
    putUint32(std::uint32_t(triangles_.size()), &bytes[binaryHeaderBytes]);
    for (std::size_t t = 0; t < triangles_.size(); ++t)
    {
        char* record = &bytes[binaryPreambleBytes + binaryFacetBytes*t];
        putVec3AsFloats(packed_[t].normal, record);
        for (int corner = 0; corner < 3; ++corner)
        {
            putVec3AsFloats
            (
                vertices_[triangles_[t][corner]], record + 12 + 12*corner
            );
        }
        // The trailing uint16 attribute word stays zero.
    }

    std::ofstream file(fileName, std::ios::binary);
    if (!file)
    {
        throw std::runtime_error(fileName + ": cannot open for writing");
    }
    file.write(bytes.data(), std::streamsize(bytes.size()));
    file.close();
    if (!file)
    {
        throw std::runtime_error(fileName + ": write failed");
    }
}


void TriangleMeshWall::transform(const Eigen::Affine3d& transformation)
{
    const double determinant = transformation.linear().determinant();
    if
    (
        !transformation.matrix().allFinite() || !std::isfinite(determinant)
     || determinant == 0
    )
    {
        throw std::invalid_argument
        (
            "TriangleMeshWall::transform: the transformation is not finite "
            "or not invertible"
        );
    }
    for (Vec3& vertex : vertices_)
    {
        vertex = transformation*vertex;
    }
    computeTriangleData();
    if (maxRadius_ > 0)
    {
        prepare(maxRadius_);
    }
}


void TriangleMeshWall::prepare(double maxRadius)
{
    if (!(maxRadius > 0 && std::isfinite(maxRadius)))
    {
        throw std::invalid_argument
        (
            "TriangleMeshWall::prepare: maxRadius " + formatNumber(maxRadius)
          + " is not a positive number"
        );
    }

    // Bin size: at least the mean triangle size, so that a triangle is
    // listed in a few bins only, and at least the radius, which bounds the
    // bins a triangle's reach spans (bins down to a quarter of this were
    // measured no faster: the cost is in the triangles within reach); then
    // grown until the grid has at most max(2^15, 16 per triangle) bins,
    // which bounds the memory for a few large triangles in a large box.
    double meanDiameter = 0;
    for (const PackedTriangle& t : packed_)
    {
        meanDiameter += 2*t.boundingRadius;
    }
    meanDiameter /= double(packed_.size());

    const Vec3 extent =
        boundingBoxMax_ - boundingBoxMin_ + Vec3::Constant(2*maxRadius);
    const double maxBins = std::max(32768.0, 16.0*double(packed_.size()));
    double binSize = std::max
    (
        std::max(maxRadius, meanDiameter), std::cbrt(extent.prod()/maxBins)
    );
    auto binsAlong = [&](int axis)
    {
        return std::max(1.0, std::ceil(extent[axis]/binSize));
    };
    while (binsAlong(0)*binsAlong(1)*binsAlong(2) > maxBins)
    {
        binSize *= 1.1;
    }

    maxRadius_ = maxRadius;
    gridOrigin_ = boundingBoxMin_ - Vec3::Constant(maxRadius);
    inverseBinSize_ = 1/binSize;
    for (int axis = 0; axis < 3; ++axis)
    {
        binCount_[axis] = int(binsAlong(axis));
    }
    const std::size_t nBins =
        std::size_t(binCount_[0])*binCount_[1]*binCount_[2];

    // A triangle is listed in bin b if some point of b is within reach of
    // the triangle: b overlaps the triangle's bounding box grown by the
    // reach, and the triangle's plane passes within reach of b (plane to box
    // distance: |n.centre - offset| - half*(|nx| + |ny| + |nz|)). The reach
    // exceeds maxRadius by a billionth of radius and bin, so rounding at bin
    // faces cannot lose a triangle.
    const double reach = maxRadius + 1e-9*(maxRadius + binSize);
    const double halfBin = 0.5*binSize;
    auto forEachBinOf = [&](const PackedTriangle& t, auto&& visit)
    {
        const Vec3 b = t.a + t.ab;
        const Vec3 c = t.a + t.ac;
        const Vec3 low =
            (t.a.cwiseMin(b).cwiseMin(c) - Vec3::Constant(reach) - gridOrigin_)
           *inverseBinSize_;
        const Vec3 high =
            (t.a.cwiseMax(b).cwiseMax(c) + Vec3::Constant(reach) - gridOrigin_)
           *inverseBinSize_;
        std::array<int, 3> from;
        std::array<int, 3> to;
        for (int axis = 0; axis < 3; ++axis)
        {
            const double last = binCount_[axis] - 1;
            from[axis] = int(std::clamp(std::floor(low[axis]), 0.0, last));
            to[axis] = int(std::clamp(std::floor(high[axis]), 0.0, last));
        }
        const double boxReach = reach + halfBin*t.normal.cwiseAbs().sum();
        for (int k = from[2]; k <= to[2]; ++k)
        {
            for (int j = from[1]; j <= to[1]; ++j)
            {
                for (int i = from[0]; i <= to[0]; ++i)
                {
                    const Vec3 binCentre =
                        gridOrigin_ + binSize*Vec3(i + 0.5, j + 0.5, k + 0.5);
                    const double planeDistance =
                        t.normal.dot(binCentre) - t.planeOffset;
                    if (std::abs(planeDistance) <= boxReach)
                    {
                        visit
                        (
                            (std::size_t(k)*binCount_[1] + j)*binCount_[0] + i
                        );
                    }
                }
            }
        }
    };

    // Compressed rows: count the entries per bin, prefix-sum, then fill.
    std::vector<std::size_t> count(nBins + 1, 0);
    for (const PackedTriangle& t : packed_)
    {
        forEachBinOf(t, [&](std::size_t bin) { ++count[bin + 1]; });
    }
    for (std::size_t bin = 0; bin < nBins; ++bin)
    {
        count[bin + 1] += count[bin];
    }
    if (count[nBins] > std::size_t(std::numeric_limits<std::int32_t>::max()))
    {
        throw std::length_error
        (
            "TriangleMeshWall::prepare: too many bin entries"
        );
    }
    binStart_.assign(count.begin(), count.end());
    binTriangles_.resize(count[nBins]);
    for (std::size_t t = 0; t < packed_.size(); ++t)
    {
        forEachBinOf
        (
            packed_[t],
            [&](std::size_t bin)
            {
                binTriangles_[count[bin]++] = std::int32_t(t);
            }
        );
    }
}


void TriangleMeshWall::addCandidate
(
    std::size_t t,
    const Vec3& centre,
    double radius,
    std::vector<Candidate>& candidates
) const
{
    const PackedTriangle& triangle = packed_[t];
    // Cheap rejections first: the triangle is no nearer than its plane, and
    // no nearer than |centre - centroid| - boundingRadius.
    const double height = triangle.normal.dot(centre) - triangle.planeOffset;
    if (std::abs(height) >= radius)
    {
        return;
    }
    const double sphereReach = radius + triangle.boundingRadius;
    if ((centre - triangle.centroid).squaredNorm() >= sphereReach*sphereReach)
    {
        return;
    }

    const TriangleClosestPoint closest =
        closestPointFromA(centre - triangle.a, triangle.ab, triangle.ac);
    if (closest.feature == TriangleFeature::face)
    {
        // Foot of the perpendicular: distance and normal straight from the
        // plane, exact for a flat wall however it is tessellated.
        const Vec3 normal =
            height >= 0 ? triangle.normal : Vec3(-triangle.normal);
        const WallTouch foot
        {
            centre - height*triangle.normal, normal, radius - std::abs(height)
        };
        candidates.push_back
        (
            {foot, std::int32_t(t), closest.feature, closest.index}
        );
        return;
    }

    const Vec3 point = triangle.a + closest.point;
    const Vec3 toCentre = centre - point;
    const double distanceSquared = toCentre.squaredNorm();
    if (distanceSquared >= radius*radius)
    {
        return;
    }
    const double distance = std::sqrt(distanceSquared);
    // A centre exactly on an edge or vertex gives no direction; the face
    // normal is as good as any.
    const Vec3 normal =
        distance > 0 ? Vec3(toCentre/distance) : triangle.normal;
    candidates.push_back
    (
        {
            {point, normal, radius - distance},
            std::int32_t(t), closest.feature, closest.index
        }
    );
}


bool TriangleMeshWall::isLocalMinimum
(
    const Candidate& candidate, const Vec3& centre, double radius
) const
{
    // Test (centre - c).(w - c) <= 0 (header comment) with the angle it
    // allows grown by 1e-9 and by rounding of c (1e-14 of the coordinates):
    // rounding may then wrongly keep a point on a flat wall, which step 2
    // removes as lying in the accepted plane, but never drop a true contact.
    const Vec3& c = candidate.touch.point;
    const Vec3 toCentre = centre - c;
    const double slack =
        1e-9*(radius - candidate.touch.overlap) + 1e-14*coordinateScale_;
    auto turnsAway = [&](int w)
    {
        const Vec3 along = vertices_[w] - c;
        const double approach = toCentre.dot(along);
        return approach <= 0
            || approach*approach <= slack*slack*along.squaredNorm();
    };

    if (candidate.feature == TriangleFeature::edge)
    {
        const int edge = triangleEdges_[candidate.triangle][candidate.index];
        return std::all_of
        (
            edgeOpposite_.begin() + edgeStart_[edge],
            edgeOpposite_.begin() + edgeStart_[edge + 1],
            turnsAway
        );
    }
    const int vertex = triangles_[candidate.triangle][candidate.index];
    return std::all_of
    (
        vertexNeighbours_.begin() + neighbourStart_[vertex],
        vertexNeighbours_.begin() + neighbourStart_[vertex + 1],
        turnsAway
    );
}


void TriangleMeshWall::appendContacts
(
    std::vector<Candidate>& candidates,
    const Vec3& centre,
    double radius,
    std::vector<WallTouch>& out
) const
{
    // Rule and its justification: header comment. Nearest first, i.e.
    // largest overlap first.
    std::sort
    (
        candidates.begin(), candidates.end(),
        [](const Candidate& x, const Candidate& y)
        {
            return x.touch.overlap > y.touch.overlap;
        }
    );

    // Step 2 tolerance. Points on an accepted tangent plane come out off it
    // by rounding, of order 1e-16 of the coordinates; 1e-14 of them covers
    // that. A genuine second contact standing out of the plane by under a
    // billionth of the radius is indistinguishable from the first, hence
    // 1e-9*radius.
    const double tolerance = 1e-9*radius + 1e-14*coordinateScale_;

    const std::size_t first = out.size();
    for (const Candidate& candidate : candidates)
    {
        const WallTouch& touch = candidate.touch;
        // Step 2 is tested before step 1, being cheaper; both must hold.
        const bool inFrontOfAccepted = std::all_of
        (
            out.begin() + std::ptrdiff_t(first), out.end(),
            [&](const WallTouch& accepted)
            {
                return accepted.normal.dot(touch.point - accepted.point)
                    > tolerance;
            }
        );
        const bool isNearest = out.size() == first;
        if
        (
            isNearest
         || (
                inFrontOfAccepted
             && (
                    candidate.feature == TriangleFeature::face
                 || isLocalMinimum(candidate, centre, radius)
                )
            )
        )
        {
            out.push_back(touch);
        }
    }
}


void TriangleMeshWall::findTouches
(
    const Vec3& centre, double radius, std::vector<WallTouch>& out
) const
{
    if (!(radius > 0 && radius <= maxRadius_))
    {
        throwBadRadius(radius, maxRadius_);
    }
    // Outside the grid, which covers the bounding box grown by maxRadius_,
    // no triangle is within reach. The negated test also sends NaN there.
    const Vec3 bin = (centre - gridOrigin_)*inverseBinSize_;
    if
    (
        !(
            bin.x() >= 0 && bin.y() >= 0 && bin.z() >= 0
         && bin.x() < binCount_[0] && bin.y() < binCount_[1]
         && bin.z() < binCount_[2]
        )
    )
    {
        return;
    }
    const std::size_t index =
        (std::size_t(bin.z())*binCount_[1] + std::size_t(bin.y()))
       *binCount_[0] + std::size_t(bin.x());

    // One scratch list per thread: queries allocate nothing once it has
    // grown, and threads querying at once do not share it.
    static thread_local std::vector<Candidate> candidates;
    candidates.clear();
    for (std::int32_t i = binStart_[index]; i < binStart_[index + 1]; ++i)
    {
        addCandidate(binTriangles_[i], centre, radius, candidates);
    }
    appendContacts(candidates, centre, radius, out);
}


void TriangleMeshWall::findTouchesBruteForce
(
    const Vec3& centre, double radius, std::vector<WallTouch>& out
) const
{
    if (!(radius > 0))
    {
        throw std::invalid_argument
        (
            "TriangleMeshWall::findTouchesBruteForce: radius "
          + formatNumber(radius) + " is not positive"
        );
    }
    std::vector<Candidate> candidates;
    for (std::size_t t = 0; t < packed_.size(); ++t)
    {
        addCandidate(t, centre, radius, candidates);
    }
    appendContacts(candidates, centre, radius, out);
}

} // namespace dem
