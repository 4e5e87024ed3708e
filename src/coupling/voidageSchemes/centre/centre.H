/*---------------------------------------------------------------------------*\
  burdenFoam: voidageSchemes::centre

Description
    Particle-in-cell deposit: the whole volume of a particle goes to the
    cell of its centre (w = 1 there), then smoothingPasses of the
    face-neighbour average (voidageScheme.H). Right for cells of two or
    more particle diameters.

    voidage { scheme centre; smoothingPasses 1; minimum 0.3; }

SourceFiles
    centre.C

\*---------------------------------------------------------------------------*/

#ifndef voidageSchemes_centre_H
#define voidageSchemes_centre_H

#include "voidageScheme.H"

namespace Foam
{
namespace voidageSchemes
{

class centre
:
    public voidageScheme
{
public:

    TypeName("centre");

    centre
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
