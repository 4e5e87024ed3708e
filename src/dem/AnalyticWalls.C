#include "AnalyticWalls.H"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace dem
{

namespace
{

constexpr double farAway = std::numeric_limits<double>::max();

// Unit vector normal to `axis` towards p (any normal if p is on the axis).
Vec3 radialDirection(const Vec3& p, const Vec3& axis)
{
    const double length = p.norm();
    if (length > 0)
    {
        return p/length;
    }
    return axis.unitOrthogonal();
}

} // namespace

// Plane

double PlaneWall::gap(const Vec3& centre, double radius) const
{
    return (centre - point).dot(normal) - radius;
}

void PlaneWall::findTouches
(
    const Vec3& centre, double radius, std::vector<WallTouch>& out
) const
{
    const double distance = (centre - point).dot(normal);
    if (distance < radius)
    {
        out.push_back({centre - distance*normal, normal, radius - distance});
    }
}

// Cylinder

double CylinderWall::gap(const Vec3& centre, double r) const
{
    const Vec3 d = centre - origin;
    const double s = d.dot(axis);
    if (s < sMin - r || s > sMax + r)
    {
        return farAway;
    }
    const double rho = (d - s*axis).norm();
    return (inside ? radius - rho : rho - radius) - r;
}

void CylinderWall::findTouches
(
    const Vec3& centre, double r, std::vector<WallTouch>& out
) const
{
    const Vec3 d = centre - origin;
    const double s = d.dot(axis);
    if (s < sMin || s > sMax)
    {
        return;
    }
    const Vec3 radial = d - s*axis;
    const double rho = radial.norm();
    const double distance = inside ? radius - rho : rho - radius;
    if (distance < r)
    {
        const Vec3 outward = radialDirection(radial, axis);
        const Vec3 point = origin + s*axis + radius*outward;
        out.push_back({point, inside ? -outward : outward, r - distance});
    }
}

// Cone: in the half-plane through the axis and the centre, with coordinates
// s along the axis and rho from it, the cone is the ray rho = s tan(alpha);
// its unit normal towards the inside (small rho) is (sin a, -cos a).

double ConeWall::gap(const Vec3& centre, double r) const
{
    const Vec3 d = centre - apex;
    const double s = d.dot(axis);
    if (s < sMin - 2*r || s > sMax + 2*r)
    {
        return farAway;
    }
    const double rho = (d - s*axis).norm();
    const double insideDistance =
        s*std::sin(halfAngle) - rho*std::cos(halfAngle);
    return (inside ? insideDistance : -insideDistance) - r;
}

void ConeWall::findTouches
(
    const Vec3& centre, double r, std::vector<WallTouch>& out
) const
{
    const Vec3 d = centre - apex;
    const double s = d.dot(axis);
    const Vec3 radial = d - s*axis;
    const double rho = radial.norm();
    const double sinA = std::sin(halfAngle), cosA = std::cos(halfAngle);
    const double insideDistance = s*sinA - rho*cosA;
    const double distance = inside ? insideDistance : -insideDistance;
    if (distance >= r)
    {
        return;
    }
    // Foot of the perpendicular on the cone line, and its axial position.
    const double footS = s - insideDistance*sinA;
    const double footRho = rho + insideDistance*cosA;
    if (footS < sMin || footS > sMax || footRho < 0)
    {
        return;
    }
    const Vec3 outward = radialDirection(radial, axis);
    const Vec3 point = apex + footS*axis + footRho*outward;
    const Vec3 inwardNormal = sinA*axis - cosA*outward;
    out.push_back
    (
        {point, inside ? inwardNormal : Vec3(-inwardNormal), r - distance}
    );
}

} // namespace dem
