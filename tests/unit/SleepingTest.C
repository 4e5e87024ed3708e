// Sleeping as a unit (Sleeping.H): when a particle falls asleep, when it is
// woken, and the list of moving particles that follows.
#include "Sleeping.H"

#include <gtest/gtest.h>

using namespace dem;

namespace
{

ParticleStore threeSpheres()
{
    ParticleStore p;
    for (int k = 0; k < 3; ++k)
    {
        p.addLocal(Label(k), Vec3(0.004*k, 0, 0), Vec3::Zero(), Vec3::Zero(), 0.002, 3500, 0, 0);
    }
    return p;
}

Sleeping sleeping(int steps)
{
    Sleeping s;
    s.setSettings({true, 3e-3, steps, 0.1});
    return s;
}

// One step's end: contacts noted (0 with 1 at `speed`), then wake and sleep.
std::vector<int> endOfStep(Sleeping& s, ParticleStore& p, double speed)
{
    s.startContacts(p.nLocal);
    s.noteContact(p, 0, 1, speed*speed);
    std::vector<int> woken = s.wakeHit(p);
    s.putQuietToSleep(p, woken);
    s.updateMoving(p);
    return woken;
}

} // namespace

TEST(Sleeping, quietTouchingParticleSleepsAfterItsSteps)
{
    ParticleStore p = threeSpheres();
    p.velocity[0] = Vec3(2e-3, 0, 0);       // below 3 mm/s
    p.velocity[2] = Vec3(0, 0, -1e-3);      // quiet, but touching nothing
    Sleeping s = sleeping(4);
    s.listMoving(p);
    EXPECT_EQ(s.moving(), (std::vector<int>{0, 1, 2}));
    for (int n = 1; n <= 3; ++n)
    {
        endOfStep(s, p, 0.0);
        EXPECT_EQ(p.asleep[0], 0) << "after " << n << " quiet steps";
        EXPECT_EQ(p.quietSteps[0], n);
    }
    p.force[0] = Vec3(1, 2, 3);
    endOfStep(s, p, 0.0);
    EXPECT_EQ(p.asleep[0], 1);
    EXPECT_EQ(p.asleep[1], 1);
    EXPECT_EQ(p.asleep[2], 0) << "a particle in flight never sleeps";
    EXPECT_EQ(p.quietSteps[2], 0);
    EXPECT_EQ(p.velocity[0], Vec3::Zero()) << "asleep at rest";
    EXPECT_EQ(p.force[0], Vec3::Zero()) << "and unloaded";
    EXPECT_EQ(s.moving(), std::vector<int>{2});
    EXPECT_EQ(s.nAsleep(p), 2u);
}

TEST(Sleeping, aFastSpeedResetsTheCount)
{
    ParticleStore p = threeSpheres();
    Sleeping s = sleeping(3);
    s.listMoving(p);
    endOfStep(s, p, 0.0);
    endOfStep(s, p, 0.0);
    p.angularVelocity[1] = Vec3(0, 0, 2.0);     // surface speed 4 mm/s
    endOfStep(s, p, 0.0);
    EXPECT_EQ(p.quietSteps[1], 0);
    EXPECT_EQ(p.asleep[0], 1);
    EXPECT_EQ(p.asleep[1], 0);
}

TEST(Sleeping, aContactFasterThanTheWakeSpeedWakesTheSleeper)
{
    ParticleStore p = threeSpheres();
    Sleeping s = sleeping(5);
    p.asleep[1] = 1;
    s.listMoving(p);
    EXPECT_EQ(s.moving(), (std::vector<int>{0, 2}));
    p.velocity[0] = Vec3(1, 0, 0);          // awake, not quiet

    std::vector<int> woken = endOfStep(s, p, 0.09);
    EXPECT_TRUE(woken.empty()) << "below the wake speed";
    EXPECT_EQ(p.asleep[1], 1);

    p.force[1] = Vec3(0, 0, 5);
    woken = endOfStep(s, p, 0.11);
    EXPECT_EQ(woken, std::vector<int>{1});
    EXPECT_EQ(p.asleep[1], 0);
    EXPECT_EQ(p.force[1], Vec3::Zero()) << "restarts from rest";
    EXPECT_EQ(s.moving(), (std::vector<int>{0, 1, 2}));

    // with sleeping off nobody is asleep, whatever the flags
    Sleeping off;
    off.listMoving(p);
    p.asleep[2] = 1;
    EXPECT_EQ(off.nAsleep(p), 0u);
}
