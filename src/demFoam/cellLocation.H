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
    each searched from the cell it held in the previous pass.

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

//- A DEM vector as an OpenFOAM vector.
inline vector toVector(const dem::Vec3& v)
{
    return vector(v.x(), v.y(), v.z());
}


class particleCellTracker
{
    const meshSearch& search_;
    std::unordered_map<dem::Label, label> previous_, current_;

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
        const label celli = findCellFrom
        (
            search_, toVector(x), last == previous_.end() ? -1 : last->second
        );
        if (celli >= 0)
        {
            current_[id] = celli;
        }
        return celli;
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
