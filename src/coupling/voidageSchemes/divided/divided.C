#include "divided.H"
#include "addToRunTimeSelectionTable.H"
#include "entryChecks.H"

namespace Foam
{
namespace voidageSchemes
{

defineTypeNameAndDebug(divided, 0);
addToRunTimeSelectionTable(voidageScheme, divided, dictionary);

namespace
{

// The centre, then 14 directions (6 axes, 8 diagonals) at the middle
// radius (by volume) of each of two shells: 29 parts of equal volume.
std::vector<dem::Vec3> unitSatellites()
{
    std::vector<dem::Vec3> directions;
    for (int d = 0; d < 3; ++d)
    {
        for (const double sign : {-1.0, 1.0})
        {
            dem::Vec3 e = dem::Vec3::Zero();
            e[d] = sign;
            directions.push_back(e);
        }
    }
    for (const double x : {-1.0, 1.0})
    {
        for (const double y : {-1.0, 1.0})
        {
            for (const double z : {-1.0, 1.0})
            {
                directions.push_back(dem::Vec3(x, y, z).normalized());
            }
        }
    }
    std::vector<dem::Vec3> points{dem::Vec3::Zero()};
    for (const double shellMiddle : {8.0/29, 22.0/29})
    {
        const double r = std::cbrt(shellMiddle);
        for (const dem::Vec3& e : directions)
        {
            points.push_back(r*e);
        }
    }
    return points;
}

} // namespace


void addDividedWeights
(
    const meshSearch& search,
    const dem::PeriodicBoundary& periodic,
    const dem::Vec3& position,
    scalar radius,
    label centreCell,
    const Eigen::Matrix3d& centreRotation,
    particleWeights& out
)
{
    static const std::vector<dem::Vec3> satellites = unitSatellites();
    const label first = out.size();
    for (const dem::Vec3& s : satellites)
    {
        out.addPart
        (
            search, periodic, position + radius*s, 1.0/satellites.size(),
            centreCell, centreRotation, first
        );
    }
}


divided::divided
(
    const fvMesh& mesh,
    const meshSearch& search,
    const dictionary& dict,
    const dem::System&
)
:
    voidageScheme(mesh, search, readSmoothingPasses(dict))
{
    checkKeywords(dict, {"scheme", "smoothingPasses", "minimum"});
}


void divided::addWeights
(
    const dem::PeriodicBoundary& periodic,
    const dem::Vec3& position,
    scalar radius,
    label centreCell,
    const Eigen::Matrix3d& centreRotation,
    particleWeights& out
) const
{
    addDividedWeights
    (
        search_, periodic, position, radius, centreCell, centreRotation, out
    );
}


void divided::describe(Ostream& os) const
{
    os  << "divided (29 parts), " << smoothingPasses_ << " smoothing passes";
}

} // End namespace voidageSchemes
} // End namespace Foam
