// One geometric contact between a sphere and a wall primitive.
#pragma once

#include "Types.H"

namespace dem
{

// Geometry of a sphere touching a wall: the wall point closest to the
// sphere centre, the unit normal pointing from that point to the centre,
// and the overlap (radius minus centre-to-wall distance, > 0 when touching).
struct WallTouch
{
    Vec3 point;
    Vec3 normal;
    double overlap;
};

} // namespace dem
