// Unit tests of dem::TriangleMeshWall: STL input/output, geometry, and the
// one-touch-per-physical-contact rule of findTouches().

#include "TriangleMeshWall.H"
#include "InputError.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

using dem::TriangleMeshWall;
using dem::Vec3;
using dem::WallTouch;

namespace
{

using Triangles = std::vector<TriangleMeshWall::Triangle>;

// A fresh directory per test for the STL files the tests write.
class TempDir
{
public:
    TempDir()
    {
        const auto* test =
            ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path()
            / ("TriangleMeshWallTest-" + std::to_string(::getpid()) + "-"
             + test->name());
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() { std::filesystem::remove_all(path_); }

    std::string file(const std::string& name) const
    {
        return (path_/name).string();
    }

private:
    std::filesystem::path path_;
};

void writeText(const std::string& fileName, const std::string& text)
{
    std::ofstream(fileName, std::ios::binary) << text;
}

std::string readBytes(const std::string& fileName)
{
    std::ifstream file(fileName, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(file), {});
}

// Square [0, size]^2 in the plane z = 0, n x n cells of 2 triangles each,
// normals +z.
TriangleMeshWall flatGrid(int n, double size)
{
    std::vector<Vec3> vertices;
    for (int j = 0; j <= n; ++j)
    {
        for (int i = 0; i <= n; ++i)
        {
            vertices.emplace_back(size*i/n, size*j/n, 0.0);
        }
    }
    Triangles triangles;
    for (int j = 0; j < n; ++j)
    {
        for (int i = 0; i < n; ++i)
        {
            const int v = j*(n + 1) + i;
            triangles.push_back({v, v + 1, v + n + 2});
            triangles.push_back({v, v + n + 2, v + n + 1});
        }
    }
    return TriangleMeshWall(vertices, triangles);
}

// Closed box, 12 triangles, outward normals.
TriangleMeshWall box(const Vec3& low, const Vec3& high)
{
    std::vector<Vec3> vertices;
    for (int k = 0; k < 2; ++k)
    {
        for (int j = 0; j < 2; ++j)
        {
            for (int i = 0; i < 2; ++i)
            {
                vertices.emplace_back
                (
                    i ? high.x() : low.x(), j ? high.y() : low.y(),
                    k ? high.z() : low.z()
                );
            }
        }
    }
    // vertex index = i + 2j + 4k
    const Triangles triangles
    {
        {0, 2, 3}, {0, 3, 1},   // z = low
        {4, 5, 7}, {4, 7, 6},   // z = high
        {0, 1, 5}, {0, 5, 4},   // y = low
        {2, 6, 7}, {2, 7, 3},   // y = high
        {0, 4, 6}, {0, 6, 2},   // x = low
        {1, 3, 7}, {1, 7, 5}    // x = high
    };
    return TriangleMeshWall(vertices, triangles);
}

// Lateral surface of a prism with nSides inscribed in the cylinder of
// radius R about the z axis, 0 <= z <= height.
TriangleMeshWall prism(int nSides, double R, double height)
{
    std::vector<Vec3> vertices;
    for (int i = 0; i < nSides; ++i)
    {
        const double angle = 2*dem::pi*i/nSides;
        vertices.emplace_back(R*std::cos(angle), R*std::sin(angle), 0.0);
        vertices.emplace_back(R*std::cos(angle), R*std::sin(angle), height);
    }
    Triangles triangles;
    for (int i = 0; i < nSides; ++i)
    {
        const int b0 = 2*i;
        const int t0 = 2*i + 1;
        const int b1 = 2*((i + 1) % nSides);
        const int t1 = b1 + 1;
        triangles.push_back({b0, b1, t1});
        triangles.push_back({b0, t1, t0});
    }
    return TriangleMeshWall(vertices, triangles);
}

// Both meshes describe the same triangles with the same vertices.
void expectSameMesh(const TriangleMeshWall& a, const TriangleMeshWall& b)
{
    ASSERT_EQ(a.nTriangles(), b.nTriangles());
    for (std::size_t t = 0; t < a.nTriangles(); ++t)
    {
        for (int corner = 0; corner < 3; ++corner)
        {
            // exact: both files hold the same numbers
            EXPECT_EQ
            (
                a.vertices()[a.triangles()[t][corner]],
                b.vertices()[b.triangles()[t][corner]]
            ) << "triangle " << t << " corner " << corner;
        }
    }
}

std::vector<WallTouch> touches
(
    const TriangleMeshWall& wall, const Vec3& centre, double radius
)
{
    std::vector<WallTouch> out;
    wall.findTouches(centre, radius, out);
    return out;
}

void expectVecNear(const Vec3& actual, const Vec3& expected, double tolerance)
{
    EXPECT_LE((actual - expected).norm(), tolerance)
        << "actual (" << actual.transpose() << "), expected ("
        << expected.transpose() << ")";
}

// Exactly one touch, with the given point, normal and overlap.
void expectOneTouch
(
    const std::vector<WallTouch>& found,
    const Vec3& point,
    const Vec3& normal,
    double overlap,
    double tolerance
)
{
    ASSERT_EQ(found.size(), 1u);
    expectVecNear(found[0].point, point, tolerance);
    expectVecNear(found[0].normal, normal, tolerance);
    EXPECT_NEAR(found[0].overlap, overlap, tolerance);
}

// The message of the InputError thrown by reading fileName.
std::string readError(const std::string& fileName)
{
    try
    {
        TriangleMeshWall::readStl(fileName);
    }
    catch (const dem::InputError& error)
    {
        EXPECT_EQ(error.file(), fileName);
        return error.what();
    }
    ADD_FAILURE() << "no InputError for " << fileName;
    return "";
}

} // namespace


// ---- STL input and output ----

TEST(TriangleMeshWall, BinaryAndAsciiStlReadIdentically)
{
    const TempDir dir;
    // Multiples of 1/8: exact in single precision, so binary loses nothing.
    const TriangleMeshWall mesh = box(Vec3(-0.5, 0.25, 1), Vec3(2.125, 3, 4.75));
    mesh.writeStl(dir.file("box.stl"), "box");
    mesh.writeStlBinary(dir.file("boxBinary.stl"), "box");

    const auto ascii = TriangleMeshWall::readStl(dir.file("box.stl"));
    const auto binary = TriangleMeshWall::readStl(dir.file("boxBinary.stl"));
    expectSameMesh(ascii, binary);
    expectSameMesh(ascii, mesh);
    // 12 triangles, the 36 STL corners merged back into 8 vertices
    EXPECT_EQ(ascii.nTriangles(), 12u);
    EXPECT_EQ(ascii.vertices().size(), 8u);
    EXPECT_EQ(binary.vertices().size(), 8u);
    EXPECT_EQ(readBytes(dir.file("boxBinary.stl")).size(), 84u + 50u*12u);
}

TEST(TriangleMeshWall, AsciiStlRoundTripsDoublesExactly)
{
    const TempDir dir;
    const TriangleMeshWall mesh = prism(7, 0.1234567890123, 0.3);
    mesh.writeStl(dir.file("prism.stl"), "prism");
    // exact: 17 significant digits reproduce every double
    expectSameMesh(TriangleMeshWall::readStl(dir.file("prism.stl")), mesh);
}

TEST(TriangleMeshWall, SolidPrefixedBinaryIsReadAsBinary)
{
    const TempDir dir;
    const TriangleMeshWall mesh = box(Vec3(0, 0, 0), Vec3(1, 2, 3));
    mesh.writeStlBinary(dir.file("box.stl"), "box");
    std::string bytes = readBytes(dir.file("box.stl"));
    const std::string header = "solid box exported by some CAD system";
    bytes.replace(0, header.size(), header);
    writeText(dir.file("solidBinary.stl"), bytes);

    expectSameMesh(TriangleMeshWall::readStl(dir.file("solidBinary.stl")), mesh);
}

TEST(TriangleMeshWall, AsciiKeywordsIgnoreCaseAndSeveralSolidsAreRead)
{
    const TempDir dir;
    writeText
    (
        dir.file("two.stl"),
        "SOLID first\n"
        "FACET NORMAL 0 0 1\nOUTER LOOP\n"
        "VERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX +1 1 0\n"
        "ENDLOOP\nENDFACET\nENDSOLID first\n"
        "solid second\n"
        "  facet normal nan nan nan\n    outer loop\n"
        "      vertex 0 0 0\n      vertex 1 1 0\n      vertex 0 1e0 0\n"
        "    endloop\n  endfacet\nendsolid second"
    );
    const auto mesh = TriangleMeshWall::readStl(dir.file("two.stl"));
    EXPECT_EQ(mesh.nTriangles(), 2u);
    EXPECT_EQ(mesh.vertices().size(), 4u);
    EXPECT_NEAR(mesh.area(), 1.0, 1e-15);
}

TEST(TriangleMeshWall, BadFilesThrowInputErrorNamingTheFile)
{
    const TempDir dir;

    const std::string missing = dir.file("missing.stl");
    EXPECT_NE(readError(missing).find(missing), std::string::npos);
    EXPECT_NE(readError(dir.file("")).find("not a regular file"),
        std::string::npos);

    // binary STL with its last facet cut short
    const TriangleMeshWall mesh = box(Vec3(0, 0, 0), Vec3(1, 1, 1));
    mesh.writeStlBinary(dir.file("box.stl"), "box");
    std::string bytes = readBytes(dir.file("box.stl"));
    writeText(dir.file("truncated.stl"), bytes.substr(0, bytes.size() - 10));
    const std::string truncated = readError(dir.file("truncated.stl"));
    EXPECT_NE(truncated.find(dir.file("truncated.stl")), std::string::npos);
    EXPECT_NE(truncated.find("announces 12 facets"), std::string::npos)
        << truncated;

    // the same, with a header starting with "solid"
    bytes.replace(0, 5, "solid");
    writeText(dir.file("solidTruncated.stl"), bytes.substr(0, bytes.size() - 10));
    const std::string solidTruncated = readError(dir.file("solidTruncated.stl"));
    EXPECT_NE(solidTruncated.find("binary data"), std::string::npos)
        << solidTruncated;

    writeText(dir.file("short.stl"), "garbage");
    EXPECT_NE(readError(dir.file("short.stl")).find("fewer than the 84"),
        std::string::npos);

    // misspelt keyword on line 6
    writeText
    (
        dir.file("misspelt.stl"),
        "solid bad\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n"
        "  vertex 1 0 0\n  vertx 0 1 0\n endloop\nendfacet\nendsolid bad\n"
    );
    const std::string misspelt = readError(dir.file("misspelt.stl"));
    EXPECT_NE(misspelt.find(dir.file("misspelt.stl")), std::string::npos);
    EXPECT_NE(misspelt.find("line 6"), std::string::npos) << misspelt;
    EXPECT_NE(misspelt.find("'vertx'"), std::string::npos) << misspelt;

    // not a number on line 4
    writeText
    (
        dir.file("number.stl"),
        "solid bad\nfacet normal 0 0 1\n outer loop\n  vertex 0 zero 0\n"
    );
    EXPECT_NE(readError(dir.file("number.stl")).find("line 4"),
        std::string::npos);

    // file ends inside a facet (line 5 is the last line)
    writeText
    (
        dir.file("noEnd.stl"),
        "solid bad\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n"
        "  vertex 1 0 0\n"
    );
    const std::string noEnd = readError(dir.file("noEnd.stl"));
    EXPECT_NE(noEnd.find("line 5"), std::string::npos) << noEnd;
    EXPECT_NE(noEnd.find("end of file"), std::string::npos) << noEnd;

    writeText(dir.file("empty.stl"), "solid empty\nendsolid empty\n");
    EXPECT_NE(readError(dir.file("empty.stl")).find("no facets"),
        std::string::npos);

    std::string emptyBinary(84, '\0');
    writeText(dir.file("emptyBinary.stl"), emptyBinary);
    EXPECT_NE(readError(dir.file("emptyBinary.stl")).find("no facets"),
        std::string::npos);

    // its only facet has a repeated corner
    writeText
    (
        dir.file("degenerate.stl"),
        "solid d\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
        "vertex 1 0 0\nvertex 0 0 0\nendloop\nendfacet\nendsolid d\n"
    );
    const std::string degenerate = readError(dir.file("degenerate.stl"));
    EXPECT_NE(degenerate.find("non-zero area"), std::string::npos)
        << degenerate;
}

TEST(TriangleMeshWall, DegenerateTrianglesAreDroppedAndCounted)
{
    const std::vector<Vec3> vertices
    {
        {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 1e-12, 0}
    };
    const Triangles triangles
    {
        {0, 1, 2}, {0, 2, 3},
        {0, 0, 1},          // repeated vertex
        {0, 4, 1},          // height 1e-12 of its longest edge
        {0, 2, 2}
    };
    const TriangleMeshWall wall(vertices, triangles);
    EXPECT_EQ(wall.nTriangles(), 2u);
    EXPECT_EQ(wall.nDroppedDegenerate(), 3u);
    EXPECT_NEAR(wall.area(), 1.0, 1e-15);

    EXPECT_THROW
    (
        TriangleMeshWall(vertices, Triangles{{0, 1, 5}}), std::invalid_argument
    );
}

TEST(TriangleMeshWall, CornersWithinTolerancesAreMerged)
{
    const TempDir dir;
    // corner (1, 1, 0) written twice, 1e-14 apart (1e-14 of the diagonal
    // sqrt(2): merged), and (0, 1, 0) written twice 1e-9 apart (kept apart)
    writeText
    (
        dir.file("near.stl"),
        "solid s\n"
        "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
        "vertex 1 1 0\nendloop\nendfacet\n"
        "facet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
        "vertex 1.00000000000001 1 0\nvertex 0 1 0\nendloop\nendfacet\n"
        "facet normal 0 0 1\nouter loop\nvertex 0 1.000000001 0\n"
        "vertex 1 1 0\nvertex 0 2 0\nendloop\nendfacet\n"
        "endsolid s\n"
    );
    const auto mesh = TriangleMeshWall::readStl(dir.file("near.stl"));
    EXPECT_EQ(mesh.nTriangles(), 3u);
    EXPECT_EQ(mesh.vertices().size(), 6u);
    EXPECT_EQ(mesh.triangles()[0][2], mesh.triangles()[1][1]);
}


// ---- Geometry ----

TEST(TriangleMeshWall, AreaAndBoundingBox)
{
    const TriangleMeshWall square = flatGrid(1, 1.0);
    EXPECT_NEAR(square.area(), 1.0, 1e-15);
    expectVecNear(square.boundingBoxMin(), Vec3(0, 0, 0), 0);
    expectVecNear(square.boundingBoxMax(), Vec3(1, 1, 0), 0);

    // Lateral area of the inscribed prism is nSides*(2R sin(pi/nSides))*H
    // (to rounding, 1e-12 relative); it approaches 2 pi R H from below with
    // relative error (pi/nSides)^2/6 = 4.0e-4 for 64 sides.
    const int nSides = 64;
    const double R = 0.5;
    const double H = 2;
    const TriangleMeshWall cylinder = prism(nSides, R, H);
    const double exact = nSides*2*R*std::sin(dem::pi/nSides)*H;
    EXPECT_NEAR(cylinder.area(), exact, 1e-12*exact);
    EXPECT_NEAR(cylinder.area()/(2*dem::pi*R*H), 1.0, 4.1e-4);
    EXPECT_LT(cylinder.area(), 2*dem::pi*R*H);

    EXPECT_NEAR(box(Vec3(0, 0, 0), Vec3(1, 2, 3)).area(), 22.0, 1e-14);
}

TEST(TriangleMeshWall, ClosestPointOnTriangleClassifiesRegions)
{
    const Vec3 a(0, 0, 0);
    const Vec3 b(2, 0, 0);
    const Vec3 c(0, 2, 0);
    using dem::TriangleFeature;
    struct Case { Vec3 p; Vec3 closest; TriangleFeature feature; };
    const std::vector<Case> cases
    {
        {{0.5, 0.5, 1}, {0.5, 0.5, 0}, TriangleFeature::face},
        {{0.5, 0.5, -3}, {0.5, 0.5, 0}, TriangleFeature::face},
        {{1, -1, 1}, {1, 0, 0}, TriangleFeature::edge},          // ab
        {{-1, 1, 0}, {0, 1, 0}, TriangleFeature::edge},          // ac
        {{2, 2, 0.5}, {1, 1, 0}, TriangleFeature::edge},         // bc
        {{-1, -1, 1}, a, TriangleFeature::vertex},
        {{3, -0.5, 0}, b, TriangleFeature::vertex},
        {{-0.5, 3, 2}, c, TriangleFeature::vertex}
    };
    for (const Case& test : cases)
    {
        const auto found = TriangleMeshWall::closestPointOnTriangle(test.p, a, b, c);
        expectVecNear(found.point, test.closest, 1e-15);
        EXPECT_EQ(found.feature, test.feature) << test.p.transpose();
    }
}

TEST(TriangleMeshWall, TransformMovesTheMeshAndKeepsTheBins)
{
    TriangleMeshWall wall = flatGrid(4, 1.0);
    wall.prepare(0.1);
    // rotate the plane z = 0 into the plane y = 0 (normal -y), then shift
    const Eigen::Affine3d move =
        Eigen::Translation3d(1, 2, 3)
       *Eigen::AngleAxisd(dem::pi/2, Vec3::UnitX());
    wall.transform(move);

    EXPECT_NEAR(wall.area(), 1.0, 1e-14);
    expectVecNear(wall.boundingBoxMin(), Vec3(1, 2, 3), 1e-15);
    expectVecNear(wall.boundingBoxMax(), Vec3(2, 2, 4), 1e-15);
    EXPECT_EQ(wall.preparedRadius(), 0.1);
    // sphere at height 0.05 above the old point (0.3, 0.4), now in -y
    const Vec3 point = move*Vec3(0.3, 0.4, 0);
    expectOneTouch
    (
        touches(wall, point + Vec3(0, -0.05, 0), 0.1), point,
        Vec3(0, -1, 0), 0.05, 1e-14
    );
    EXPECT_TRUE(touches(wall, Vec3(0.3, 0.4, 0.05), 0.1).empty());
}

TEST(TriangleMeshWall, QueriesNeedPrepareWithALargeEnoughRadius)
{
    TriangleMeshWall wall = flatGrid(2, 1.0);
    std::vector<WallTouch> out;
    EXPECT_THROW(wall.findTouches(Vec3(0.5, 0.5, 0.1), 0.2, out), std::logic_error);
    wall.prepare(0.2);
    EXPECT_THROW(wall.findTouches(Vec3(0.5, 0.5, 0.1), 0.3, out), std::invalid_argument);
    EXPECT_THROW(wall.findTouches(Vec3(0.5, 0.5, 0.1), 0.0, out), std::invalid_argument);
    EXPECT_THROW(wall.prepare(-1), std::invalid_argument);
    wall.findTouches(Vec3(0.5, 0.5, 0.1), 0.2, out);
    EXPECT_EQ(out.size(), 1u);
}


// ---- Touches ----

// All touch tests: 1e-14 on points, normals and overlaps of order 0.1 is a
// few hundred roundings, far below any geometric error.

TEST(TriangleMeshWall, SquareOfTwoTrianglesGivesOneTouch)
{
    TriangleMeshWall square = flatGrid(1, 1.0);     // diagonal (0,0)-(1,1)
    const double r = 0.1;
    square.prepare(r);
    const Vec3 up(0, 0, 1);

    // above the centre, which lies on the shared diagonal
    expectOneTouch(touches(square, Vec3(0.5, 0.5, 0.04), r),
        Vec3(0.5, 0.5, 0), up, 0.06, 1e-14);
    // elsewhere exactly over the diagonal
    expectOneTouch(touches(square, Vec3(0.25, 0.25, 0.07), r),
        Vec3(0.25, 0.25, 0), up, 0.03, 1e-14);
    // over one triangle, 0.014 from the diagonal: the neighbour's edge is
    // within reach but is the same contact
    expectOneTouch(touches(square, Vec3(0.52, 0.5, 0.05), r),
        Vec3(0.52, 0.5, 0), up, 0.05, 1e-14);
    expectOneTouch(touches(square, Vec3(0.5, 0.52, 0.05), r),
        Vec3(0.5, 0.52, 0), up, 0.05, 1e-14);
    // the sheet has two sides: from below, the normal points down
    expectOneTouch(touches(square, Vec3(0.52, 0.5, -0.05), r),
        Vec3(0.52, 0.5, 0), -up, 0.05, 1e-14);
    // beyond the outer edge: edge contact, tilted normal
    expectOneTouch(touches(square, Vec3(1.03, 0.5, 0.04), r),
        Vec3(1, 0.5, 0), Vec3(0.6, 0, 0.8), 0.05, 1e-14);
}

TEST(TriangleMeshWall, VertexSharedByEightTrianglesGivesOneTouch)
{
    std::vector<Vec3> vertices{{0, 0, 0}};
    Triangles triangles;
    for (int i = 0; i < 8; ++i)
    {
        const double angle = 2*dem::pi*i/8;
        vertices.emplace_back(std::cos(angle), std::sin(angle), 0.0);
        triangles.push_back({0, 1 + i, 1 + (i + 1) % 8});
    }
    TriangleMeshWall fan(vertices, triangles);
    const double r = 0.1;
    fan.prepare(r);
    const Vec3 up(0, 0, 1);

    expectOneTouch(touches(fan, Vec3(0, 0, 0.05), r), Vec3(0, 0, 0), up,
        0.05, 1e-14);
    // over each spoke and just beside it
    for (int i = 0; i < 8; ++i)
    {
        for (const double offset : {0.0, 0.001})
        {
            const double angle = 2*dem::pi*i/8 + offset;
            const Vec3 foot(0.01*std::cos(angle), 0.01*std::sin(angle), 0);
            expectOneTouch(touches(fan, foot + 0.06*up, r), foot, up, 0.04,
                1e-14);
        }
    }
}

TEST(TriangleMeshWall, FinelyTessellatedPlaneAlwaysGivesOneTouch)
{
    TriangleMeshWall plane = flatGrid(20, 1.0);
    const double r = 0.04;      // reaches up to 9 cells of size 0.05
    plane.prepare(r);
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> unit(0, 1);
    std::uniform_int_distribution<int> gridLine(1, 19);

    for (int sample = 0; sample < 20000; ++sample)
    {
        Vec3 foot(unit(random), unit(random), 0);
        // a quarter of the samples exactly on grid lines or vertices
        if (sample % 4 == 1) foot.x() = gridLine(random)/20.0;
        if (sample % 4 == 2) foot.y() = gridLine(random)/20.0;
        if (sample % 4 == 3) foot.head<2>() =
            Eigen::Vector2d(gridLine(random), gridLine(random))/20.0;
        const double height = r*unit(random);
        const auto found = touches(plane, foot + Vec3(0, 0, height), r);
        ASSERT_EQ(found.size(), 1u) << "foot " << foot.transpose()
            << " height " << height;
        // tolerance 1e-12 as specified for the overlap; normal and point to
        // the same bound
        EXPECT_NEAR(found[0].overlap, r - height, 1e-12);
        expectVecNear(found[0].normal, Vec3(0, 0, 1), 1e-12);
        expectVecNear(found[0].point, foot, 1e-12);
    }

    // The same plane tilted and moved far from the origin, so that no
    // coordinate is exact: still one touch, to the same 1e-12.
    const Eigen::Affine3d move =
        Eigen::Translation3d(100, -50, 30)
       *Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized());
    plane.transform(move);
    const Vec3 normal = move.linear()*Vec3::UnitZ();
    for (int sample = 0; sample < 20000; ++sample)
    {
        Vec3 local(unit(random), unit(random), 0);
        if (sample % 2) local.x() = gridLine(random)/20.0;
        const Vec3 foot = move*local;
        const double height = r*unit(random);
        const auto found = touches(plane, foot + height*normal, r);
        ASSERT_EQ(found.size(), 1u) << "foot " << local.transpose()
            << " height " << height;
        EXPECT_NEAR(found[0].overlap, r - height, 1e-12);
        expectVecNear(found[0].point, foot, 1e-12);
        // A normal from an edge or vertex point c is (centre - c)/height:
        // rounding of c, 2e-16 of the coordinates (up to 150 here), grows
        // by 1/height; measured at most 1.0 times this bound.
        expectVecNear(found[0].normal, normal, 1e-12 + 4*2.2e-16*150/height);
    }
}

TEST(TriangleMeshWall, ConcaveCornerGivesOneTouchPerFace)
{
    // floor z = 0 and wall x = 0, each a unit square of two triangles
    const std::vector<Vec3> vertices
    {
        {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 1}
    };
    TriangleMeshWall corner
    (
        vertices, Triangles{{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}}
    );
    const double r = 0.1;
    corner.prepare(r);

    const auto found = touches(corner, Vec3(0.08, 0.5, 0.07), r);
    ASSERT_EQ(found.size(), 2u);
    // nearest (largest overlap) first: the floor
    expectVecNear(found[0].point, Vec3(0.08, 0.5, 0), 1e-14);
    expectVecNear(found[0].normal, Vec3(0, 0, 1), 1e-14);
    EXPECT_NEAR(found[0].overlap, 0.03, 1e-14);
    expectVecNear(found[1].point, Vec3(0, 0.5, 0.07), 1e-14);
    expectVecNear(found[1].normal, Vec3(1, 0, 0), 1e-14);
    EXPECT_NEAR(found[1].overlap, 0.02, 1e-14);

    // over the floor's diagonal and beside the wall's: still one per face
    EXPECT_EQ(touches(corner, Vec3(0.05, 0.05, 0.05), r).size(), 2u);
    // away from the wall: floor only
    EXPECT_EQ(touches(corner, Vec3(0.2, 0.5, 0.05), r).size(), 1u);
}

TEST(TriangleMeshWall, InsideCornerOfABoxGivesThreeTouches)
{
    TriangleMeshWall container = box(Vec3(0, 0, 0), Vec3(1, 1, 1));
    const double r = 0.1;
    container.prepare(r);
    const auto found = touches(container, Vec3(0.07, 0.08, 0.09), r);
    ASSERT_EQ(found.size(), 3u);
    EXPECT_NEAR(found[0].overlap, 0.03, 1e-14);
    EXPECT_NEAR(found[1].overlap, 0.02, 1e-14);
    EXPECT_NEAR(found[2].overlap, 0.01, 1e-14);
    expectVecNear(found[0].normal, Vec3(1, 0, 0), 1e-14);
    expectVecNear(found[1].normal, Vec3(0, 1, 0), 1e-14);
    expectVecNear(found[2].normal, Vec3(0, 0, 1), 1e-14);
}

TEST(TriangleMeshWall, VGrooveGivesOneTouchPerFace)
{
    // faces through the y axis at 45 degrees: x = -z and x = z, z in [0, 1]
    const std::vector<Vec3> vertices
    {
        {0, 0, 0}, {0, 1, 0}, {-1, 0, 1}, {-1, 1, 1}, {1, 0, 1}, {1, 1, 1}
    };
    TriangleMeshWall groove
    (
        vertices, Triangles{{0, 1, 3}, {0, 3, 2}, {0, 4, 5}, {0, 5, 1}}
    );
    const double r = 0.1;
    groove.prepare(r);
    const double s = std::sqrt(0.5);

    // on the bisector at height 0.1: distance 0.1*s to both faces
    const auto centred = touches(groove, Vec3(0, 0.5, 0.1), r);
    ASSERT_EQ(centred.size(), 2u);
    for (const WallTouch& touch : centred)
    {
        EXPECT_NEAR(touch.overlap, r - 0.1*s, 1e-14);
        EXPECT_NEAR(std::abs(touch.normal.x()), s, 1e-14);
        EXPECT_NEAR(touch.normal.z(), s, 1e-14);
    }
    // off the bisector: distances (0.1 -+ 0.01)*s
    const auto offCentre = touches(groove, Vec3(0.01, 0.5, 0.1), r);
    ASSERT_EQ(offCentre.size(), 2u);
    EXPECT_NEAR(offCentre[0].overlap, r - 0.09*s, 1e-14);
    EXPECT_NEAR(offCentre[1].overlap, r - 0.11*s, 1e-14);
}

TEST(TriangleMeshWall, ConvexEdgeAndVertexOfABoxGiveOneTouch)
{
    TriangleMeshWall block = box(Vec3(0, 0, 0), Vec3(1, 1, 1));
    const double r = 0.1;
    block.prepare(r);

    // beyond the edge x = z = 1, in its Voronoi region: distance 0.05
    expectOneTouch(touches(block, Vec3(1.03, 0.5, 1.04), r),
        Vec3(1, 0.5, 1), Vec3(0.6, 0, 0.8), 0.05, 1e-14);
    // the same edge near vertex (1, 1, 1), where both faces' diagonals end
    expectOneTouch(touches(block, Vec3(1.04, 0.999, 1.03), r),
        Vec3(1, 0.999, 1), Vec3(0.8, 0, 0.6), 0.05, 1e-14);
    // beyond the vertex (1, 1, 1)
    const Vec3 offset(0.03, 0.04, 0.05);
    expectOneTouch(touches(block, Vec3(1, 1, 1) + offset, r),
        Vec3(1, 1, 1), offset.normalized(), r - offset.norm(), 1e-14);
    // over the top face near the edge: a face touch only
    expectOneTouch(touches(block, Vec3(0.97, 0.5, 1.05), r),
        Vec3(0.97, 0.5, 1), Vec3(0, 0, 1), 0.05, 1e-14);
}

TEST(TriangleMeshWall, ConvexSolidGivesAtMostOneTouchAtTheTrueDistance)
{
    // Outside a convex solid there is one contact, with the distance to the
    // solid: for the box [0,1]^3 that is |max(0, |x - c| - 1/2)|.
    TriangleMeshWall block = box(Vec3(0, 0, 0), Vec3(1, 1, 1));
    const double r = 0.2;
    block.prepare(r);
    std::mt19937 random(2024);
    std::uniform_real_distribution<double> coordinate(-0.2, 1.2);
    int nTouching = 0;
    for (int sample = 0; sample < 20000; ++sample)
    {
        const Vec3 centre(coordinate(random), coordinate(random), coordinate(random));
        const Vec3 outside =
            ((centre - Vec3::Constant(0.5)).cwiseAbs() - Vec3::Constant(0.5))
           .cwiseMax(0.0);
        if (outside.isZero())
        {
            continue;               // inside the box
        }
        const double distance = outside.norm();
        const auto found = touches(block, centre, r);
        if (distance >= r)
        {
            EXPECT_TRUE(found.empty()) << centre.transpose();
            continue;
        }
        ++nTouching;
        ASSERT_EQ(found.size(), 1u) << centre.transpose();
        EXPECT_NEAR(found[0].overlap, r - distance, 1e-14);
        EXPECT_NEAR((centre - found[0].point).norm(), distance, 1e-14);
    }
    EXPECT_GT(nTouching, 5000);
}

TEST(TriangleMeshWall, ConvexTessellatedSphereGivesOneTouchAtTheNearestPoint)
{
    // Latitude-longitude sphere: planar trapezoids split in two, and fans
    // of 24 triangles around the poles. Outside the circumscribed sphere the
    // polyhedron is seen from outside a convex solid: at most one touch,
    // with the distance to the nearest triangle.
    const int nLatitudes = 12;
    const int nLongitudes = 24;
    std::vector<Vec3> vertices{{0, 0, 1}, {0, 0, -1}};
    for (int i = 1; i < nLatitudes; ++i)
    {
        const double polar = dem::pi*i/nLatitudes;
        for (int j = 0; j < nLongitudes; ++j)
        {
            const double azimuth = 2*dem::pi*j/nLongitudes;
            vertices.emplace_back
            (
                std::sin(polar)*std::cos(azimuth),
                std::sin(polar)*std::sin(azimuth), std::cos(polar)
            );
        }
    }
    auto ring = [&](int i, int j)
    {
        return 2 + (i - 1)*nLongitudes + (j % nLongitudes);
    };
    Triangles triangles;
    for (int j = 0; j < nLongitudes; ++j)
    {
        triangles.push_back({0, ring(1, j), ring(1, j + 1)});
        triangles.push_back({1, ring(nLatitudes - 1, j + 1), ring(nLatitudes - 1, j)});
        for (int i = 1; i < nLatitudes - 1; ++i)
        {
            triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
            triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
        }
    }
    TriangleMeshWall ball(vertices, triangles);
    const double r = 0.3;
    ball.prepare(r);

    std::mt19937 random(99);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> unit(0, 1);
    int nTouching = 0;
    for (int sample = 0; sample < 5000; ++sample)
    {
        const Vec3 direction =
            Vec3(gauss(random), gauss(random), gauss(random)).normalized();
        // every fifth sample straight above a pole, over its fan's vertex
        const Vec3 centre = (sample % 5 ? direction : Vec3::UnitZ())
           *(1 + 0.35*unit(random));
        double nearest = INFINITY;
        for (const auto& t : ball.triangles())
        {
            const auto closest = TriangleMeshWall::closestPointOnTriangle
            (
                centre, vertices[t[0]], vertices[t[1]], vertices[t[2]]
            );
            nearest = std::min(nearest, (centre - closest.point).norm());
        }
        const auto found = touches(ball, centre, r);
        ASSERT_EQ(found.size(), nearest < r ? 1u : 0u) << centre.transpose();
        if (nearest < r)
        {
            ++nTouching;
            EXPECT_NEAR(found[0].overlap, r - nearest, 1e-14);
        }
    }
    EXPECT_GT(nTouching, 3000);
}

TEST(TriangleMeshWall, InsideATessellatedCylinderOneTouchPerFacetColumnInReach)
{
    // Prism of 40 sides and 10 rows seen from inside: every edge is concave
    // or flat, so the contacts are exactly the side facets whose foot of the
    // perpendicular lies inside them and within reach; counted here from the
    // prism's geometry. Edges of facets beyond the nearest are not contacts
    // although they lie in front of the nearest tangent plane.
    const int nSides = 40;
    const int nRows = 10;
    const double R = 1;
    const double H = 1;
    std::vector<Vec3> vertices;
    for (int k = 0; k <= nRows; ++k)
    {
        for (int i = 0; i < nSides; ++i)
        {
            const double angle = 2*dem::pi*i/nSides;
            vertices.emplace_back(R*std::cos(angle), R*std::sin(angle), H*k/nRows);
        }
    }
    Triangles triangles;
    for (int k = 0; k < nRows; ++k)
    {
        for (int i = 0; i < nSides; ++i)
        {
            const int b0 = k*nSides + i;
            const int b1 = k*nSides + (i + 1) % nSides;
            triangles.push_back({b0, b1, b1 + nSides});
            triangles.push_back({b0, b1 + nSides, b0 + nSides});
        }
    }
    TriangleMeshWall pipe(vertices, triangles);
    const double r = 0.1;
    pipe.prepare(r);

    const double halfAngle = dem::pi/nSides;
    const double apothem = R*std::cos(halfAngle);
    const double halfWidth = R*std::sin(halfAngle);
    std::mt19937 random(5);
    std::uniform_real_distribution<double> unit(0, 1);
    int nTwo = 0;
    for (int sample = 0; sample < 20000; ++sample)
    {
        const double angle = 2*dem::pi*unit(random);
        const double rho = apothem - r*unit(random);
        const Vec3 centre(rho*std::cos(angle), rho*std::sin(angle), 0.2 + 0.6*unit(random));
        std::size_t expected = 0;
        for (int i = 0; i < nSides; ++i)
        {
            const double middle = (2*i + 1)*halfAngle;
            const double tangential = rho*std::sin(angle - middle);
            const double distance = apothem - rho*std::cos(angle - middle);
            expected += std::abs(tangential) <= halfWidth && distance < r;
        }
        const auto found = touches(pipe, centre, r);
        ASSERT_EQ(found.size(), expected) << centre.transpose();
        nTwo += expected == 2;
    }
    // the doubly touched bands at the edges (header: known limitation) are
    // a fraction of about r/(2R) of these samples
    EXPECT_NEAR(nTwo/20000.0, r/(2*R), 0.01);
}

TEST(TriangleMeshWall, SphereRestingOnTwoRidgesTouchesBoth)
{
    // saw teeth along x, extruded along y: ridges at x = 0 and 1 (z = 0.5),
    // valleys at x = -0.5, 0.5 and 1.5 (z = 0)
    const std::vector<double> xs{-0.5, 0, 0.5, 1, 1.5};
    const std::vector<double> zs{0, 0.5, 0, 0.5, 0};
    std::vector<Vec3> vertices;
    for (std::size_t i = 0; i < xs.size(); ++i)
    {
        vertices.emplace_back(xs[i], 0.0, zs[i]);
        vertices.emplace_back(xs[i], 1.0, zs[i]);
    }
    Triangles triangles;
    for (int i = 0; i + 1 < int(xs.size()); ++i)
    {
        triangles.push_back({2*i, 2*i + 2, 2*i + 3});
        triangles.push_back({2*i, 2*i + 3, 2*i + 1});
    }
    TriangleMeshWall saw(vertices, triangles);
    const double r = 0.9;
    saw.prepare(r);

    // centre over the valley, too high for the faces: the feet of the
    // perpendiculars fall beyond the ridges
    const auto found = touches(saw, Vec3(0.5, 0.5, 1.2), r);
    ASSERT_EQ(found.size(), 2u);
    const double distance = std::sqrt(0.5*0.5 + 0.7*0.7);
    for (const WallTouch& touch : found)
    {
        EXPECT_NEAR(touch.overlap, r - distance, 1e-14);
        EXPECT_NEAR(touch.point.z(), 0.5, 1e-14);
        EXPECT_NEAR(std::abs(touch.point.x() - 0.5), 0.5, 1e-14);
    }
    // a smaller sphere near a ridge: over its left face (z = x + 0.5) that
    // face only, the ridge being on the face; beyond the face, the ridge
    const double s = std::sqrt(0.5);
    expectOneTouch(touches(saw, Vec3(-0.05, 0.5, 0.52), 0.1),
        Vec3(-0.015, 0.5, 0.485), Vec3(-s, 0, s), 0.1 - 0.07*s, 1e-14);
    expectOneTouch(touches(saw, Vec3(-0.01, 0.5, 0.55), 0.1),
        Vec3(0, 0.5, 0.5), Vec3(-0.01, 0, 0.05)/std::sqrt(0.0026),
        0.1 - std::sqrt(0.0026), 1e-14);
}

TEST(TriangleMeshWall, ThinPlateTouchesOnlyTheNearFace)
{
    // box 1 x 1 x 0.01: a sphere above the top face also reaches the bottom
    // face's interior (a local minimum of the distance, but behind the top
    // contact's tangent plane)
    TriangleMeshWall plate = box(Vec3(0, 0, 0), Vec3(1, 1, 0.01));
    const double r = 0.1;
    plate.prepare(r);
    expectOneTouch(touches(plate, Vec3(0.4, 0.6, 0.05), r),
        Vec3(0.4, 0.6, 0.01), Vec3(0, 0, 1), 0.06, 1e-14);
}

TEST(TriangleMeshWall, TriangleSoupIsMergedIntoAConnectedMesh)
{
    // the 20 x 20 plane given as separate triangles, each on its own three
    // vertices, as a careless generator might: merged, it behaves as one
    const TriangleMeshWall grid = flatGrid(20, 1.0);
    std::vector<Vec3> corners;
    Triangles separate;
    for (const auto& t : grid.triangles())
    {
        const int first = int(corners.size());
        for (const int v : t) corners.push_back(grid.vertices()[v]);
        separate.push_back({first, first + 1, first + 2});
    }
    TriangleMeshWall soup(corners, separate);
    EXPECT_EQ(soup.vertices().size(), 21u*21u);
    // an already connected mesh keeps its vertices and their order
    EXPECT_EQ(grid.vertices().size(), 21u*21u);
    expectVecNear(grid.vertices()[22], Vec3(0.05, 0.05, 0), 0);

    // a wavy plane: concave in places, where unconnected facets would give
    // their edges as extra touches
    std::vector<Vec3> wavy = corners;
    for (Vec3& p : wavy) p.z() = 0.02*std::sin(7*p.x())*std::cos(5*p.y());
    TriangleMeshWall wavySoup(wavy, separate);
    const double r = 0.04;
    wavySoup.prepare(r);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(0, 1);
    int nTouches = 0;
    for (int sample = 0; sample < 2000; ++sample)
    {
        const double x = 0.1 + 0.8*unit(random);
        const double y = 0.1 + 0.8*unit(random);
        const double z = 0.02*std::sin(7*x)*std::cos(5*y) + 0.5*r;
        nTouches += int(touches(wavySoup, Vec3(x, y, z), r).size());
    }
    // facets differ by under 0.05 rad: concave bands (header) take at most
    // a few percent of the positions
    EXPECT_GE(nTouches, 2000);
    EXPECT_LE(nTouches, 2100);
}

TEST(TriangleMeshWall, FarSphereGetsNoTouchAndReturnsAtOnce)
{
    TriangleMeshWall block = box(Vec3(0, 0, 0), Vec3(1, 1, 1));
    block.prepare(0.1);
    EXPECT_TRUE(touches(block, Vec3(5, 5, 5), 0.1).empty());
    EXPECT_TRUE(touches(block, Vec3(0.5, 0.5, 1.1), 0.1).empty());
    EXPECT_TRUE(touches(block, Vec3(0.5, 0.5, 0.5), 0.1).empty());
    EXPECT_TRUE(touches(block, Vec3(NAN, 0.5, 0.5), 0.1).empty());
    std::vector<WallTouch> out;
    block.findTouchesBruteForce(Vec3(5, 5, 5), 0.1, out);
    EXPECT_TRUE(out.empty());
}

TEST(TriangleMeshWall, ShallowConcaveEdgeGivesTwoTouchesOnlyBetweenNormalPlanes)
{
    // The documented limitation: facet A in z = 0 (x < 0), facet B rising
    // at angle t from the y axis. Between the normal planes of A and B
    // through the shared edge, the foot lies inside both facets: two touches.
    const double t = 0.1;
    const std::vector<Vec3> vertices
    {
        {-1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {-1, 1, 0},
        {std::cos(t), 0, std::sin(t)}, {std::cos(t), 1, std::sin(t)}
    };
    TriangleMeshWall valley
    (
        vertices, Triangles{{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}}
    );
    const double r = 0.1;
    valley.prepare(r);
    const double h = 0.095;
    // the band is -h*tan(t) < x < 0 at height h
    EXPECT_EQ(touches(valley, Vec3(-0.5*h*std::tan(t), 0.5, h), r).size(), 2u);
    EXPECT_EQ(touches(valley, Vec3(-1.5*h*std::tan(t), 0.5, h), r).size(), 1u);
}

TEST(TriangleMeshWall, BinsGiveTheSameTouchesAsBruteForce)
{
    // A mixed mesh: rough terrain (random heights, convex and concave edges
    // of all angles), a box standing on it and a fine plane crossing both.
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<Vec3> vertices;
    Triangles triangles;
    const int n = 30;
    for (int j = 0; j <= n; ++j)
    {
        for (int i = 0; i <= n; ++i)
        {
            vertices.emplace_back(double(i)/n, double(j)/n, 0.03*unit(random));
        }
    }
    for (int j = 0; j < n; ++j)
    {
        for (int i = 0; i < n; ++i)
        {
            const int v = j*(n + 1) + i;
            triangles.push_back({v, v + 1, v + n + 2});
            triangles.push_back({v, v + n + 2, v + n + 1});
        }
    }
    auto append = [&](const TriangleMeshWall& part, const Vec3& shift)
    {
        const int offset = int(vertices.size());
        for (const Vec3& v : part.vertices()) vertices.push_back(v + shift);
        for (auto triangle : part.triangles())
        {
            for (int& index : triangle) index += offset;
            triangles.push_back(triangle);
        }
    };
    append(box(Vec3(0.3, 0.3, 0), Vec3(0.6, 0.5, 0.2)), Vec3::Zero());
    append(flatGrid(25, 0.8), Vec3(0.1, 0.1, 0.1));

    TriangleMeshWall wall(vertices, triangles);
    const double maxRadius = 0.05;
    wall.prepare(maxRadius);

    int nTouching = 0;
    int nSeveral = 0;
    for (int sample = 0; sample < 20000; ++sample)
    {
        const Vec3 centre(1.2*unit(random) - 0.1, 1.2*unit(random) - 0.1,
            0.35*unit(random) - 0.05);
        const double radius = maxRadius*(0.2 + 0.8*unit(random));
        std::vector<WallTouch> binned;
        std::vector<WallTouch> brute;
        wall.findTouches(centre, radius, binned);
        wall.findTouchesBruteForce(centre, radius, brute);
        ASSERT_EQ(binned.size(), brute.size()) << centre.transpose();
        nTouching += !binned.empty();
        nSeveral += binned.size() > 1;
        for (const WallTouch& touch : binned)
        {
            // each binned touch matches a brute-force one to 1e-14
            bool matched = false;
            for (const WallTouch& reference : brute)
            {
                matched = matched
                 || ((touch.point - reference.point).norm() < 1e-14
                  && (touch.normal - reference.normal).norm() < 1e-14
                  && std::abs(touch.overlap - reference.overlap) < 1e-14);
            }
            EXPECT_TRUE(matched) << centre.transpose();
        }
    }
    // the sample exercises touching spheres, and several contacts at once
    EXPECT_GT(nTouching, 4000);
    EXPECT_GT(nSeveral, 500);
}
