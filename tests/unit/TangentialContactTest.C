// Tangential behaviour: oblique impact on a wall and rolling friction.
//
// Oblique impact (Maw, Barber & Fawcett 1976; Thornton): a sphere hits a
// wall with normal speed vn and tangential speed vt. If it slides through
// the whole contact, the tangential impulse is the Coulomb limit mu times
// the normal impulse, Jt = mu (1 + e) m vn, which happens when
// psi = vt/vn exceeds psi* = 3.5 mu (1 + e) (the contact point of a solid
// sphere changes speed 1 + m R^2/I = 3.5 times faster than its centre).
// Below psi*, the spring sticks part of the time: Jt < mu Jn.
//
// Rolling (REFERENCES.md): with the constant rolling torque mu_r Fn R a
// sphere rolling without slip decelerates at a = mu_r g m R^2/(I + m R^2)
// = 5/7 mu_r g, and stops without reversing.
#include "TestScenes.H"

#include <gtest/gtest.h>

using namespace dem;

namespace
{

struct ObliqueResult
{
    double normalImpulseRatio;       // Jn/(m vn)
    double tangentialImpulseRatio;   // Jt/(m vn)
    double reboundSpinRatio;         // omega R / vn after rebound
};

ObliqueResult obliqueImpact(double psi, double e, double mu)
{
    const double r = 0.004, vn = 1.0;
    Material p = test::dri(e), w = test::steel(e);
    w.slidingFriction = mu;
    w.rollingFriction = 0;
    const double dt = 0.01*test::rayleighTime(p, r);
    System system
    (
        test::particleAndWall(p, w), test::floorOnly(1), PeriodicBoundary(),
        Vec3::Zero(), dt, 0.1*r
    );
    system.addParticle
    (
        0, Vec3(0, 0, 1.0001*r), Vec3(psi*vn, 0, -vn), Vec3::Zero(), r, 0, 0
    );
    const ParticleStore& ps = system.particles();
    bool touched = false;
    for (int n = 0; n < 100000; ++n)
    {
        system.step();
        const bool touching = ps.position[0].z() < r;
        touched = touched || touching;
        if (touched && !touching)
        {
            break;
        }
    }
    return
    {
        ps.velocity[0].z()/vn + 1,
        (psi*vn - ps.velocity[0].x())/vn,
        ps.angularVelocity[0].y()*r/vn
    };
}

} // namespace

TEST(ObliqueImpact, slidingRegimeReachesTheCoulombImpulse)
{
    const double e = 0.5, mu = 0.4;
    const double psiStar = 3.5*mu*(1 + e);
    for (const double psi : {1.3*psiStar, 2*psiStar, 5*psiStar})
    {
        const ObliqueResult r = obliqueImpact(psi, e, mu);
        EXPECT_NEAR(r.normalImpulseRatio, 1 + e, 0.01*(1 + e));
        EXPECT_NEAR
        (
            r.tangentialImpulseRatio, mu*r.normalImpulseRatio,
            0.01*mu*r.normalImpulseRatio
        ) << "psi " << psi;
        // The friction impulse acts at the contact point: it spins the
        // sphere up by 5/2 Jt/(m R).
        EXPECT_NEAR
        (
            r.reboundSpinRatio, 2.5*r.tangentialImpulseRatio,
            0.01*2.5*r.tangentialImpulseRatio
        );
    }
}

TEST(ObliqueImpact, stickingRegimeStaysBelowTheCoulombImpulse)
{
    const double e = 0.5, mu = 0.4;
    const double psiStar = 3.5*mu*(1 + e);
    for (const double psi : {0.05*psiStar, 0.2*psiStar, 0.5*psiStar})
    {
        const ObliqueResult r = obliqueImpact(psi, e, mu);
        EXPECT_LT(r.tangentialImpulseRatio, 0.98*mu*r.normalImpulseRatio)
            << "psi " << psi;
        EXPECT_GT(r.tangentialImpulseRatio, 0);
        // The contact point cannot be sped up past a reversal of its
        // tangential speed psi vn: |vt' contact| <= psi vn.
        const double contactSpeedAfter =
            psi - 3.5*r.tangentialImpulseRatio;
        EXPECT_GE(contactSpeedAfter, -psi*(1 + 1e-6)) << "psi " << psi;
    }
}

TEST(ObliqueImpact, tangentialImpulseIsContinuousAcrossTheRegimes)
{
    // The impulse ratio Jt/Jn rises with psi and saturates at mu.
    const double e = 0.5, mu = 0.4;
    const double psiStar = 3.5*mu*(1 + e);
    double previous = 0;
    for (const double f : {0.1, 0.3, 0.6, 0.9, 1.2, 2.0})
    {
        const ObliqueResult r = obliqueImpact(f*psiStar, e, mu);
        const double ratio = r.tangentialImpulseRatio/r.normalImpulseRatio;
        EXPECT_GE(ratio, previous - 1e-9) << "psi/psi* " << f;
        EXPECT_LE(ratio, mu*(1 + 1e-9));
        previous = ratio;
    }
    EXPECT_NEAR(previous, mu, 1e-3*mu);
}

TEST(RollingFriction, decelerationIsFiveSeventhsMuRGravityAndNoReversal)
{
    const double r = 0.004, g = 9.81, v0 = 0.1;
    Material p = test::dri(0.5), w = test::steel(0.5);
    w.rollingFriction = 0.05;
    w.slidingFriction = 0.5;
    const double dt = 0.1*test::rayleighTime(p, r);
    System system
    (
        test::particleAndWall(p, w), test::floorOnly(1), PeriodicBoundary(),
        Vec3(0, 0, -g), dt, 0.1*r
    );
    // Resting on the floor at the Hertz equilibrium overlap, rolling
    // without slip along +x.
    const double mass = p.density*4.0/3.0*M_PI*r*r*r;
    const double eStar = test::effectiveYoungs(p, w);
    const double overlap =
        std::pow(mass*g/(4.0/3.0*eStar*std::sqrt(r)), 2.0/3.0);
    system.addParticle
    (
        0, Vec3(0, 0, r - overlap), Vec3(v0, 0, 0), Vec3(0, v0/r, 0), r, 0, 0
    );
    const ParticleStore& ps = system.particles();

    const double expected = 5.0/7.0*w.rollingFriction*g;
    const double stopTime = v0/expected;
    // Measure the deceleration between 20% and 80% of the stopping time.
    double t1 = 0, v1 = 0, t2 = 0, v2 = 0;
    double minimumVelocity = v0, minimumSpin = v0;
    const long nSteps = long(1.5*stopTime/dt);
    for (long n = 0; n < nSteps; ++n)
    {
        system.step();
        const double t = system.time(), v = ps.velocity[0].x();
        if (t1 == 0 && t > 0.2*stopTime)
        {
            t1 = t;
            v1 = v;
        }
        if (t2 == 0 && t > 0.8*stopTime)
        {
            t2 = t;
            v2 = v;
        }
        minimumVelocity = std::min(minimumVelocity, v);
        minimumSpin = std::min(minimumSpin, ps.angularVelocity[0].y()*r);
    }

    const double deceleration = (v1 - v2)/(t2 - t1);
    EXPECT_NEAR(deceleration, expected, 0.02*expected);
    // Stopped, never rolled back: what remains is the recoil of the
    // tangential spring that carried the braking force m a (measured:
    // 0.1% of v0 in the centre's speed, 0.01% in the spin), damped out.
    EXPECT_GT(minimumSpin, -1e-3*v0);
    EXPECT_GT(minimumVelocity, -2e-3*v0);
    EXPECT_LT(std::abs(ps.velocity[0].x()), 1e-3*v0);
    EXPECT_LT(std::abs(ps.angularVelocity[0].y()*r), 1e-3*v0);
}
