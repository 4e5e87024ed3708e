/*---------------------------------------------------------------------------*\
  burdenFoam: voidageScheme

Description
    How the particles' volume becomes the gas's void fraction eps = 1 -
    alpha (doc/theory.md §3), run-time selectable (couplingProperties:
    voidage { scheme <name>; ... }), in two parts:

      - the deposit: each particle i gives its volume V_i to cells c with
        weights w_ic >= 0, sum_c w_ic = 1 (addWeights); the same weights
        carry the drag between the particle and the gas, so the drag the
        particles feel and the gas feels balance in every cell;
      - the average: a linear operator G on cell fields (average) that
        keeps sum_c V_c alpha_c and is self-adjoint in the volume-weighted
        product, sum_c V_c a_c (G b)_c = sum_c V_c (G a)_c b_c. The solid
        fraction of continuity and drag is G(alpha_mapped); a particle's
        void fraction is sum_c w_ic eps_c.

    Schemes (one folder each):
      - centre: particle in the cell of its centre; smoothingPasses n of
        the face-neighbour average (below);
      - divided: the sphere cut into 29 parts of equal volume, each in the
        cell of its satellite point; smoothingPasses as centre;
      - diffusion: centre deposit, then a diffusion of the solid fraction
        over a physical length, independent of the cells (diffusion.H).

    The exchange. With averagedExchange() false the drag goes between a
    particle and the cells of its weights, and model B's gas feels
    -(1 - eps_p) grad(p) with eps_p the unaveraged mapped void fraction:
    both balance cell by cell. With it true (diffusion) the exchange is
    averaged too: the gas feels the averaged drag, G of the deposited
    coefficient sum_i w_ic K_i/V_c and of sum_i w_ic K_i v_i/V_c, and
    eps_p = eps; each particle sees the averaged gas velocity G(U) and
    feels the averaged gradient G(grad p) at its weights (averageVector).
    By the self-adjointness, sum_c V_c a_c (G b)_c = sum_c V_c (G a)_c b_c,
    the two sides then balance summed over the mesh: exactly (to the
    averaging's solver tolerance) in a box; in a rotational sector the
    component along the axis, while the horizontal components differ by
    the turn of the averaged vectors across the cyclic faces (the drag per
    volume is a scalar times a vector averaged in turned frames), about
    1e-4 of the exchange in the tests. Without it cells
    thinner than the particles would see the drag of the particles whose
    centres they hold: a resistance as uneven as the raw deposit, which the
    gas flows around.

    Smoothing passes (centre, divided): across face f of cells P, N the
    volume m_f (alpha_N - alpha_P), m_f = min(V_P/(2 F_P), V_N/(2 F_N))
    with F the number of faces of a cell, moves from N to P (cyclic and
    processor faces too); each pass keeps sum alpha V and keeps alpha
    between its neighbours' extremes. Its length is the cells', n^(1/2)
    cells per pass count.

SourceFiles
    voidageScheme.C

\*---------------------------------------------------------------------------*/

#ifndef voidageScheme_H
#define voidageScheme_H

#include "fvMesh.H"
#include "volFields.H"
#include "meshSearch.H"
#include "runTimeSelectionTables.H"

#include "System.H"

#include <vector>

namespace Foam
{

//- Unit vector along the DEM's gravity (the z axis without gravity)
inline vector gravityDirection(const dem::System& dem)
{
    const dem::Vec3& g = dem.gravity();
    return g.norm() > 0
      ? vector(g.x(), g.y(), g.z())/g.norm()
      : vector(0, 0, 1);
}


//- The cells a particle's volume went to, and how much of it each got
struct particleWeights
{
    std::vector<label> cell;
    std::vector<scalar> weight;
    //- Turns the particle's vectors into the cell's frame (periodic images)
    std::vector<Eigen::Matrix3d> rotation;

    void clear()
    {
        cell.clear();
        weight.clear();
        rotation.clear();
    }
    void add(label c, scalar w, const Eigen::Matrix3d& r)
    {
        cell.push_back(c);
        weight.push_back(w);
        rotation.push_back(r);
    }
    label size() const { return label(cell.size()); }

    //- Adds the part `weight` of a particle whose centre is in centreCell
    //  at the point `position + offset` (periodically wrapped), merged with
    //  the particle's entries from `first` on; a point outside the mesh
    //  (beyond a wall) counts in the centre's cell.
    void addPart
    (
        const meshSearch& search,
        const dem::PeriodicBoundary& periodic,
        const dem::Vec3& point,
        scalar weight,
        label centreCell,
        const Eigen::Matrix3d& centreRotation,
        label first
    );
};


class voidageScheme
{
protected:

    const fvMesh& mesh_;
    const meshSearch& search_;
    const label smoothingPasses_;

    //- Entry smoothingPasses of dict, in [0, 100] (default 0)
    static label readSmoothingPasses(const dictionary& dict);

public:

    TypeName("voidageScheme");

    declareRunTimeSelectionTable
    (
        autoPtr,
        voidageScheme,
        dictionary,
        (
            const fvMesh& mesh,
            const meshSearch& search,
            const dictionary& dict,
            const dem::System& dem
        ),
        (mesh, search, dict, dem)
    );

    voidageScheme
    (
        const fvMesh& mesh,
        const meshSearch& search,
        label smoothingPasses
    );

    //- The scheme named by entry 'scheme' of the voidage dictionary
    static autoPtr<voidageScheme> New
    (
        const fvMesh& mesh,
        const meshSearch& search,
        const dictionary& dict,
        const dem::System& dem
    );

    virtual ~voidageScheme() = default;

    //- Appends the weights of a particle of the given radius at the raw
    //  DEM position, whose wrapped centre is in centreCell (rotation
    //  centreRotation into its frame)
    virtual void addWeights
    (
        const dem::PeriodicBoundary& periodic,
        const dem::Vec3& position,
        scalar radius,
        label centreCell,
        const Eigen::Matrix3d& centreRotation,
        particleWeights& out
    ) const = 0;

    //- The average G of a solid fraction (in place); here the smoothing
    //  passes
    virtual void average(scalarField& alpha) const;

    virtual bool averagedExchange() const { return false; }

    //- G applied to a vector field (gas velocity, pressure gradient, drag
    //  force density) when averagedExchange(); else the identity
    virtual void averageVector(vectorField&) const {}

    //- One line naming the scheme and its settings
    virtual void describe(Ostream& os) const = 0;
};

} // End namespace Foam

#endif
