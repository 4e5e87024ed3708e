// The library's step rule (TimeStep.H) on strongly damped contacts, which
// the Rayleigh-only default integrated unstably: a 5 mm sphere of a stiff
// metal (E 100 GPa, rho 7000, nu 0.3) against a steel plane at 3.9 m/s,
// e 0.01, 0.05 and 0.1. At 20% of the Rayleigh time (20 steps per Hertz
// contact) e 0.01 left at 0.0041-0.051 over start phases (-59% to +410%:
// the damping force reversed the velocity within a step). At the rule's
// default step (75% of the damped contact limit: 150, 61 and 39 steps per
// contact) every start phase must leave within -10% and +0.5% of the set
// value (measured 2026-12-21: -7.1 to -3.1%, -7.6 to -2.5%, -7.5 to
// -1.7%; at a thousandth of the contact time -1.0 to -0.1%): damped, never
// gaining energy, though not yet within 1%.
#include "TestScenes.H"
#include "TimeStep.H"

#include <gtest/gtest.h>

#include <algorithm>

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

struct Rebound
{
    double restitution;
    double contactTime;
};

// The sphere starts `phase` of a step above the plane's touching height.
Rebound impact(const MaterialTable& table, double dt, double phase)
{
    const double r = 0.0025, v0 = 3.9;
    System system
    (
        table, test::floorOnly(1), PeriodicBoundary(), Vec3::Zero(), dt, 0.1*r
    );
    system.addParticle
    (
        0, Vec3(0, 0, r + (2 + phase)*v0*dt), Vec3(0, 0, -v0), Vec3::Zero(), r,
        0, 0
    );
    Rebound result{0, 0};
    const ParticleStore& p = system.particles();
    for (int n = 0; n < 200000; ++n)
    {
        system.step();
        if (r - p.position[0].z() > 0)
        {
            result.contactTime += dt;
        }
        else if (result.contactTime > 0)
        {
            break;
        }
    }
    result.restitution = p.velocity[0].z()/v0;
    return result;
}

} // namespace

TEST(StepRule, stronglyDampedMetalContactsStayDampedAtTheDefaultStep)
{
    for (const double e : {0.01, 0.05, 0.1})
    {
        const MaterialTable table({stiffMetal(e), test::steel(e)}, {}, "test");
        const StepRule rule = stepRule(table, {{"d5", 0.005, 1.0, 0}}, 3.9);
        // The damped limit binds here, not the Rayleigh rule.
        EXPECT_LT(rule.defaultStep, 0.2*rule.rayleighTime) << "e " << e;
        EXPECT_DOUBLE_EQ(rule.defaultStep, dampedStepFraction*rule.dampedLimit);
        for (int k = 0; k < 10; ++k)
        {
            const Rebound at = impact(table, rule.defaultStep, 0.1*k);
            EXPECT_LE(at.restitution, 1.005*e) << "e " << e << ", phase " << 0.1*k;
            EXPECT_GE(at.restitution, 0.9*e) << "e " << e << ", phase " << 0.1*k;
        }
    }
    // At the Rayleigh-only step of before, e 0.01 rebounds at several times
    // its set value from some start phases.
    const double e = 0.01;
    const MaterialTable table({stiffMetal(e), test::steel(e)}, {}, "test");
    const StepRule rule = stepRule(table, {{"d5", 0.005, 1.0, 0}}, 3.9);
    double highest = 0;
    for (int k = 0; k < 10; ++k)
    {
        highest = std::max
        (
            highest, impact(table, 0.2*rule.rayleighTime, 0.1*k).restitution
        );
    }
    EXPECT_GT(highest, 3*e);
}

TEST(StepRule, defaultsOfTheDriScenesKeepTheirRayleighStep)
{
    // DRI and steel walls at the charge's 7 m/s: the damped limit is not
    // the tighter, so the charge's step stays 20% of the Rayleigh time.
    const MaterialTable table({test::dri(0.5), test::steel(0.5)}, {}, "test");
    const StepRule rule = stepRule
    (
        table, {{"d5", 0.005, 1.0/3, 0}, {"d8", 0.008, 1.0/3, 0}}, 7
    );
    EXPECT_DOUBLE_EQ(rule.defaultStep, 0.2*rule.rayleighTime);
    EXPECT_LT(rule.defaultStep, dampedStepFraction*rule.dampedLimit);
    EXPECT_GT(rule.stableLimit, rule.defaultStep);
}
