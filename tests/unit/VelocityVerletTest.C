// Velocity-Verlet integration as a unit (VelocityVerlet.H): exact for a
// constant force, and the rolling-friction limit that stops a spin without
// ever reversing it.
#include "VelocityVerlet.H"

#include <gtest/gtest.h>

using namespace dem;

namespace
{

ParticleStore oneSphere()
{
    ParticleStore p;
    p.addLocal(0, Vec3(0, 0, 1), Vec3(1, 0, 2), Vec3::Zero(), 0.002, 3500, 0, 0);
    return p;
}

} // namespace

TEST(VelocityVerlet, constantForceGivesTheExactParabola)
{
    // x(t) = x0 + v0 t + F t^2/(2 m): velocity Verlet is exact for it, to
    // round-off (1e-10 m over 1000 steps; its error for a varying force is
    // of order dt^2 = 1e-6 here).
    ParticleStore p = oneSphere();
    const Vec3 g(0, 0, -9.81);
    p.force[0] = p.mass[0]*g;
    p.externalForce[0] = p.mass[0]*Vec3(0.5, 0, 0);
    const std::vector<int> moving{0};
    const double dt = 1e-3;
    const int n = 1000;
    for (int k = 0; k < n; ++k)
    {
        halfKick(p, moving, 0.5*dt);
        drift(p, moving, dt);
        halfKick(p, moving, 0.5*dt);
    }
    const double t = n*dt;
    const Vec3 a = g + Vec3(0.5, 0, 0);
    const Vec3 x = Vec3(0, 0, 1) + Vec3(1, 0, 2)*t + 0.5*a*t*t;
    EXPECT_LT((p.position[0] - x).norm(), 1e-10);
    EXPECT_LT((p.velocity[0] - (Vec3(1, 0, 2) + a*t)).norm(), 1e-10);
}

TEST(VelocityVerlet, rollingFrictionStopsASpinButNeverReversesIt)
{
    ParticleStore p = oneSphere();
    const std::vector<int> moving{0};
    const double half = 1e-4;
    const double perInertia = half/p.inertia[0];

    // A limit that can stop the spin within the half step holds it.
    p.angularVelocity[0] = Vec3(0, 3, 0);
    p.rollingLimit[0] = 1.01*3/perInertia;
    p.rollingTorque[0] = Vec3(0, -1, 0)*p.rollingLimit[0];
    halfKick(p, moving, half);
    EXPECT_EQ(p.angularVelocity[0], Vec3::Zero());

    // A smaller one slows it by perInertia |Tr| along Tr...
    p.angularVelocity[0] = Vec3(0, 3, 0);
    p.rollingLimit[0] = 1/perInertia;
    p.rollingTorque[0] = Vec3(0, -1, 0)/perInertia;
    halfKick(p, moving, half);
    EXPECT_NEAR(p.angularVelocity[0].y(), 2, 1e-12);

    // ...and a directional torque larger than the spin along it (the limit
    // summed over contacts in other directions) brings it to zero only.
    p.angularVelocity[0] = Vec3(1, 0.5, 0);
    p.rollingLimit[0] = 0.5/perInertia;
    p.rollingTorque[0] = Vec3(0, -2, 0)/perInertia;
    halfKick(p, moving, half);
    EXPECT_NEAR(p.angularVelocity[0].y(), 0, 1e-15);
    EXPECT_NEAR(p.angularVelocity[0].x(), 1, 1e-15);
}
