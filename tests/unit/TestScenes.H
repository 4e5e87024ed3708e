// Small builders shared by the unit tests: the doc/theory.md §2 DRI and steel
// materials, and systems of a few particles.
#pragma once

#include "Material.H"
#include "Simulation.H"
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

// Rayleigh time of a sphere of radius r of material m (doc/theory.md §2).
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

// A 45° sector about the z axis, from the x axis.
inline PeriodicBoundary eighthSector()
{
    return PeriodicBoundary::rotational
    (
        Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), 8
    );
}

// DRI in a 45° sector of radius R with a steel floor and wall, under
// gravity, at 20% of the Rayleigh time of 5 mm spheres, skin 1.25 mm.
inline System walledSector(double R)
{
    const Material p = dri(), w = steel();
    WallSet walls = floorOnly(1);
    walls.addCylinder
    (
        {Vec3::Zero(), Vec3::UnitZ(), R, -0.01, 1.0, true}, 1, "wall"
    );
    return System
    (
        particleAndWall(p, w), std::move(walls), eighthSector(),
        Vec3(0, 0, -9.81), 0.2*rayleighTime(p, 0.0025), 0.00125
    );
}

// The 5/8/11 mm mix (equal mass fractions) poured into the sector of
// `system` (walledSector) from a box over its floor, z from 0.01 m to top,
// mass over [0, duration] at the given velocity.
inline Simulation sectorPour
(
    System system,
    double top,
    double mass,
    double duration,
    const Vec3& velocity,
    std::uint64_t seed
)
{
    InsertionRegion region;
    region.lower = Vec3(0, 0, 0.01);
    region.upper = Vec3(0.1, 0.0707, top);
    std::vector<SizeClass> mix =
    {
        {"d5", 0.005, 1.0/3, 0}, {"d8", 0.008, 1.0/3, 0},
        {"d11", 0.011, 1.0/3, 0}
    };
    std::vector<Inserter> inserters;
    inserters.emplace_back
    (
        "pour", region, mix, mass/duration, 0.0, duration, velocity, seed
    );
    return Simulation
    (
        std::move(system), std::move(inserters), {}, Vec3::Constant(-1),
        Vec3::Constant(1)
    );
}

} // namespace test
} // namespace dem
