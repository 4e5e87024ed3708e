/*---------------------------------------------------------------------------*\
  burdenFoam: cellLocation

Description
    Locating DEM particles in the cells of a mesh.

    findCellFrom: the cell holding a point, searched from a seed cell (the
    one that held the particle last time). meshSearch's walk from a seed goes to the
    neighbour whose centre is nearest the point and gives up (-1) where no
    neighbour is nearer, which happens inside the mesh, e.g. among the
    skewed cells next to a sector's axis; the octree search then decides.
    So -1 means outside the mesh, never "the walk got stuck".

    particleCellTracker: the cells of particles by id over repeated passes,
    each searched from the cell it held in the previous pass. A particle
    that has moved less than half its clearance in its cell (the distance
    from where it was found to the nearest face plane) since it was found
    is still in that cell and is not searched again: a packed bed's
    particles barely move between passes. (Half: a face that is not quite
    flat lies off its plane by a little.)

\*---------------------------------------------------------------------------*/

#ifndef cellLocation_H
#define cellLocation_H

#include "meshSearch.H"

#include "Types.H"

#include <unordered_map>

namespace Foam
{

inline label findCellFrom
(
    const meshSearch& search,
    const point& location,
    const label seedCell
)
{
    if (seedCell >= 0)
    {
        const label celli = search.findCell(location, seedCell);
        if (celli >= 0)
        {
            return celli;
        }
    }
    return search.findCell(location, -1);
}

//- The distance from a point in cell celli to the nearest plane of its
//  faces (through the face centre, normal to the face area); <= 0 if the
//  point is not inside all of them.
inline scalar cellClearance
(
    const polyMesh& mesh,
    const label celli,
    const point& location
)
{
    scalar clearance = GREAT;
    for (const label facei : mesh.cells()[celli])
    {
        // The face area points out of the face's owner
        const vector& area = mesh.faceAreas()[facei];
        const scalar side = mesh.faceOwner()[facei] == celli ? 1 : -1;
        clearance = min
        (
            clearance,
            side*((mesh.faceCentres()[facei] - location) & area)
           /(mag(area) + VSMALL)
        );
    }
    return clearance;
}

//- A DEM vector as an OpenFOAM vector.
inline vector toVector(const dem::Vec3& v)
{
    return vector(v.x(), v.y(), v.z());
}


//- Where a particle was found: its cell (-1: outside the mesh), the point,
//  and how far it may move and still be in that cell (half its clearance
//  there; 0 outside).
struct cellFound
{
    label cell;
    dem::Vec3 position;
    scalar reach;

    bool holds(const dem::Vec3& x) const
    {
        return (x - position).squaredNorm() <= reach*reach;
    }
};

//- The cell holding x, searched from a seed cell (findCellFrom).
inline cellFound locate
(
    const meshSearch& search,
    const dem::Vec3& x,
    const label seedCell
)
{
    const point location = toVector(x);
    const label celli = findCellFrom(search, location, seedCell);
    const scalar reach = celli >= 0
      ? max(0.5*cellClearance(search.mesh(), celli, location), 0.0) : 0.0;
    return {celli, x, reach};
}


class particleCellTracker
{
    const meshSearch& search_;
    std::unordered_map<dem::Label, cellFound> previous_, current_;

public:

    explicit particleCellTracker(const meshSearch& search)
    :
        search_(search)
    {}

    //- The cell of particle `id` at x (-1: outside the mesh), remembered
    //  as the seed of the next pass.
    label find(const dem::Label id, const dem::Vec3& x)
    {
        const auto last = previous_.find(id);
        const cellFound found =
            last != previous_.end() && last->second.holds(x)
          ? last->second
          : locate(search_, x, last == previous_.end() ? -1 : last->second.cell);
        if (found.cell >= 0)
        {
            current_[id] = found;
        }
        return found.cell;
    }

    //- Ends a pass: the cells found in it seed the next one.
    void endPass()
    {
        previous_.swap(current_);
        current_.clear();
        current_.reserve(previous_.size());
    }
};

} // End namespace Foam

#endif
