/*---------------------------------------------------------------------------*\
  burdenFoam: voidageSchemes::diffusion

Description
    The solid fraction averaged over a physical length, not over the cells
    (after P. Sun and H. Xiao, "Diffusion-based coarse graining in hybrid
    continuum-discrete solvers: theoretical formulation and a priori tests",
    Int. J. Multiphase Flow 77 (2015) 142-157; and Capecelatro and
    Desjardins, J. Comput. Phys. 238 (2013) 1-31, for the same filter in
    CFD-DEM). The particles are deposited (deposit:
      - layered (the default): the sphere cut across gravity into 7 slabs
        of equal volume, each in the cell of its centroid on the vertical
        line through the centre (7 cell searches, exact in height to the
        slab: what a stratified burden on cells thinner than its particles
        needs; across, the diffusion spreads it);
      - divided: as divided.H (29 searches);
      - centre: the centre's cell (one search)),
    then the mapped solid fraction alpha_0 is diffused over a pseudo-time
    T = 1:

        d(alpha)/d(tau) = div(D grad(alpha)),   D = diag(L_h^2, L_h^2, L_v^2)/2

    (horizontal h, vertical v: along gravity). On an unbounded domain this
    is the convolution with a Gaussian of standard deviation L_h across and
    L_v along gravity, whatever the cells, so cells may be smaller than the
    particles. It is integrated in n implicit Euler steps (the kernel of n
    steps is the product of n screened-Poisson kernels; its variance is the
    Gaussian's for every n, its tails approach it as n grows):

        (I - D/n Laplacian) alpha_(k+1) = alpha_k,   k = 0 .. n-1

    with the face-normal diffusivity n_f.D.n_f, Gauss linear uncorrected
    (a symmetric matrix: the operator is self-adjoint in the volume-weighted
    product, voidageScheme.H), zero flux through the mesh's walls, inlets
    and outlets (the particle volume is reflected, not lost), cyclic and
    processor faces coupled, and no flux through a face whose two cell
    centres lie on opposite sides of a DEM plane wall (a floor or plate:
    no solid below it). The solve keeps sum V alpha to the solver's
    tolerance; a final rescale makes it exact to round-off.

    The exchange is averaged with the same operator (averagedExchange(),
    voidageScheme.H): the gas feels the averaged drag and model B's
    pressure term uses the averaged void fraction; each particle sees the
    averaged gas velocity and feels the averaged pressure gradient.

    Lengths for a burden: a layer of particles is stratified, its solid
    fraction changes over a fraction of a diameter in height and slowly
    across. A vertical length of about d/5 with cells of about d/2 in height
    and the divided deposit keeps a 40 mm bed of 5-11 mm particles within a
    few per cent of its own layered Ergun pressure drop, wherever the cell
    faces fall (doc/theory.md §3); a length across of about d smooths cells
    narrower than the particles.

    voidage
    {
        scheme          diffusion;
        deposit         layered;    // or divided, centre (default layered)
        length          0.008;      // m: L_h, standard deviation across gravity
        verticalLength  0.002;      // m: L_v, along gravity (default L_h)
        steps           2;          // implicit steps n, 1-20 (default 2)
        minimum         0.3;
    }

SourceFiles
    diffusion.C

\*---------------------------------------------------------------------------*/

#ifndef voidageSchemes_diffusion_H
#define voidageSchemes_diffusion_H

#include "voidageScheme.H"
#include "surfaceFields.H"
#include "Enum.H"

namespace Foam
{
namespace voidageSchemes
{

class diffusion
:
    public voidageScheme
{
    enum class depositKind { layered, divided, centre };
    static const Enum<depositKind> depositNames;
    depositKind deposit_;

    //- Unit vector along gravity (the z axis without gravity)
    vector down_;

    //- Centroids of the layered deposit's slabs, in units of the radius
    //  along down_ from the centre
    std::vector<scalar> slabCentroids_;
    scalar length_;
    scalar verticalLength_;
    label steps_;

    //- n_f.D.n_f/n on every face, zero across a DEM plane wall [m^2]
    surfaceScalarField diffusivity_;

    //- Faces across which no solid diffuses (DEM plane walls)
    label nBarrierFaces_;

    void setDiffusivity(const dem::System& dem);

    void addLayeredWeights
    (
        const dem::PeriodicBoundary& periodic,
        const dem::Vec3& position,
        scalar radius,
        label centreCell,
        const Eigen::Matrix3d& centreRotation,
        particleWeights& out
    ) const;

    //- The n implicit diffusion steps on a cell field (in place)
    template<class Type>
    void diffuse(Field<Type>& values) const;

public:

    TypeName("diffusion");

    diffusion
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

    void average(scalarField& alpha) const override;

    bool averagedExchange() const override { return true; }

    void averageVector(vectorField& field) const override;

    void describe(Ostream& os) const override;
};

} // End namespace voidageSchemes
} // End namespace Foam

#endif
