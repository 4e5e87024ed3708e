#include "VtkWriter.H"
#include "InputError.H"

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

} // namespace

void writeParticlesVtp(const std::string& fileName, const ParticleStore& p)
{
    std::ofstream os(fileName);
    if (!os)
    {
        throw InputError(fileName, "", "cannot open for writing");
    }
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
    if (!os)
    {
        throw InputError(fileName, "", "write failed");
    }
}

void writePvd
(
    const std::string& fileName,
    const std::vector<std::pair<double, std::string>>& entries
)
{
    std::ofstream os(fileName);
    if (!os)
    {
        throw InputError(fileName, "", "cannot open for writing");
    }
    os << std::setprecision(12)
       << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& e : entries)
    {
        os << "<DataSet timestep=\"" << e.first << "\" file=\"" << e.second
           << "\"/>\n";
    }
    os << "</Collection>\n</VTKFile>\n";
}

} // namespace dem
