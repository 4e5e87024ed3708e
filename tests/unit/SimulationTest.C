// Insertion, sinks and the mass ledger, restart, and a poured heap (doc/theory.md
// §6; issue: insertion reaches its target mass flow within 1% over 2 s, the
// ledger is exact, restart is bitwise, a poured heap comes to rest and
// stays at rest).
#include "Simulation.H"
#include "TestScenes.H"

#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <random>
#include <set>

using namespace dem;

namespace
{

// Open box 0.2 x 0.2 m: floor and four side walls.
WallSet openBox(int material, double half)
{
    WallSet walls;
    walls.addPlane({Vec3::Zero(), Vec3::UnitZ()}, material, "floor");
    walls.addPlane({Vec3(-half, 0, 0), Vec3::UnitX()}, material, "xMin");
    walls.addPlane({Vec3(half, 0, 0), -Vec3::UnitX()}, material, "xMax");
    walls.addPlane({Vec3(0, -half, 0), Vec3::UnitY()}, material, "yMin");
    walls.addPlane({Vec3(0, half, 0), -Vec3::UnitY()}, material, "yMax");
    return walls;
}

std::vector<SizeClass> driMix()
{
    return
    {
        {"d5", 0.005, 1.0/3, 0}, {"d8", 0.008, 1.0/3, 0},
        {"d11", 0.011, 1.0/3, 0}
    };
}

// Charging into the box at `rate` through a box region near the top, with
// a sink in one corner of the floor.
Simulation charging(double rate, double half, double dtFraction)
{
    const Material p = test::dri(), w = test::steel();
    System system
    (
        test::particleAndWall(p, w), openBox(1, half), PeriodicBoundary(),
        Vec3(0, 0, -9.81), dtFraction*test::rayleighTime(p, 0.0025), 0.001
    );
    InsertionRegion region;
    region.lower = Vec3(-0.05, -0.05, 0.25);
    region.upper = Vec3(0.05, 0.05, 0.30);
    std::vector<Inserter> inserters;
    inserters.emplace_back
    (
        "feed", region, driMix(), rate, 0.0, 1e9, Vec3(0, 0, -1.0), 42
    );
    std::vector<Sink> sinks;
    sinks.push_back
    (
        {"corner", Vec3(-half, -half, -1), Vec3(-half + 0.03, -half + 0.03, 0.012)}
    );
    return Simulation
    (
        std::move(system), std::move(inserters), std::move(sinks),
        Vec3(-half, -half, -0.01), Vec3(half, half, 1.0)
    );
}

} // namespace

TEST(Insertion, massFlowWithinOnePercentAndLedgerExact)
{
    const double rate = 0.14;
    Simulation sim = charging(rate, 0.1, 0.2);
    const double dt = sim.system().timeStep();
    const long nSteps = long(2.0/dt);
    double worstHalfParticleError = 0;
    for (long n = 1; n <= nSteps; ++n)
    {
        sim.step();
        if (n % 5000 == 0)
        {
            // After every step the inserted mass is within half of the
            // largest particle of the target.
            const double target = sim.inserters()[0].targetMass(sim.system().time());
            worstHalfParticleError = std::max
            (
                worstHalfParticleError,
                std::abs(sim.inserters()[0].insertedMass() - target)
            );
            const MassLedger l = sim.ledger();
            ASSERT_EQ(l.countImbalance(), 0);
            ASSERT_NEAR(l.massImbalance(), 0, 1e-12);
        }
    }
    const double largest = 3500*M_PI/6*std::pow(0.011, 3);
    EXPECT_LE(worstHalfParticleError, 0.5*largest + 1e-12);

    const double target = rate*sim.system().time();
    const Inserter& feed = sim.inserters()[0];
    EXPECT_NEAR(feed.insertedMass(), target, 0.01*target);
    for (const double m : feed.insertedMassPerClass())
    {
        EXPECT_NEAR(m, target/3, largest);
    }
    EXPECT_EQ(feed.nDeferred(), 0);

    const MassLedger l = sim.ledger();
    EXPECT_GT(l.removedCount, 0) << "the corner sink drained particles";
    EXPECT_EQ(l.countImbalance(), 0);
    EXPECT_NEAR(l.massImbalance(), 0, 1e-12);
}

TEST(Insertion, noInsertedParticleOverlaps)
{
    Simulation sim = charging(2.0, 0.1, 0.2);
    for (int n = 0; n < 2000; ++n)
    {
        sim.step();
    }
    const ParticleStore& p = sim.system().particles();
    ASSERT_GT(p.nLocal, 100u);
    double deepest = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        for (std::size_t j = i + 1; j < p.nLocal; ++j)
        {
            const double overlap =
                p.radius[i] + p.radius[j] - (p.position[i] - p.position[j]).norm();
            deepest = std::max(deepest, overlap/std::min(p.radius[i], p.radius[j]));
        }
    }
    // Falling stream at 1 m/s: impacts overlap a few per cent at most.
    EXPECT_LT(deepest, 0.05);
}

namespace
{

// n steps, a state written (gzip-compressed or plain), n more steps; and n
// steps from the state read back: the two runs must agree bit for bit.
// Returns the state file's size.
std::size_t expectRestartBitForBit(bool compressed)
{
    const long n = 3000;
    const std::string file = ::testing::TempDir() + "/burdenDemState";

    Simulation continuous = charging(0.5, 0.1, 0.2);
    for (long s = 0; s < n; ++s)
    {
        continuous.step();
    }
    continuous.setStateCompression(compressed);
    continuous.writeState(file);
    for (long s = 0; s < n; ++s)
    {
        continuous.step();
    }

    Simulation restarted = charging(0.5, 0.1, 0.2);
    restarted.readState({file});
    for (long s = 0; s < n; ++s)
    {
        restarted.step();
    }
    std::FILE* f = std::fopen(file.c_str(), "rb");
    unsigned char magic[2] = {};
    const bool gzipped =
        f && std::fread(magic, 1, 2, f) == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
    std::fseek(f, 0, SEEK_END);
    const std::size_t size = std::size_t(std::ftell(f));
    std::fclose(f);
    std::remove(file.c_str());
    EXPECT_EQ(gzipped, compressed) << "gzip magic bytes";

    const ParticleStore& a = continuous.system().particles();
    const ParticleStore& b = restarted.system().particles();
    EXPECT_GT(a.nLocal, 50u);
    EXPECT_EQ(a.nLocal, b.nLocal);
    EXPECT_EQ(continuous.system().stepCount(), restarted.system().stepCount());
    EXPECT_EQ(continuous.system().time(), restarted.system().time());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < std::min(a.nLocal, b.nLocal); ++i)
    {
        differing += a.id[i] != b.id[i] || a.position[i] != b.position[i]
            || a.velocity[i] != b.velocity[i]
            || a.angularVelocity[i] != b.angularVelocity[i];
    }
    EXPECT_EQ(differing, 0u);
    EXPECT_EQ(continuous.ledger().removedCount, restarted.ledger().removedCount);
    return size;
}

} // namespace

TEST(Restart, nStepsRestartNStepsEqualsTwoNStepsBitForBit)
{
    expectRestartBitForBit(false);
}

TEST(Restart, compressedStateRestartsBitForBitAndIsSmaller)
{
    // (the same charge, so the same state: gzip's fastest level keeps
    // less than half of it)
    const std::size_t plain = expectRestartBitForBit(false);
    const std::size_t compressed = expectRestartBitForBit(true);
    EXPECT_LT(compressed, plain/2);
}

namespace
{

// The heap of the Heap test (rough floor, 5 and 8 mm spheres poured from a
// narrow region over 1.2 s), with or without sleeping.
Simulation heapPour(bool sleeping, std::vector<Sink> sinks = {})
{
    Material p = test::dri(), w = test::steel();
    w.slidingFriction = 0.9;
    w.rollingFriction = 0.3;
    System system
    (
        test::particleAndWall(p, w), test::floorOnly(1),
        PeriodicBoundary(), Vec3(0, 0, -9.81),
        0.2*test::rayleighTime(p, 0.0025), 0.001
    );
    SleepSettings sleep;
    sleep.enabled = sleeping;
    system.setSleep(sleep);
    InsertionRegion region;
    region.lower = Vec3(-0.012, -0.012, 0.01);
    region.upper = Vec3(0.012, 0.012, 0.06);
    std::vector<Inserter> inserters;
    inserters.emplace_back
    (
        "pour", region,
        std::vector<SizeClass>{{"d5", 0.005, 0.5, 0}, {"d8", 0.008, 0.5, 0}},
        0.15, 0.0, 1.2, Vec3::Zero(), 7
    );
    return Simulation
    (
        std::move(system), std::move(inserters), std::move(sinks),
        Vec3::Constant(-1), Vec3::Constant(1)
    );
}

// Height of the top and mass-weighted mean distance from the axis.
void heapShape(const ParticleStore& ps, double& height, double& meanRadius)
{
    height = 0;
    double moment = 0;
    for (std::size_t i = 0; i < ps.nLocal; ++i)
    {
        height = std::max(height, ps.position[i].z() + ps.radius[i]);
        moment += ps.mass[i]*std::hypot(ps.position[i].x(), ps.position[i].y());
    }
    meanRadius = moment/ps.totalMass();
}

} // namespace

TEST(Heap, pouredHeapComesToRestAndStaysAtRest)
{
    // 400 particles (mu_s 0.5, mu_r 0.05 between them) poured from a
    // narrow region onto a rough floor (mu_s 0.9, mu_r 0.3: the usual base
    // of a repose test, so the first layer does not roll away).
    //
    // At rest: 99% of the particles slower than 10 um/s and none faster
    // than 1 mm/s, for 0.2 s in a row. Stays at rest: over 0.3 s more, 99%
    // move less than 1 um and none more than 0.3 mm. (A surface particle
    // may creep for seconds in a shallow pocket before it settles; a heap
    // that jitters moves hundreds of particles by millimetres.)
    Simulation sim = heapPour(false);
    const double dt = sim.system().timeStep();
    const ParticleStore& ps = sim.system().particles();
    auto atRest = [&]()
    {
        std::size_t slow = 0;
        double fastest = 0;
        for (std::size_t i = 0; i < ps.nLocal; ++i)
        {
            const double v = ps.velocity[i].norm();
            slow += v < 1e-5;
            fastest = std::max(fastest, v);
        }
        return slow >= 0.99*ps.nLocal && fastest < 1e-3;
    };
    double quietSince = -1;
    while (sim.system().time() < 5.0)
    {
        for (int s = 0; s < 500; ++s)
        {
            sim.step();
        }
        if (sim.system().time() < 1.2 || !atRest())
        {
            quietSince = -1;
        }
        else if (quietSince < 0)
        {
            quietSince = sim.system().time();
        }
        else if (sim.system().time() - quietSince > 0.2)
        {
            break;
        }
    }
    ASSERT_GT(ps.nLocal, 350u);
    ASSERT_LT(sim.system().time(), 5.0) << "the heap never came to rest";
    std::cout << "heap at rest from t = " << quietSince << " s\n";

    const std::vector<Vec3> before(ps.position.begin(), ps.position.begin() + ps.nLocal);
    const long more = long(0.3/dt);
    for (long s = 0; s < more; ++s)
    {
        sim.step();
    }
    double drift = 0, height = 0, spread = 0;
    std::size_t still = 0;
    for (std::size_t i = 0; i < ps.nLocal; ++i)
    {
        const double d = (ps.position[i] - before[i]).norm();
        drift = std::max(drift, d);
        still += d < 1e-6;
        height = std::max(height, ps.position[i].z() + ps.radius[i]);
        spread = std::max(spread, std::hypot(ps.position[i].x(), ps.position[i].y()));
    }
    EXPECT_TRUE(atRest());
    EXPECT_GE(still, 0.99*ps.nLocal) << "particles crept while at rest";
    EXPECT_LT(drift, 3e-4);
    // A heap, not a monolayer: its slope height/radius is that of a
    // granular heap of this friction (repose about 20-35 degrees).
    const double slope = std::atan2(height, spread)*180/M_PI;
    std::cout << "heap height " << height << " m, radius " << spread
              << " m, mean slope " << slope << " deg, largest creep "
              << drift << " m\n";
    EXPECT_GT(slope, 12);
    EXPECT_LT(slope, 45);
}

TEST(Sleeping, restingParticlesSleepWakeWhenHitAndChangeNothing)
{
    // The same heap poured with and without sleeping: nearly every particle
    // of the settled heap sleeps and the heap has the same height and mean
    // radius within the scatter of a heap (a diameter; 10%). A sphere
    // dropped on it wakes the particles it hits without sinking into the
    // sleeping ones, and everything sleeps again.
    Simulation awake = heapPour(false);
    Simulation sleeping = heapPour(true);
    while (awake.system().time() < 3.0)
    {
        awake.step();
        sleeping.step();
    }
    const ParticleStore& pa = awake.system().particles();
    const ParticleStore& ps = sleeping.system().particles();
    ASSERT_EQ(pa.nLocal, ps.nLocal);
    EXPECT_GT(sleeping.system().nAsleep(), 0.9*ps.nLocal);
    double ha, ra, hs, rs;
    heapShape(pa, ha, ra);
    heapShape(ps, hs, rs);
    EXPECT_NEAR(hs, ha, 0.008) << "heap height";
    EXPECT_NEAR(rs, ra, 0.1*ra) << "heap mean radius";

    const Label dropId = 100000;
    sleeping.system().addParticle
    (
        dropId, Vec3(0, 0, hs + 0.02), Vec3(0, 0, -0.5), Vec3::Zero(), 0.004,
        0, 1
    );
    const std::size_t asleepBefore = sleeping.system().nAsleep();
    std::size_t fewestAsleep = asleepBefore;
    double deepest = 0;
    while (sleeping.system().time() < 4.0)
    {
        sleeping.step();
        fewestAsleep = std::min(fewestAsleep, sleeping.system().nAsleep());
        for (std::size_t i = 0; i < ps.nLocal; ++i)
        {
            if (ps.id[i] != dropId)
            {
                continue;
            }
            for (std::size_t j = 0; j < ps.nLocal; ++j)
            {
                if (j != i)
                {
                    const double overlap = ps.radius[i] + ps.radius[j]
                      - (ps.position[i] - ps.position[j]).norm();
                    deepest = std::max(deepest, overlap/ps.radius[j]);
                }
            }
        }
    }
    EXPECT_LT(fewestAsleep, asleepBefore) << "the impact woke particles";
    EXPECT_GT(sleeping.system().nAsleep(), 0.9*ps.nLocal) << "asleep again";
    // An elastic impact at about 0.8 m/s overlaps some 5% of the smaller
    // radius (Hertz); a particle sinking into unresponsive sleepers would
    // reach 100%.
    EXPECT_LT(deepest, 0.15) << "sleeping particles still push back";
}

TEST(Sleeping, sleepingParticlesCarryNoLoad)
{
    // A step does no work for a resting particle (Sleeping.H): while a sphere
    // dropped on the sleeping heap wakes some of it, every particle that
    // sleeps throughout carries no load (zero force and torque, as written
    // in its state), although the awake ones press on it.
    Simulation sim = heapPour(true);
    while (sim.system().time() < 3.0)
    {
        sim.step();
    }
    const ParticleStore& p = sim.system().particles();
    ASSERT_GT(sim.system().nAsleep(), 0.9*p.nLocal);
    std::map<Label, std::pair<Vec3, Vec3>> loadOf;
    double top = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        top = std::max(top, p.position[i].z() + p.radius[i]);
        if (p.asleep[i])
        {
            loadOf[p.id[i]] = {p.force[i], p.torque[i]};
            ASSERT_EQ(p.force[i], Vec3::Zero()) << "id " << p.id[i];
            ASSERT_EQ(p.torque[i], Vec3::Zero()) << "id " << p.id[i];
        }
    }
    sim.system().addParticle
    (
        300000, Vec3(0, 0, top + 0.02), Vec3(0, 0, -0.5), Vec3::Zero(),
        0.004, 0, 1
    );
    std::set<Label> woken;
    std::size_t pressedOn = 0;
    while (sim.system().time() < 3.3)
    {
        sim.step();
        for (std::size_t i = 0; i < p.nLocal; ++i)
        {
            const auto found = loadOf.find(p.id[i]);
            if (found == loadOf.end() || woken.count(p.id[i]))
            {
                continue;
            }
            if (!p.asleep[i])
            {
                woken.insert(p.id[i]);
                continue;
            }
            ASSERT_EQ(p.force[i], found->second.first) << "id " << p.id[i];
            ASSERT_EQ(p.torque[i], found->second.second) << "id " << p.id[i];
        }
        if (sim.system().stepCount() % 50 == 0)
        {
            for (std::size_t i = 0; i < p.nLocal; ++i)
            {
                for (std::size_t j = 0; j < p.nLocal; ++j)
                {
                    const double reach = p.radius[i] + p.radius[j];
                    pressedOn += !p.asleep[i] && p.asleep[j]
                     && (p.position[i] - p.position[j]).squaredNorm()
                      < reach*reach;
                }
            }
        }
    }
    EXPECT_GT(woken.size(), 0u) << "the impact woke particles";
    EXPECT_LT(woken.size(), loadOf.size()) << "others slept throughout";
    EXPECT_GT(pressedOn, 0u) << "awake particles pressed on sleeping ones";
}

TEST(Sleeping, restingHeapWeighsOnTheFloorAsleepOrAwake)
{
    // At rest the floor carries the heap's whole weight (statics). Asleep,
    // the particles' wall contacts are not evaluated; System::wallLoads
    // then adds their resting loads (the elastic force of their overlaps
    // and their springs), so the floor's load is the same: within 1%.
    for (const bool sleeping : {false, true})
    {
        Simulation sim = heapPour(sleeping);
        while (sim.system().time() < 3.0)
        {
            sim.step();
        }
        const ParticleStore& p = sim.system().particles();
        if (sleeping)
        {
            ASSERT_GT(sim.system().nAsleep(), 0.9*p.nLocal);
        }
        const double weight = p.totalMass()*9.81;
        const Vec3 floorLoad = sim.system().wallLoads()[0];
        std::cout << "    sleeping " << sleeping << ": floor load "
                  << -floorLoad.z()/weight << " of the weight " << weight
                  << " N\n";
        EXPECT_NEAR(-floorLoad.z()/weight, 1, 0.01) << "sleeping " << sleeping;
        EXPECT_LT(std::hypot(floorLoad.x(), floorLoad.y()), 0.01*weight);
    }
}

TEST(Sleeping, everyLiveContactListedOnceWhileParticlesWake)
{
    // Contacts between two sleeping particles leave the neighbour list
    // (dormant) and come back when one of them wakes, by the patch of
    // listWoken or by a rebuild. Checked against all pairs: while a
    // shower of spheres wakes part of a sleeping heap, every touching pair
    // with an awake particle is listed, and no pair is listed twice.
    Simulation sim = heapPour(true);
    while (sim.system().time() < 3.0)
    {
        sim.step();
    }
    const ParticleStore& p = sim.system().particles();
    ASSERT_GT(sim.system().nAsleep(), 0.9*p.nLocal);
    double top = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        top = std::max(top, p.position[i].z() + p.radius[i]);
    }
    // A shower of fast spheres (reaching ahead in the list, NeighbourList.H) that
    // also hit each other.
    std::mt19937 random(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 20; ++k)
    {
        sim.system().addParticle
        (
            200000 + k,
            Vec3(0.02*u(random), 0.02*u(random), top + 0.02 + 0.01*k),
            Vec3(0.3*u(random), 0.3*u(random), -3.5 + 1.5*u(random)),
            Vec3::Zero(),
            0.0025 + 0.0015*(k % 2), 0, k % 2
        );
    }
    const std::size_t asleepBefore = sim.system().nAsleep();
    std::size_t fewestAsleep = asleepBefore, checks = 0, live = 0;
    std::size_t missing = 0, duplicated = 0, mostReaching = 0;
    for (long step = 0; step < 8000; ++step)
    {
        sim.step();
        fewestAsleep = std::min(fewestAsleep, sim.system().nAsleep());
        mostReaching = std::max(mostReaching, sim.system().nReaching());
        if (step % 50 != 0)
        {
            continue;
        }
        ++checks;
        std::vector<ListedPair> listed = sim.system().listedPairs();
        duplicated += listed.size()
          - (std::unique(listed.begin(), listed.end()) - listed.begin());
        listed.erase(std::unique(listed.begin(), listed.end()), listed.end());
        for (std::size_t i = 0; i < p.nLocal; ++i)
        {
            for (std::size_t j = i + 1; j < p.nLocal; ++j)
            {
                const double reach = p.radius[i] + p.radius[j];
                if
                (
                    (p.asleep[i] && p.asleep[j])
                 || (p.position[i] - p.position[j]).squaredNorm() >= reach*reach
                )
                {
                    continue;
                }
                ++live;
                const ListedPair key
                {
                    std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j]),
                    {{0, 0, 0}}
                };
                missing +=
                    !std::binary_search(listed.begin(), listed.end(), key);
            }
        }
    }
    std::cout << "    " << checks << " checks, " << live
              << " live contacts seen, fewest asleep " << fewestAsleep
              << " of " << p.nLocal << " (" << asleepBefore
              << " before the drop), up to " << mostReaching
              << " reaching\n";
    EXPECT_LT(fewestAsleep, asleepBefore - 5) << "the drop woke particles";
    EXPECT_GE(mostReaching, 10u) << "fast spheres reached ahead";
    EXPECT_EQ(missing, 0u);
    EXPECT_EQ(duplicated, 0u);
}

TEST(Sleeping, sinkOpeningUnderARestingHeapDrainsIt)
{
    // The loops of a step skip resting particles, the drain included; a
    // sink that opens under a heap asleep must still take every particle
    // whose centre it holds, at once, and the ledger stay exact.
    Sink half{"half", Vec3(0, -1, -1), Vec3(1, 1, 1)};
    half.startTime = 3.0;
    Simulation sim = heapPour(true, {half});
    const ParticleStore& p = sim.system().particles();
    auto inSink = [&](bool asleepOnly)
    {
        long n = 0;
        for (std::size_t i = 0; i < p.nLocal; ++i)
        {
            n += p.position[i].x() >= 0 && (!asleepOnly || p.asleep[i]);
        }
        return n;
    };
    while (sim.system().time() + sim.system().timeStep() < 3.0)
    {
        sim.step();
    }
    // (the sleeping ones do not move in the step)
    const long asleepInSink = inSink(true);
    ASSERT_GT(sim.system().nAsleep(), 0.9*p.nLocal);
    ASSERT_GT(asleepInSink, 0.3*p.nLocal);
    sim.step();         // the sink opens
    EXPECT_EQ(inSink(false), 0) << "particles left in the open sink";
    const MassLedger l = sim.ledger();
    EXPECT_GE(l.removedCount, asleepInSink);
    EXPECT_EQ(l.initialCount + l.insertedCount, l.presentCount + l.removedCount);
}

TEST(Sleeping, stateWrittenAsleepRunsAwakeWithSleepingOff)
{
    // A bed saved with its particles asleep, read by a run with sleeping
    // off: every particle is integrated (moved and pushed by the walls), so
    // the heap stays as it is, without the overlaps of particles whose
    // velocities grow while they stand still.
    const std::string file = ::testing::TempDir() + "/burdenDemStateAsleep";
    Simulation sleeping = heapPour(true);
    while (sleeping.system().time() < 3.0)
    {
        sleeping.step();
    }
    ASSERT_GT(sleeping.system().nAsleep(), 0.9*sleeping.system().particles().nLocal);
    sleeping.writeState(file);
    Simulation awake = heapPour(false);
    awake.readState({file});
    std::remove(file.c_str());
    const ParticleStore& p = awake.system().particles();
    std::size_t flagged = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        flagged += p.asleep[i];
    }
    EXPECT_EQ(flagged, 0u);
    for (int s = 0; s < 5000; ++s)
    {
        awake.step();
    }
    double fastest = 0, deepest = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        fastest = std::max(fastest, p.velocity[i].norm());
        deepest = std::max(deepest, (p.radius[i] - p.position[i].z())/p.radius[i]);
        for (std::size_t j = i + 1; j < p.nLocal; ++j)
        {
            const double overlap = p.radius[i] + p.radius[j]
              - (p.position[i] - p.position[j]).norm();
            deepest = std::max(deepest, overlap/std::min(p.radius[i], p.radius[j]));
        }
    }
    EXPECT_LT(fastest, 0.05) << "m/s";
    EXPECT_LT(deepest, 0.05) << "overlap / radius";
}

TEST(Sleeping, restartIsBitwiseWithSleepingParticles)
{
    const long n = 40000;
    const std::string file = ::testing::TempDir() + "/burdenDemStateSleep";

    Simulation continuous = heapPour(true);
    for (long s = 0; s < n; ++s)
    {
        continuous.step();
    }
    const std::size_t asleep = continuous.system().nAsleep();
    continuous.writeState(file);
    for (long s = 0; s < n; ++s)
    {
        continuous.step();
    }
    Simulation restarted = heapPour(true);
    restarted.readState({file});
    for (long s = 0; s < n; ++s)
    {
        restarted.step();
    }
    std::remove(file.c_str());
    EXPECT_GT(asleep, 0u);
    const ParticleStore& a = continuous.system().particles();
    const ParticleStore& b = restarted.system().particles();
    ASSERT_EQ(a.nLocal, b.nLocal);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.nLocal; ++i)
    {
        differing += a.position[i] != b.position[i]
            || a.velocity[i] != b.velocity[i] || a.asleep[i] != b.asleep[i];
    }
    EXPECT_EQ(differing, 0u);
}
