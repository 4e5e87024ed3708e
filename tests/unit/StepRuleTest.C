// The library's step rule (TimeStep.H) and the contact over a step
// (HertzMindlin.H) at the default step, over start phases of the contact
// within a step: the rebound within 1% of the set restitution for e from
// 0.01 to 1 (the range is 0.05 to 1), for a soft material (the DRI
// of doc/theory.md §2, G 10 MPa) and a stiff metal (E 100 GPa, rho 7000),
// on a steel wall and on a like sphere, each impact at the case's
// maxImpactSpeed (the shortest contact, so the fewest steps per contact).
// A plastic contact (e = 0) leaves with below 0.1% of its impact speed
// and carries its load. Before the window-mean and
// relaxed damping of 2026-12-24 the same impacts at the then default step
// left e 0.5 at -4.3% to +3.7% and e 0.1 at -38% to -1% over the phases.
#include "TestScenes.H"
#include "TimeStep.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace dem;

namespace
{

Material stiffMetal(double restitution)
{
    Material m;
    m.name = "metal";
    m.density = 7000;
    m.poissonRatio = 0.3;
    m.shearModulus = 1e11/(2*(1 + m.poissonRatio));
    m.restitution = restitution;
    m.slidingFriction = 0.3;
    m.rollingFriction = 0.01;
    return m;
}

constexpr double radius = 0.0025;

// A sphere at v0 onto the floor; it starts `phase` of a step beyond the
// step at which its kick window first reaches the floor. Returns the
// rebound speed over v0.
double onWall(const MaterialTable& table, double dt, double v0, double phase)
{
    const double r = radius;
    System system
    (
        table, test::floorOnly(1), PeriodicBoundary(), Vec3::Zero(), dt, 0.1*r
    );
    system.addParticle
    (
        0, Vec3(0, 0, r + (2 + phase)*v0*dt), Vec3(0, 0, -v0), Vec3::Zero(),
        r, 0, 0
    );
    const ParticleStore& p = system.particles();
    bool touched = false;
    for (int n = 0; n < 200000; ++n)
    {
        system.step();
        const double overlap = r - p.position[0].z();
        touched = touched || overlap > 0;
        if (touched && overlap < -v0*dt)
        {
            break;
        }
    }
    return p.velocity[0].z()/v0;
}

// Two like spheres head on at +-v0/2.
double onSphere(const MaterialTable& table, double dt, double v0, double phase)
{
    const double r = radius, gap = 0.5*(2 + phase)*v0*dt;
    System system
    (
        table, WallSet(), PeriodicBoundary(), Vec3::Zero(), dt, 0.1*r
    );
    system.addParticle
    (
        0, Vec3(-r - gap, 0, 0), Vec3(0.5*v0, 0, 0), Vec3::Zero(), r, 0, 0
    );
    system.addParticle
    (
        1, Vec3(r + gap, 0, 0), Vec3(-0.5*v0, 0, 0), Vec3::Zero(), r, 0, 0
    );
    const ParticleStore& p = system.particles();
    bool touched = false;
    for (int n = 0; n < 200000; ++n)
    {
        system.step();
        const double overlap =
            2*r - (p.position[1] - p.position[0]).norm();
        touched = touched || overlap > 0;
        if (touched && overlap < -v0*dt)
        {
            break;
        }
    }
    return (p.velocity[1].x() - p.velocity[0].x())/v0;
}

struct Spread
{
    double low = 1e30, high = -1e30;
    void add(double x) { low = std::min(low, x); high = std::max(high, x); }
};

} // namespace

TEST(StepRule, reboundsWithinOnePercentAtTheDefaultStepFromAnyPhase)
{
    struct Case { const char* name; Material (*make)(double); double v0; };
    const Case cases[] =
    {
        {"DRI", test::dri, 7.0},
        {"metal", stiffMetal, 3.9},
    };
    for (const Case& c : cases)
    {
        for (const double e : {0.01, 0.05, 0.1, 0.3, 0.5, 0.9, 1.0})
        {
            const MaterialTable wall({c.make(e), test::steel(e)}, {}, "test");
            const MaterialTable alone({c.make(e)}, {}, "test");
            const SizeClass d5{"d5", 2*radius, 1.0, 0};
            const double dtWall = stepRule(wall, {d5}, c.v0).defaultStep;
            const double dtPair = stepRule(alone, {d5}, c.v0).defaultStep;
            Spread onW, onS;
            for (int k = 0; k < 20; ++k)
            {
                const double phase = (k + 0.5)/20;
                onW.add(onWall(wall, dtWall, c.v0, phase)/e - 1);
                onS.add(onSphere(alone, dtPair, c.v0, phase)/e - 1);
            }
            std::printf
            (
                "    %s e %.2f: on the wall %+.2f%% to %+.2f%%, on a sphere"
                " %+.2f%% to %+.2f%%\n", c.name, e, 100*onW.low,
                100*onW.high, 100*onS.low, 100*onS.high
            );
            for (const Spread& s : {onW, onS})
            {
                EXPECT_GE(s.low, -0.01) << c.name << " e " << e;
                EXPECT_LE(s.high, 0.01) << c.name << " e " << e;
            }
        }
    }
}

TEST(StepRule, plasticContactHardlyReboundsAndCarriesItsLoad)
{
    for (Material (*make)(double) : {test::dri, stiffMetal})
    {
        const MaterialTable wall({make(0), test::steel(0)}, {}, "test");
        const MaterialTable alone({make(0)}, {}, "test");
        const SizeClass d5{"d5", 2*radius, 1.0, 0};
        const double dtWall = stepRule(wall, {d5}, 5).defaultStep;
        const double dtPair = stepRule(alone, {d5}, 5).defaultStep;
        // (what is left: the elastic force of the overlap reached pushes
        // the pair apart quasi-statically, at about F dt/m*; measured below
        // 4e-4 of the impact speed)
        for (int k = 0; k < 20; ++k)
        {
            const double phase = (k + 0.5)/20;
            EXPECT_LE(std::abs(onWall(wall, dtWall, 5, phase)), 1e-3);
            EXPECT_LE(std::abs(onSphere(alone, dtPair, 5, phase)), 1e-3);
        }

        // Dropped onto the floor under gravity, it comes to rest on it at
        // Hertz's static overlap for its weight, (3 m g/(4 E* sqrt(R)))^(2/3)
        // (a relaxed elastic force would let it sink).
        const Material m = make(0);
        const double mass = m.density*4.0/3.0*M_PI*std::pow(radius, 3);
        System system
        (
            wall, test::floorOnly(1), PeriodicBoundary(),
            Vec3(0, 0, -9.81), dtWall, 0.1*radius
        );
        system.addParticle
        (
            0, Vec3(0, 0, 1.01*radius), Vec3(0, 0, -1), Vec3::Zero(), radius,
            0, 0
        );
        system.advance(int(0.2/dtWall));
        const ParticleStore& p = system.particles();
        const double eStar = test::effectiveYoungs(m, test::steel(0));
        const double hertz = std::pow
        (
            3*mass*9.81/(4*eStar*std::sqrt(radius)), 2.0/3.0
        );
        EXPECT_NEAR(radius - p.position[0].z(), hertz, 0.01*hertz);
        EXPECT_LT(std::abs(p.velocity[0].z()), 1e-6);
    }
}

TEST(StepRule, stronglyDampedContactsNeverGainEnergyAtTheStableLimit)
{
    // The explicit damping of before reversed an over-damped contact's
    // velocity within a step (a stiff metal at e 0.01 left at up to 4x its
    // set e at 20% of the Rayleigh time); relaxed, any damping is stable:
    // at the stable limit (5 steps a contact, a step a user may give) the
    // rebound stays within 20% of the set e (measured 0.0117 at e 0.01).
    for (const double e : {0.01, 0.05, 0.1})
    {
        const MaterialTable wall({stiffMetal(e), test::steel(e)}, {}, "test");
        const StepRule rule = stepRule(wall, {{"d5", 2*radius, 1.0, 0}}, 3.9);
        for (int k = 0; k < 10; ++k)
        {
            const double out = onWall(wall, rule.stableLimit, 3.9, 0.1*k);
            EXPECT_GE(out, 0) << "e " << e;
            EXPECT_LE(out, 1.2*e) << "e " << e;
        }
    }
}

TEST(StepRule, stepsForRestitutionGrowAsDampingGrows)
{
    EXPECT_EQ(stepsForRestitution(1), 8);
    EXPECT_EQ(stepsForRestitution(0.5), 8);
    EXPECT_EQ(stepsForRestitution(0.1), 14);
    EXPECT_EQ(stepsForRestitution(0.05), 20);
    EXPECT_EQ(stepsForRestitution(0.001), 48);
    EXPECT_EQ(stepsForRestitution(0), 48);
    double e = 1;
    int previous = stepsForRestitution(e);
    for (; e > 1e-3; e *= 0.9)
    {
        EXPECT_GE(stepsForRestitution(e), previous);
        previous = stepsForRestitution(e);
    }
}

TEST(StepRule, driScenesStepIsTheirRestitutionLimit)
{
    // DRI (e 0.5) and steel walls at the charge's 7 m/s: 20% of the Rayleigh
    // time would give 7.6 steps per shortest contact, the restitution
    // needs 8, so the step is 5.6% shorter than 20% T_R.
    const MaterialTable table({test::dri(0.5), test::steel(0.5)}, {}, "test");
    const StepRule rule = stepRule
    (
        table, {{"d5", 0.005, 1.0/3, 0}, {"d8", 0.008, 1.0/3, 0}}, 7
    );
    EXPECT_DOUBLE_EQ(rule.defaultStep, rule.restitutionLimit);
    EXPECT_NEAR(rule.defaultStep/(0.2*rule.rayleighTime), 0.944, 0.01);
    EXPECT_NEAR(rule.contactTime/rule.defaultStep, 8, 1e-9);
    EXPECT_LT(rule.defaultStep, springStepFraction*rule.springLimit);
    EXPECT_GT(rule.stableLimit, rule.defaultStep);
}
