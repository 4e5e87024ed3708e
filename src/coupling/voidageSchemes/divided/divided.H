/*---------------------------------------------------------------------------*\
  burdenFoam: voidageSchemes::divided

Description
    Divided deposit: the sphere is cut into 29 parts of equal volume (a
    centre ball of radius R (1/29)^(1/3), and two shells, each split into
    14 parts along the 6 axis and 8 diagonal directions); each part counts
    in the cell of its satellite point (the centre, and the 14 directions
    at radii R (8/29)^(1/3) and R (22/29)^(1/3), the middles of the shells
    by volume). A satellite outside the mesh (beyond a wall) counts in the
    centre's cell. Then smoothingPasses as centre. Right for cells of 1.5
    to 3 particle diameters; 29 cell searches per particle.

    voidage { scheme divided; smoothingPasses 1; minimum 0.3; }

SourceFiles
    divided.C

\*---------------------------------------------------------------------------*/

#ifndef voidageSchemes_divided_H
#define voidageSchemes_divided_H

#include "voidageScheme.H"

namespace Foam
{
namespace voidageSchemes
{

//- Appends the divided deposit's weights of one particle (used by the
//  schemes that deposit so)
void addDividedWeights
(
    const meshSearch& search,
    const dem::PeriodicBoundary& periodic,
    const dem::Vec3& position,
    scalar radius,
    label centreCell,
    const Eigen::Matrix3d& centreRotation,
    particleWeights& out
);


class divided
:
    public voidageScheme
{
public:

    TypeName("divided");

    divided
    (
        const fvMesh& mesh,
        const meshSearch& search,
        const dictionary& dict,
        const dem::System& dem
    );

    void addWeights
    (
        const dem::PeriodicBoundary& periodic,
        const dem::Vec3& position,
        scalar radius,
        label centreCell,
        const Eigen::Matrix3d& centreRotation,
        particleWeights& out
    ) const override;

    void describe(Ostream& os) const override;
};

} // End namespace voidageSchemes
} // End namespace Foam

#endif
