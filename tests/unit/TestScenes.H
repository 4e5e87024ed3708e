// Small builders shared by the unit tests: the SPEC §2 DRI and steel
// materials, and systems of a few particles.
#pragma once

#include "Material.H"
#include "System.H"

#include <cmath>

namespace dem
{
namespace test
{

inline Material dri(double restitution = 0.5)
{
    Material m;
    m.name = "DRI";
    m.density = 3500;
    m.shearModulus = 1e7;
    m.poissonRatio = 0.25;
    m.restitution = restitution;
    m.slidingFriction = 0.5;
    m.rollingFriction = 0.05;
    return m;
}

inline Material steel(double restitution = 0.5)
{
    Material m;
    m.name = "steel";
    m.density = 7800;
    m.poissonRatio = 0.3;
    m.shearModulus = 2e11/(2*(1 + m.poissonRatio));
    m.restitution = restitution;
    m.slidingFriction = 0.4;
    m.rollingFriction = 0.05;
    m.wall = true;
    return m;
}

// Materials 0 = particle, 1 = wall.
inline MaterialTable particleAndWall(const Material& p, const Material& w)
{
    return MaterialTable({p, w}, {}, "test");
}

// Effective Young's modulus of a pair of materials.
inline double effectiveYoungs(const Material& a, const Material& b)
{
    return 1/((1 - a.poissonRatio*a.poissonRatio)/a.youngsModulus()
            + (1 - b.poissonRatio*b.poissonRatio)/b.youngsModulus());
}

// Rayleigh time of a sphere of radius r of material m (SPEC §2).
inline double rayleighTime(const Material& m, double r)
{
    return M_PI*r*std::sqrt(m.density/m.shearModulus)
          /(0.1631*m.poissonRatio + 0.8766);
}

// A floor z = 0 with normal +z.
inline WallSet floorOnly(int material)
{
    WallSet walls;
    walls.addPlane({Vec3::Zero(), Vec3::UnitZ()}, material, "floor");
    return walls;
}

} // namespace test
} // namespace dem
