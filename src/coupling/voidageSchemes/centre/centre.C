#include "centre.H"
#include "addToRunTimeSelectionTable.H"
#include "entryChecks.H"

namespace Foam
{
namespace voidageSchemes
{

defineTypeNameAndDebug(centre, 0);
addToRunTimeSelectionTable(voidageScheme, centre, dictionary);


centre::centre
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


void centre::addWeights
(
    const dem::PeriodicBoundary&,
    const dem::Vec3&,
    scalar,
    label centreCell,
    const Eigen::Matrix3d& centreRotation,
    particleWeights& out
) const
{
    out.add(centreCell, 1, centreRotation);
}


void centre::describe(Ostream& os) const
{
    os  << "centre, " << smoothingPasses_ << " smoothing passes";
}

} // End namespace voidageSchemes
} // End namespace Foam
