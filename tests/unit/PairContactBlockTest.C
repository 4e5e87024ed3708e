// The block kernel (PairContactBlock.C: SIMD lanes, compiled with its own
// flags and in one version per instruction set) against hertzMindlin
// called contact by contact in this file, on the same kinematics: the same
// numbers, bit for bit, for sticking, sliding, fresh and rolling contacts,
// with floating-point traps enabled as OpenFOAM enables them (FOAM_SIGFPE).
#include "HertzMindlin.H"
#include "PairContactBlock.H"
#include "TestScenes.H"

#include <gtest/gtest.h>

#include <cfenv>
#include <random>

using namespace dem;

TEST(PairContactBlock, lanesEqualTheScalarKernelBitForBitWithTrapsOn)
{
    const MaterialTable materials({test::dri(0.5)}, {}, "test");
    const PairCoefficients& pc = materials.pair(0, 0);
    const double dt = 3.2e-5;
    const double radii[] = {0.0025, 0.004, 0.0055};

    std::mt19937 random(20261213);
    std::uniform_real_distribution<double> unit(-1, 1), fraction(0, 1);
    PairContactBlock block;
    // 61 contacts: not a multiple of any lane count, so the remainder loops
    // run too.
    block.size = 61;
    for (int c = 0; c < block.size; ++c)
    {
        const double ri = radii[c % 3], rj = radii[(c/3) % 3];
        Vec3 direction(unit(random), unit(random), unit(random));
        direction.normalize();
        // Overlaps up to 1% of the radius sum; contact 5 just touches
        // (zero overlap: the lanes not taken divide 0 by 0).
        const double distance =
            (ri + rj)*(c == 5 ? 1.0 : 1 - 0.01*fraction(random));
        const Vec3 d = distance*direction;
        block.pair[c] = c;
        block.separation.set(c, d);
        // sqrt((ri + rj)^2) is ri + rj exactly in floating point: an
        // overlap of exactly zero (the touch test lets it through when the
        // square root rounds up).
        block.distance2[c] = c == 5 ? (ri + rj)*(ri + rj) : d.squaredNorm();
        block.radiusI[c] = ri;
        block.radiusJ[c] = rj;
        block.massI[c] = 3500*4.0/3.0*M_PI*ri*ri*ri;
        block.massJ[c] = 3500*4.0/3.0*M_PI*rj*rj*rj;
        block.velocity.set(c, Plain3(unit(random), unit(random), unit(random)));
        // Every fourth contact does not spin, every seventh has a fresh
        // (zero) spring; the springs' lengths span sticking and sliding.
        const double spin = c % 4 == 0 ? 0.0 : 100.0;
        block.armSpin.set
        (
            c, spin*ri*Plain3(unit(random), unit(random), unit(random))
        );
        block.spin.set
        (
            c, spin*Plain3(unit(random), unit(random), unit(random))
        );
        const double springLength =
            c % 7 == 0 ? 0.0 : 1e-4*std::pow(10.0, -3*fraction(random));
        block.spring.set
        (
            c, springLength*Plain3(unit(random), unit(random), unit(random))
        );
        block.setCoefficients(c, pc);
    }

    std::vector<ContactLoad> expected(block.size);
    std::vector<Plain3> expectedSpring(block.size);
    int nSliding = 0, nRolling = 0;
    for (int c = 0; c < block.size; ++c)
    {
        const ContactKinematics k = block.kinematicsOf(c);
        Plain3 spring = block.spring[c];
        const Plain3 before = spring;
        hertzMindlin(pc, k, dt, spring, expected[c]);
        expectedSpring[c] = spring;
        // A slide puts the spring back on the Coulomb cone: shorter than
        // the old spring plus this step's displacement.
        const Plain3 vt =
            k.contactVelocity - dot(k.contactVelocity, k.normal)*k.normal;
        nSliding += squaredNorm(spring) < squaredNorm(before + vt*dt);
        nRolling += squaredNorm(expected[c].rollingTorqueOnI) > 0;
    }
    ASSERT_GT(nSliding, 5);
    ASSERT_LT(nSliding, block.size - 5);
    ASSERT_GT(nRolling, 5);

    feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
    block.evaluate(dt);
    fedisableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);

    for (int c = 0; c < block.size; ++c)
    {
        const ContactLoad& e = expected[c];
        EXPECT_EQ(block.force[c].vec(), e.forceOnI.vec()) << "contact " << c;
        EXPECT_EQ(block.torqueOnI[c].vec(), e.torqueOnI.vec()) << "contact " << c;
        EXPECT_EQ(block.torqueOnJ[c].vec(), e.torqueOnJ.vec()) << "contact " << c;
        EXPECT_EQ(block.rollingTorque[c].vec(), e.rollingTorqueOnI.vec())
            << "contact " << c;
        EXPECT_EQ(block.rollingLimit[c], e.rollingLimit) << "contact " << c;
        EXPECT_EQ(block.spring[c].vec(), expectedSpring[c].vec())
            << "contact " << c;
    }
}
