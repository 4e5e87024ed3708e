// The decomposed DEM (Decomposition.H) against the same run on one rank:
// a pour into a walled 45° sector, cut in two halves by azimuth, so the
// particles cross the processor cut and both cyclic faces while they fall,
// collide and settle. The ranks are threads here (ThreadCommunicator); the
// OpenFOAM solvers run the same code over MPI.
//
// Checked: every particle of the serial run exists on exactly one rank
// (ids unique), the ledger is exact, as many sleep, and positions and
// velocities equal the serial ones to round-off growth: 1e-9 m and
// 1e-7 m/s (measured 5e-14 m and 6e-11 m/s after 2000 steps of the pour,
// 4e-14 m and 3e-11 m/s after 1500 steps of the woken bed). The sums of
// contact forces are taken in another order, and a dense pour amplifies
// round-off about tenfold every 250 steps, so the runs are kept short;
// a lost spring or contact shows as 1e-5 m or more within 50 steps.
//
// The same with BalancedWedges owning the particles (cuts that move with a
// load that here is made unequal on purpose), and its two rules: the cuts
// of a weight histogram and the shares that equalise busy times.
#include "BalancedWedges.H"
#include "Decomposition.H"
#include "Simulation.H"
#include "TestScenes.H"

#include <gtest/gtest.h>

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

using namespace dem;

namespace
{

// Shared mailboxes and a barrier for the ranks of one test.
struct Hub
{
    explicit Hub(int n)
    :
        nRanks(n),
        mail(n, std::vector<Bytes>(n)),
        values(n)
    {}

    const int nRanks;
    std::vector<std::vector<Bytes>> mail;       // [from][to]
    std::vector<std::vector<double>> values;
    std::mutex mutex;
    std::condition_variable released;
    int arrived = 0;
    long generation = 0;

    void barrier()
    {
        std::unique_lock<std::mutex> lock(mutex);
        const long mine = generation;
        if (++arrived == nRanks)
        {
            arrived = 0;
            ++generation;
            released.notify_all();
            return;
        }
        released.wait(lock, [&] { return generation != mine; });
    }
};

class ThreadCommunicator : public Communicator
{
public:
    ThreadCommunicator(Hub& hub, int rank) : hub_(hub), rank_(rank) {}

    int rank() const override { return rank_; }
    int size() const override { return hub_.nRanks; }

    using Communicator::allToAll;

    void allToAll
    (
        const std::vector<Bytes>& send,
        std::vector<Bytes>& received
    ) override
    {
        for (int r = 0; r < size(); ++r)
        {
            hub_.mail[rank_][r] = r == rank_ ? Bytes() : send[r];
        }
        hub_.barrier();
        received.resize(size());
        for (int r = 0; r < size(); ++r)
        {
            received[r] = hub_.mail[r][rank_];
        }
        hub_.barrier();
    }

    std::vector<Bytes> allGather(const Bytes& mine) override
    {
        hub_.mail[rank_][0] = mine;
        hub_.barrier();
        std::vector<Bytes> all(size());
        for (int r = 0; r < size(); ++r)
        {
            all[r] = hub_.mail[r][0];
        }
        hub_.barrier();
        return all;
    }

    void sum(std::vector<double>& v) override { reduce(v, false); }
    void max(std::vector<double>& v) override { reduce(v, true); }

private:
    Hub& hub_;
    const int rank_;

    void reduce(std::vector<double>& v, bool takeMax)
    {
        hub_.values[rank_] = v;
        hub_.barrier();
        for (std::size_t k = 0; k < v.size(); ++k)
        {
            v[k] = hub_.values[0][k];
            for (int r = 1; r < size(); ++r)
            {
                const double x = hub_.values[r][k];
                v[k] = takeMax ? std::max(v[k], x) : v[k] + x;
            }
        }
        hub_.barrier();
    }
};

// Rank 0 owns the first half of the sector's angle, rank 1 the rest.
class HalfSector : public Partition
{
public:
    explicit HalfSector(int rank) : rank_(rank) {}

    bool contains(const Vec3& x, Label) override
    {
        return (std::atan2(x.y(), x.x()) < M_PI/8) == (rank_ == 0);
    }

private:
    const int rank_;
};

struct State
{
    Vec3 x, v, omega;
};

Simulation pour(bool sleeping)
{
    System system = test::walledSector(0.1);
    if (sleeping)
    {
        system.setSleep({true, 5e-3, 100, 2e-2});
    }
    return test::sectorPour
    (
        std::move(system), 0.06, 0.3, 0.05, Vec3(0, 0, -0.5), 7
    );
}

std::map<Label, State> owned(const ParticleStore& p)
{
    std::map<Label, State> states;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (!p.isHalo(i))
        {
            states[p.id[i]] = {p.position[i], p.velocity[i], p.angularVelocity[i]};
        }
    }
    return states;
}

struct RunResult
{
    std::map<Label, State> states;
    std::size_t duplicates = 0;
    long ledgerImbalance = 0;
    long presentCount = 0;
    long migrated = 0;
    std::size_t halo = 0;
    std::size_t asleep = 0;
    // BalancedWedges only: rank 0's share at the end, moves of the cuts
    double share0 = 0.5;
    int moves = 0;
};

// Spheres thrown onto the settled bed, waking it across the cut and the
// cyclic faces.
void throwSpheres(System& system)
{
    for (int k = 0; k < 6; ++k)
    {
        const double phi = (k % 3)*M_PI/8 + 0.01, rho = 0.03 + 0.012*k;
        system.addParticle
        (
            100000 + k, Vec3(rho*std::cos(phi), rho*std::sin(phi), 0.05),
            Vec3(0, 0, -1.5), Vec3::Zero(), 0.004, 0, 1
        );
    }
}

// The pour, or from a state file with spheres thrown onto it.
void start(Simulation& sim, const std::string& stateFile, bool adds)
{
    if (stateFile.empty())
    {
        return;
    }
    sim.readState({stateFile});
    sim.distribute();
    if (adds)
    {
        throwSpheres(sim.system());
    }
}

RunResult runSerial(bool sleeping, long steps, const std::string& stateFile)
{
    Simulation sim = pour(sleeping);
    start(sim, stateFile, true);
    for (long n = 0; n < steps; ++n)
    {
        sim.step();
    }
    RunResult result;
    result.states = owned(sim.system().particles());
    result.ledgerImbalance = sim.ledger().countImbalance();
    result.presentCount = sim.ledger().presentCount;
    result.asleep = sim.system().nAsleep();
    return result;
}

// Ranks that own by halves (HalfSector) or by BalancedWedges; for these,
// rank 1 is made three times slower than rank 0 (its busy clock runs 3 s
// per particle and step, rank 0's 1 s), so the cuts move towards rank 1's
// side and particles migrate that would not with fixed halves.
RunResult runTwoRanks
(
    bool sleeping,
    long steps,
    const std::string& stateFile,
    bool balanced
)
{
    Hub hub(2);
    std::vector<std::map<Label, State>> parts(2);
    std::vector<RunResult> results(2);
    std::vector<std::thread> threads;
    for (int rank = 0; rank < 2; ++rank)
    {
        threads.emplace_back([&, rank]
        {
            ThreadCommunicator comm(hub, rank);
            Simulation sim = pour(sleeping);
            const System& system = sim.system();
            std::unique_ptr<Partition> part(new HalfSector(rank));
            BalancedWedges* wedges = nullptr;
            if (balanced)
            {
                WedgeBalance settings;
                settings.interval = 3;
                // busy: cost x owned particles x steps, the particles
                // counted when the clock is read (at each move)
                const double cost = rank == 1 ? 3.0 : 1.0;
                long lastStep = 0;
                double busy = 0;
                wedges = new BalancedWedges
                (
                    system.periodic(), rank, 2,
                    [&system, cost, lastStep, busy]() mutable
                    {
                        busy += cost*system.particles().nOwned()
                            *(system.stepCount() - lastStep);
                        lastStep = system.stepCount();
                        return busy;
                    },
                    settings
                );
                part.reset(wedges);
            }
            Decomposition decomposition(comm, *part);
            sim.setDecomposition(&decomposition);
            start(sim, stateFile, rank == 0);
            for (long n = 0; n < steps; ++n)
            {
                sim.step();
            }
            const MassLedger ledger = sim.ledger();
            parts[rank] = owned(sim.system().particles());
            results[rank].ledgerImbalance = ledger.countImbalance();
            results[rank].presentCount = ledger.presentCount;
            results[rank].migrated = decomposition.nMigrated();
            results[rank].halo = decomposition.nHalo();
            results[rank].asleep = sim.system().nAsleep();
            if (wedges)
            {
                results[rank].share0 = wedges->shares()[0];
                results[rank].moves = wedges->nMoves();
            }
        });
    }
    for (std::thread& t : threads)
    {
        t.join();
    }
    RunResult merged = results[0];
    merged.migrated += results[1].migrated;
    merged.halo += results[1].halo;
    merged.asleep += results[1].asleep;
    for (const auto& part : parts)
    {
        for (const auto& entry : part)
        {
            merged.duplicates += !merged.states.insert(entry).second;
        }
    }
    EXPECT_EQ(results[0].presentCount, results[1].presentCount);
    EXPECT_EQ(results[0].ledgerImbalance, results[1].ledgerImbalance);
    return merged;
}

void compare
(
    bool sleeping,
    long steps,
    const std::string& stateFile = "",
    bool balanced = false
)
{
    const RunResult serial = runSerial(sleeping, steps, stateFile);
    const RunResult split = runTwoRanks(sleeping, steps, stateFile, balanced);

    ASSERT_GT(serial.states.size(), 500u);
    EXPECT_EQ(split.duplicates, 0u);
    // The thrown spheres come from no inserter: the ledger misses them.
    const long thrown = stateFile.empty() ? 0 : 6;
    EXPECT_EQ(serial.ledgerImbalance, -thrown);
    EXPECT_EQ(split.ledgerImbalance, -thrown);
    EXPECT_EQ(split.presentCount, long(serial.states.size()));
    ASSERT_EQ(split.states.size(), serial.states.size());
    EXPECT_GT(split.migrated, 0);       // the cut was crossed
    EXPECT_GT(split.halo, 10u);

    double dx = 0, dv = 0;
    int crossedFaces = 0;
    for (const auto& entry : serial.states)
    {
        const auto found = split.states.find(entry.first);
        ASSERT_NE(found, split.states.end()) << "particle " << entry.first;
        dx = std::max(dx, (found->second.x - entry.second.x).norm());
        dv = std::max(dv, (found->second.v - entry.second.v).norm());
        crossedFaces += std::atan2(entry.second.x.y(), entry.second.x.x()) < 0.02;
    }
    std::printf
    (
        "%zu particles (%zu / %zu asleep), %ld migrations, %zu halo copies "
        "at the end: max |dx| %.3g m, max |dv| %.3g m/s\n",
        serial.states.size(), serial.asleep, split.asleep, split.migrated,
        split.halo, dx, dv
    );
    EXPECT_EQ(split.asleep, serial.asleep);
    EXPECT_LT(dx, 1e-9);
    EXPECT_LT(dv, 1e-7);
    EXPECT_GT(crossedFaces, 0);
    if (balanced)
    {
        // rank 0, three times as fast, ends with about 3/4 of the weight
        std::printf
        (
            "balanced wedges: %d moves, rank 0's share %.3f\n",
            split.moves, split.share0
        );
        EXPECT_GT(split.moves, 10);
        EXPECT_GT(split.share0, 0.65);
        EXPECT_LT(split.share0, 0.85);
    }
}

} // namespace

TEST(Decomposition, twoRanksFollowTheSerialPourAcrossCutAndCyclicFaces)
{
    compare(false, 2000);
}

// A bed poured and settled in one run, asleep, read by both ranks, then
// woken by spheres thrown onto it: sleeping, waking and dormant contacts
// across the cut.
TEST(Decomposition, twoRanksFollowASleepingBedWokenAcrossTheCut)
{
    const std::string file = "decompositionTest.demState";
    {
        Simulation sim = pour(true);
        for (long n = 0; n < 12000; ++n)
        {
            sim.step();
        }
        ASSERT_GT(sim.system().nAsleep(), 500u);
        sim.writeState(file);
    }
    compare(true, 1500, file);
    std::remove(file.c_str());
}

TEST(Decomposition, balancedWedgesFollowTheSerialPourWhileTheirCutsMove)
{
    compare(false, 2000, "", true);
}

// A uniform weight is cut at the shares' angles, a concentrated one within
// the bin that holds the share's end (linear in the bin).
TEST(BalancedWedges, cutsAtTheCumulativeShares)
{
    const double sector = M_PI/4;
    const std::vector<double> uniform(100, 2.0);
    std::vector<double> cuts = wedgeCuts(uniform, {0.3, 0.7}, sector);
    ASSERT_EQ(cuts.size(), 3u);
    EXPECT_DOUBLE_EQ(cuts[0], 0.0);
    EXPECT_NEAR(cuts[1], 0.3*sector, 1e-12);
    EXPECT_DOUBLE_EQ(cuts[2], sector);

    std::vector<double> heap(100, 0.0);
    heap[10] = 1; heap[60] = 3;         // a quarter, then three quarters
    cuts = wedgeCuts(heap, {0.25, 0.25, 0.5}, sector);
    EXPECT_NEAR(cuts[1], 11*sector/100, 1e-12);     // end of bin 10
    EXPECT_NEAR(cuts[2], (60 + 1.0/3)*sector/100, 1e-12);

    cuts = wedgeCuts(std::vector<double>(100, 0.0), {0.5, 0.5}, sector);
    EXPECT_NEAR(cuts[1], 0.5*sector, 1e-12);        // nothing to weigh
}

// Rank 1 twice as costly per weight: the shares that equalise the busy
// times are 2/3 and 1/3; a relaxation of 0.5 goes half-way from equal
// shares, and the iteration reaches them.
TEST(BalancedWedges, sharesEqualiseTheBusyTimes)
{
    WedgeBalance settings;
    std::vector<double> shares{0.5, 0.5};
    shares = balancedShares(shares, {1.0, 2.0}, {100.0, 100.0}, settings);
    EXPECT_NEAR(shares[0], 0.5 + 0.5*(2.0/3 - 0.5), 1e-12);
    for (int k = 0; k < 40; ++k)
    {
        // busy time = cost per weight x weight, costs 1 and 2
        const double w0 = 300*shares[0], w1 = 300*shares[1];
        shares = balancedShares(shares, {w0, 2*w1}, {w0, w1}, settings);
    }
    EXPECT_NEAR(shares[0], 2.0/3, 1e-9);
    EXPECT_NEAR(shares[1], 1.0/3, 1e-9);

    // nothing measured: unchanged; a starved rank keeps its least share
    EXPECT_EQ(balancedShares({0.4, 0.6}, {0.0, 1.0}, {1.0, 1.0}, settings),
              (std::vector<double>{0.4, 0.6}));
    settings.relaxation = 1;
    shares = balancedShares({0.5, 0.5}, {1.0, 1000.0}, {1.0, 1.0}, settings);
    EXPECT_NEAR(shares[1], 0.05, 1e-12);
    EXPECT_NEAR(shares[0], 0.95, 1e-12);
}
