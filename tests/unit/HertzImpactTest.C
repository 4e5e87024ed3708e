// Normal impact against Hertz theory (REFERENCES.md, DEM):
//   contact time t_c = 2.868 (m*^2/(R* E*^2 v0))^(1/5)
//   maximum overlap  d_max = (15 m* v0^2/(16 E* sqrt(R*)))^(2/5)
// and the achieved restitution equal to the set one (doc/theory.md §2: the normal
// force is clamped at zero, the damping calibrated for it).
#include "RestitutionCalibration.H"
#include "TestScenes.H"

#include <gtest/gtest.h>

using namespace dem;

namespace
{

struct ImpactResult
{
    double restitution;
    double contactTime;
    double maxOverlap;
};

// A sphere of radius r hits the floor at speed v0, no gravity; dt is a
// thousandth of the Hertz contact time so the time discretisation error is
// far below the tolerances.
ImpactResult sphereOnWall(double e, double r, double v0)
{
    const Material p = test::dri(e), w = test::steel(e);
    const double mass = p.density*4.0/3.0*M_PI*r*r*r;
    const double eStar = test::effectiveYoungs(p, w);
    const double tc = 2.868*std::pow(mass*mass/(r*eStar*eStar*v0), 0.2);
    System system
    (
        test::particleAndWall(p, w), test::floorOnly(1), PeriodicBoundary(),
        Vec3::Zero(), tc/1000, 0.1*r
    );
    system.addParticle
    (
        0, Vec3(0, 0, 1.001*r), Vec3(0, 0, -v0), Vec3::Zero(), r, 0, 0
    );

    ImpactResult result{0, 0, 0};
    const ParticleStore& ps = system.particles();
    for (int n = 0; n < 20000; ++n)
    {
        system.step();
        const double overlap = r - ps.position[0].z();
        if (overlap > 0)
        {
            result.contactTime += system.timeStep();
            result.maxOverlap = std::max(result.maxOverlap, overlap);
        }
        else if (result.contactTime > 0)
        {
            break;
        }
    }
    result.restitution = ps.velocity[0].z()/v0;
    return result;
}

// Two equal spheres, head on at +-v0/2.
ImpactResult sphereOnSphere(double e, double r, double v0)
{
    const Material p = test::dri(e);
    const double mass = p.density*4.0/3.0*M_PI*r*r*r;
    const double eStar = test::effectiveYoungs(p, p);
    const double mStar = mass/2, rStar = r/2;
    const double tc =
        2.868*std::pow(mStar*mStar/(rStar*eStar*eStar*v0), 0.2);
    System system
    (
        MaterialTable({p}, {}, "test"), WallSet(), PeriodicBoundary(),
        Vec3::Zero(), tc/1000, 0.1*r
    );
    system.addParticle
    (
        0, Vec3(-1.0005*r, 0, 0), Vec3(0.5*v0, 0, 0), Vec3::Zero(), r, 0, 0
    );
    system.addParticle
    (
        1, Vec3(1.0005*r, 0, 0), Vec3(-0.5*v0, 0, 0), Vec3::Zero(), r, 0, 0
    );

    ImpactResult result{0, 0, 0};
    const ParticleStore& ps = system.particles();
    for (int n = 0; n < 20000; ++n)
    {
        system.step();
        const double gap = (ps.position[1] - ps.position[0]).norm();
        const double overlap = 2*r - gap;
        if (overlap > 0)
        {
            result.contactTime += system.timeStep();
            result.maxOverlap = std::max(result.maxOverlap, overlap);
        }
        else if (result.contactTime > 0)
        {
            break;
        }
    }
    result.restitution = (ps.velocity[1].x() - ps.velocity[0].x())/v0;
    return result;
}

} // namespace

TEST(RestitutionCalibration, clampedContactReboundsAtTheSetValue)
{
    for (const double e : {0.1, 0.3, 0.5, 0.7, 0.9, 0.99})
    {
        EXPECT_NEAR(hertzRestitution(clampedDampingBeta(e), true), e, 1e-6);
    }
}

TEST(RestitutionCalibration, textbookBetaWithClampReboundsTooFast)
{
    // doc/theory.md §2: clamped at zero, the textbook beta gives about 0.55 for 0.5
    // and about 0.40 for 0.3.
    EXPECT_NEAR(hertzRestitution(textbookDampingBeta(0.5), true), 0.55, 0.02);
    EXPECT_NEAR(hertzRestitution(textbookDampingBeta(0.3), true), 0.40, 0.02);
}

class RestitutionTest : public ::testing::TestWithParam<double> {};

TEST_P(RestitutionTest, sphereOnWallWithinOnePercent)
{
    const double e = GetParam();
    for (const double v0 : {0.5, 2.0, 6.0})
    {
        const ImpactResult r = sphereOnWall(e, 0.0025, v0);
        EXPECT_NEAR(r.restitution, e, 0.01*e) << "v0 " << v0;
    }
}

TEST_P(RestitutionTest, sphereOnSphereWithinOnePercent)
{
    const double e = GetParam();
    for (const double v0 : {0.5, 2.0, 6.0})
    {
        const ImpactResult r = sphereOnSphere(e, 0.004, v0);
        EXPECT_NEAR(r.restitution, e, 0.01*e) << "v0 " << v0;
    }
}

INSTANTIATE_TEST_SUITE_P(SetValues, RestitutionTest,
    ::testing::Values(0.3, 0.5, 0.9));

TEST(HertzImpact, elasticSphereOnWallMatchesHertzWithinTwoPercent)
{
    const double r = 0.0025, v0 = 1.0;
    const Material p = test::dri(1.0), w = test::steel(1.0);
    const double mass = p.density*4.0/3.0*M_PI*r*r*r;
    const double eStar = test::effectiveYoungs(p, w);
    const double tc = 2.868*std::pow(mass*mass/(r*eStar*eStar*v0), 0.2);
    const double dMax =
        std::pow(15*mass*v0*v0/(16*eStar*std::sqrt(r)), 0.4);

    const ImpactResult result = sphereOnWall(1.0, r, v0);
    EXPECT_NEAR(result.contactTime, tc, 0.02*tc);
    EXPECT_NEAR(result.maxOverlap, dMax, 0.02*dMax);
    EXPECT_NEAR(result.restitution, 1.0, 1e-3);
}

TEST(HertzImpact, elasticSphereOnSphereMatchesHertzWithinTwoPercent)
{
    const double r = 0.004, v0 = 1.0;
    const Material p = test::dri(1.0);
    const double mass = p.density*4.0/3.0*M_PI*r*r*r;
    const double eStar = test::effectiveYoungs(p, p);
    const double mStar = mass/2, rStar = r/2;
    const double tc =
        2.868*std::pow(mStar*mStar/(rStar*eStar*eStar*v0), 0.2);
    const double dMax =
        std::pow(15*mStar*v0*v0/(16*eStar*std::sqrt(rStar)), 0.4);

    const ImpactResult result = sphereOnSphere(1.0, r, v0);
    EXPECT_NEAR(result.contactTime, tc, 0.02*tc);
    EXPECT_NEAR(result.maxOverlap, dMax, 0.02*dMax);
}
