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

//- The cell holding location, walked to from seedCell across the faces
//  the point lies beyond (each step to the neighbour across the face whose
//  plane it is farthest outside of: a few steps to a nearby point); -1 when
//  the walk meets a boundary face or does not settle.
inline label walkToCell
(
    const polyMesh& mesh,
    const point& location,
    label celli
)
{
    for (int step = 0; step < 64; ++step)
    {
        label exitFace = -1;
        scalar farthest = 0;
        for (const label facei : mesh.cells()[celli])
        {
            // The face area points out of the face's owner
            const vector& area = mesh.faceAreas()[facei];
            const scalar side = mesh.faceOwner()[facei] == celli ? 1 : -1;
            const scalar beyond = side
               *((location - mesh.faceCentres()[facei]) & area)/mag(area);
            if (beyond > farthest)
            {
                farthest = beyond;
                exitFace = facei;
            }
        }
        if (exitFace < 0)
        {
            return celli;
        }
        if (!mesh.isInternalFace(exitFace))
        {
            return -1;
        }
        const label owner = mesh.faceOwner()[exitFace];
        celli = owner == celli ? mesh.faceNeighbour()[exitFace] : owner;
    }
    return -1;
}

//- The cell holding location (-1: outside the mesh): walked to from the
//  seed cell, else meshSearch's search from the seed, else its search of
//  the whole mesh.
inline label findCellFrom
(
    const meshSearch& search,
    const point& location,
    const label seedCell
)
{
    if (seedCell >= 0)
    {
        const label walked = walkToCell(search.mesh(), location, seedCell);
        if (walked >= 0)
        {
            return walked;
        }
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
