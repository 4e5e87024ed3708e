#include "VtkWriter.H"

#include <cstdio>
#include <stdexcept>

#include <fstream>
#include <iomanip>

namespace dem
{

namespace
{

template<class Get>
void dataArray
(
    std::ostream& os,
    const char* type,
    const char* name,
    int nComponents,
    std::size_t n,
    Get get
)
{
    os << "<DataArray type=\"" << type << "\" Name=\"" << name
       << "\" NumberOfComponents=\"" << nComponents
       << "\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        get(os, i);
        os << '\n';
    }
    os << "</DataArray>\n";
}

void vec(std::ostream& os, const Vec3& v)
{
    os << v.x() << ' ' << v.y() << ' ' << v.z();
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
    std::ofstream os(partial);
    const std::size_t n = p.nLocal;
    os << std::setprecision(9)
       << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"PolyData\" version=\"0.1\""
          " byte_order=\"LittleEndian\">\n<PolyData>\n"
       << "<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
       << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
       << "<Points>\n";
    dataArray(os, "Float64", "position", 3, n,
        [&](std::ostream& o, std::size_t i) { vec(o, p.position[i]); });
    os << "</Points>\n<Verts>\n";
    dataArray(os, "Int64", "connectivity", 1, n,
        [](std::ostream& o, std::size_t i) { o << i; });
    dataArray(os, "Int64", "offsets", 1, n,
        [](std::ostream& o, std::size_t i) { o << i + 1; });
    os << "</Verts>\n<PointData Scalars=\"diameter\" Vectors=\"velocity\">\n";
    dataArray(os, "Int64", "id", 1, n,
        [&](std::ostream& o, std::size_t i) { o << p.id[i]; });
    dataArray(os, "Float64", "diameter", 1, n,
        [&](std::ostream& o, std::size_t i) { o << 2*p.radius[i]; });
    dataArray(os, "Float64", "velocity", 3, n,
        [&](std::ostream& o, std::size_t i) { vec(o, p.velocity[i]); });
    dataArray(os, "Float64", "angularVelocity", 3, n,
        [&](std::ostream& o, std::size_t i) { vec(o, p.angularVelocity[i]); });
    dataArray(os, "Int32", "sizeClass", 1, n,
        [&](std::ostream& o, std::size_t i) { o << p.sizeClass[i]; });
    dataArray(os, "Int32", "material", 1, n,
        [&](std::ostream& o, std::size_t i) { o << p.material[i]; });
    os << "</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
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
