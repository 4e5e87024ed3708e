// Analytic walls: plane, cylinder and cone. Each reports the touches of a
// sphere (WallTouch.H); the contact law treats the wall as a body of
// infinite radius and mass.
#pragma once

#include "WallTouch.H"

#include <vector>

namespace dem
{

// Infinite one-sided plane; `normal` points into the particles' side. A
// sphere whose centre has passed behind the plane is still pushed back out.
struct PlaneWall
{
    Vec3 point;
    Vec3 normal;            // unit

    void findTouches
    (
        const Vec3& centre, double radius, std::vector<WallTouch>& out
    ) const;

    // Centre-to-wall distance minus radius, for the near-wall pre-filter.
    double gap(const Vec3& centre, double radius) const;
};

// Circular cylinder about the line origin + s*axis, sMin <= s <= sMax. With
// `inside` the particles are inside (a vessel wall), else outside (a post).
struct CylinderWall
{
    Vec3 origin;
    Vec3 axis;              // unit
    double radius;
    double sMin;
    double sMax;
    bool inside;

    void findTouches
    (
        const Vec3& centre, double radius, std::vector<WallTouch>& out
    ) const;

    double gap(const Vec3& centre, double radius) const;
};

// Circular cone with apex at `apex`, opening along `axis` with half-angle
// `halfAngle` (radians); only the part sMin <= s <= sMax along the axis is
// wall. With `inside` the particles are inside the cone (a hopper or chute),
// else outside (a distributor cone).
struct ConeWall
{
    Vec3 apex;
    Vec3 axis;              // unit
    double halfAngle;
    double sMin;
    double sMax;
    bool inside;

    void findTouches
    (
        const Vec3& centre, double radius, std::vector<WallTouch>& out
    ) const;

    double gap(const Vec3& centre, double radius) const;
};

} // namespace dem
