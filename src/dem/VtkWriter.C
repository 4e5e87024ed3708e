#include "VtkWriter.H"

#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include <fstream>
#include <iomanip>

#include <zlib.h>

namespace dem
{

namespace
{

// The arrays of a .vtp in VTK's appended binary form, each compressed with
// zlib (vtkZLibDataCompressor, one block per array): ParaView reads it, and
// a resting bed's file is about a third of its ASCII form. Values are
// written in single precision (4 bytes), enough to look at.
class AppendedArrays
{
public:
    // Declares the array in the XML (os) and appends its data.
    template<class T>
    void add
    (
        std::ostream& os,
        const char* type,
        const char* name,
        int nComponents,
        const std::vector<T>& values
    )
    {
        os << "<DataArray type=\"" << type << "\" Name=\"" << name
           << "\" NumberOfComponents=\"" << nComponents
           << "\" format=\"appended\" offset=\"" << data_.size() << "\"/>\n";
        const std::size_t raw = values.size()*sizeof(T);
        if (raw == 0)
        {
            const std::uint64_t none[3] = {0, 0, 0};     // no blocks
            data_.append(reinterpret_cast<const char*>(none), sizeof(none));
            return;
        }
        uLongf packed = compressBound(uLong(raw));
        std::string block(packed, '\0');
        compress2
        (
            reinterpret_cast<Bytef*>(&block[0]), &packed,
            reinterpret_cast<const Bytef*>(values.data()), uLong(raw), 1
        );
        // header: blocks, block size, last block's size, compressed sizes
        const std::uint64_t header[4] = {1, raw, raw, packed};
        data_.append(reinterpret_cast<const char*>(header), sizeof(header));
        data_.append(block.data(), packed);
    }

    void write(std::ostream& os) const
    {
        os << "<AppendedData encoding=\"raw\">\n_";
        os.write(data_.data(), std::streamsize(data_.size()));
        os << "\n</AppendedData>\n";
    }

private:
    std::string data_;
};

template<class T, class Get>
std::vector<T> gather(std::size_t n, int nComponents, Get get)
{
    std::vector<T> values(n*nComponents);
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int c = 0; c < nComponents; ++c)
        {
            values[i*nComponents + c] = T(get(i, c));
        }
    }
    return values;
}

// Written beside and renamed into place, so that a file under its own name
// is always whole (a full disk or a stop mid-write leaves none).
void replaceWith(const std::string& partial, const std::string& fileName, bool ok)
{
    if (!ok || std::rename(partial.c_str(), fileName.c_str()) != 0)
    {
        std::remove(partial.c_str());
        throw std::runtime_error
        (
            "cannot write " + fileName + " (folder not writable, or disk full?)"
        );
    }
}

} // namespace

bool completeVtkFile(const std::string& fileName)
{
    std::ifstream is(fileName, std::ios::binary | std::ios::ate);
    const std::string closing = "</VTKFile>\n";
    if (!is || is.tellg() < std::streamoff(closing.size()))
    {
        return false;
    }
    is.seekg(-std::streamoff(closing.size()), std::ios::end);
    std::string tail(closing.size(), ' ');
    is.read(&tail[0], tail.size());
    return is && tail == closing;
}

void writeParticlesVtp(const std::string& fileName, const ParticleStore& p)
{
    const std::string partial = fileName + ".writing";
    std::ofstream os(partial, std::ios::binary);
    const std::size_t n = p.nLocal;
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"PolyData\" version=\"1.0\""
          " byte_order=\"LittleEndian\" header_type=\"UInt64\""
          " compressor=\"vtkZLibDataCompressor\">\n<PolyData>\n"
       << "<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
       << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
       << "<Points>\n";
    AppendedArrays arrays;
    auto vector = [&](const std::vector<Vec3>& v)
    {
        return gather<float>(n, 3, [&](std::size_t i, int c) { return v[i][c]; });
    };
    arrays.add(os, "Float32", "position", 3, vector(p.position));
    os << "</Points>\n<Verts>\n";
    arrays.add(os, "Int64", "connectivity", 1,
        gather<std::int64_t>(n, 1, [](std::size_t i, int) { return i; }));
    arrays.add(os, "Int64", "offsets", 1,
        gather<std::int64_t>(n, 1, [](std::size_t i, int) { return i + 1; }));
    os << "</Verts>\n<PointData Scalars=\"diameter\" Vectors=\"velocity\">\n";
    arrays.add(os, "Int64", "id", 1,
        gather<std::int64_t>(n, 1, [&](std::size_t i, int) { return p.id[i]; }));
    arrays.add(os, "Float32", "diameter", 1,
        gather<float>(n, 1, [&](std::size_t i, int) { return 2*p.radius[i]; }));
    arrays.add(os, "Float32", "velocity", 3, vector(p.velocity));
    arrays.add(os, "Float32", "angularVelocity", 3, vector(p.angularVelocity));
    arrays.add(os, "Int32", "sizeClass", 1,
        gather<std::int32_t>(n, 1, [&](std::size_t i, int) { return p.sizeClass[i]; }));
    arrays.add(os, "Int32", "material", 1,
        gather<std::int32_t>(n, 1, [&](std::size_t i, int) { return p.material[i]; }));
    arrays.add(os, "UInt8", "asleep", 1,
        gather<std::uint8_t>(n, 1, [&](std::size_t i, int) { return p.asleep[i]; }));
    os << "</PointData>\n</Piece>\n</PolyData>\n";
    arrays.write(os);
    os << "</VTKFile>\n";
    os.close();
    replaceWith(partial, fileName, bool(os));
}

void writePvd
(
    const std::string& fileName,
    const std::vector<std::pair<double, std::string>>& entries
)
{
    const std::string partial = fileName + ".writing";
    std::ofstream os(partial);
    os << std::setprecision(12)
       << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& e : entries)
    {
        os << "<DataSet timestep=\"" << e.first << "\" file=\"" << e.second
           << "\"/>\n";
    }
    os << "</Collection>\n</VTKFile>\n";
    os.close();
    replaceWith(partial, fileName, bool(os));
}

} // namespace dem
