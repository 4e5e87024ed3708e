// Hooks of the DEM for the coupled solver: the per-particle external force
// (ParticleStore::externalForce, the gas's drag and pressure-gradient
// force) and the image of a point in the periodic domain
// (PeriodicBoundary::wrappedPoint, for locating particles in the mesh).
#include "System.H"
#include "TestScenes.H"

#include <gtest/gtest.h>
#include <random>

using namespace dem;

namespace
{

System freeSystem(PeriodicBoundary periodic = PeriodicBoundary())
{
    return System
    (
        MaterialTable({test::dri()}, {}, "test"), WallSet(),
        std::move(periodic), Vec3::Zero(), 1e-5, 1e-3
    );
}

} // namespace

// A constant external force on a free particle: velocity Verlet is exact
// for a constant force, v = F t/m and x = F t^2/(2m).
TEST(ExternalForce, constantForceOnFreeParticle)
{
    System system = freeSystem();
    system.addParticle(0, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.004, 0, 0);
    const Vec3 force(1e-3, -2e-3, 5e-4);
    system.particles().externalForce[0] = force;
    const long n = 1000;
    system.advance(n);
    const double t = n*system.timeStep();
    const double m = system.particles().mass[0];
    const Vec3 v = system.particles().velocity[0];
    const Vec3 x = system.particles().position[0];
    EXPECT_LT((v - force*t/m).norm(), 1e-12*(force*t/m).norm());
    EXPECT_LT((x - 0.5*force*t*t/m).norm(), 1e-10*(0.5*force*t*t/m).norm());
}

// A force changed between two advances acts from the first half kick of
// the next one, so the momentum gained is each force times the time it was
// set for, to round-off: the coupled solver sets the gas force once per
// CFD step, and the gas gets its reaction for exactly one CFD step.
TEST(ExternalForce, changedForceActsOverTheWholeNextAdvance)
{
    System system = freeSystem();
    system.addParticle(0, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.004, 0, 0);
    const Vec3 first(1e-3, 0, -2e-3), second(-4e-3, 1e-3, 3e-3);
    const long n = 10;
    system.particles().externalForce[0] = first;
    system.advance(n);
    system.particles().externalForce[0] = second;
    system.advance(n);
    const double t = n*system.timeStep();
    const Vec3 momentum =
        system.particles().mass[0]*system.particles().velocity[0];
    const Vec3 impulse = (first + second)*t;
    EXPECT_LT((momentum - impulse).norm(), 1e-12*impulse.norm());
}

// Zero unless set: a particle added to a running system feels no
// external force.
TEST(ExternalForce, zeroByDefault)
{
    System system = freeSystem();
    system.addParticle(7, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.004, 0, 0);
    EXPECT_EQ(system.particles().externalForce[0], Vec3::Zero());
    system.advance(10);
    EXPECT_EQ(system.particles().velocity[0], Vec3::Zero());
}

// The particles are re-sorted by cell at neighbour-list builds; each keeps
// its own external force.
TEST(ExternalForce, followsParticlesThroughResorting)
{
    System system = freeSystem();
    std::mt19937 random(3);
    std::uniform_real_distribution<double> coordinate(0, 0.5);
    const int n = 200;
    for (int i = 0; i < n; ++i)
    {
        system.addParticle
        (
            i, Vec3(coordinate(random), coordinate(random), coordinate(random)),
            Vec3::Zero(), Vec3::Zero(), 0.001, 0, 0
        );
    }
    // Particles far apart (no contacts): force i along x is i nN.
    ParticleStore& p = system.particles();
    for (int i = 0; i < n; ++i)
    {
        p.externalForce[i] = Vec3(1e-9*double(p.id[i]), 0, 0);
    }
    std::vector<Label> idsBefore(p.id.begin(), p.id.begin() + n);
    system.advance(5);
    ASSERT_GT(system.nRebuilds(), 0);
    ASSERT_NE(std::vector<Label>(p.id.begin(), p.id.begin() + n), idsBefore)
        << "the test needs the rebuild to re-sort the particles";
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        EXPECT_EQ(p.externalForce[i].x(), 1e-9*double(p.id[i]));
    }
}

// wrappedPoint agrees with the wrap of a particle at that point (position
// and the rotation of its velocity), for rotational and translational
// periodicity.
TEST(WrappedPoint, agreesWithParticleWrap)
{
    const PeriodicBoundary rotational = PeriodicBoundary::rotational
    (
        Vec3(0.1, 0, 0), Vec3::UnitZ(), Vec3::UnitX(), 8
    );
    const PeriodicBoundary translational = PeriodicBoundary::translational
    (
        Vec3::Zero(), Vec3(1, 2, 3), {{true, false, true}}
    );
    std::mt19937 random(5);
    std::uniform_real_distribution<double> coordinate(-2, 2);
    for (const PeriodicBoundary* periodic : {&rotational, &translational})
    {
        for (int n = 0; n < 100; ++n)
        {
            ParticleStore p;
            const Vec3 x(coordinate(random), coordinate(random), coordinate(random));
            const Vec3 v(coordinate(random), coordinate(random), coordinate(random));
            p.addLocal(0, x, v, Vec3::Zero(), 0.001, 1000, 0, 0);
            periodic->wrap(p, 0);
            Eigen::Matrix3d rotation;
            const Vec3 image = periodic->wrappedPoint(x, rotation);
            EXPECT_LT((image - p.position[0]).norm(), 1e-14);
            EXPECT_LT((rotation*v - p.velocity[0]).norm(), 1e-14);
            EXPECT_EQ(periodic->distanceToDomain(image), 0);
        }
    }
}
