/*---------------------------------------------------------------------------*\
  burdenFoam: cellLocation

Description
    The cell holding a point, searched from a seed cell (the one that held
    the particle last time). meshSearch's walk from a seed goes to the
    neighbour whose centre is nearest the point and gives up (-1) where no
    neighbour is nearer, which happens inside the mesh, e.g. among the
    skewed cells next to a sector's axis; the octree search then decides.
    So -1 means outside the mesh, never "the walk got stuck".

\*---------------------------------------------------------------------------*/

#ifndef cellLocation_H
#define cellLocation_H

#include "meshSearch.H"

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

} // End namespace Foam

#endif
