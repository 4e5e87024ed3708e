// The neighbour list as a unit (NeighbourList.H): against a brute-force
// search over every pair and periodic image, with slow and fast particles
// and with sleeping ones.
#include "NeighbourList.H"

#include <gtest/gtest.h>

#include <random>

using namespace dem;

namespace
{

constexpr double density = 3500;

// Random spheres of radius 1-2 mm in a 30 mm box periodic along x and y;
// every `fastEvery`-th moves at `fastSpeed` (0: none).
ParticleStore randomSpheres
(
    int n, double side, unsigned seed, int fastEvery, double fastSpeed
)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    ParticleStore p;
    for (int k = 0; k < n; ++k)
    {
        const Vec3 x(side*unit(random), side*unit(random), side*unit(random));
        Vec3 v = Vec3::Zero();
        if (fastEvery > 0 && k % fastEvery == 0)
        {
            v = fastSpeed*Vec3(unit(random) - 0.5, unit(random) - 0.5, -1).normalized();
        }
        p.addLocal(Label(n - k), x, v, Vec3::Zero(), 0.001 + 0.001*unit(random), density, 0, 0);
    }
    return p;
}

// Every pair (by identity) within ri + rj + ai + aj, over the images of
// the periodic box.
std::vector<ListedPair> bruteForcePairs
(
    const ParticleStore& p, const NeighbourList& list, const Vec3& box,
    const std::array<bool, 3>& periodic
)
{
    std::vector<ListedPair> expected;
    for (std::size_t a = 0; a < p.nLocal; ++a)
    for (std::size_t b = 0; b < p.nLocal; ++b)
    {
        if (a == b || p.id[a] > p.id[b])
        {
            continue;
        }
        const double reach = p.radius[a] + p.radius[b] + list.reach(a) + list.reach(b);
        for (int sx = -1; sx <= 1; ++sx)
        for (int sy = -1; sy <= 1; ++sy)
        for (int sz = -1; sz <= 1; ++sz)
        {
            const ImageShift s(sx, sy, sz);
            if ((!periodic[0] && sx) || (!periodic[1] && sy) || (!periodic[2] && sz))
            {
                continue;
            }
            const Vec3 image = p.position[b] + s.cast<double>().cwiseProduct(box);
            if ((image - p.position[a]).norm() < reach)
            {
                expected.push_back({p.id[a], p.id[b], {{sx, sy, sz}}});
            }
        }
    }
    std::sort(expected.begin(), expected.end());
    return expected;
}

struct Scene
{
    Vec3 box{0.03, 0.03, 0.03};
    std::array<bool, 3> periodicAxes{{true, true, false}};
    PeriodicBoundary periodic = PeriodicBoundary::translational
    (
        Vec3::Zero(), Vec3(0.03, 0.03, 0.03), {{true, true, false}}
    );
    double skin = 0.0005;
    double dt = 1e-5;
    NeighbourList list{skin, dt};

    // The steps of a build as System::rebuild takes them.
    void build(ParticleStore& p, bool sleeping)
    {
        p.clearGhosts();
        double rMax = 0;
        for (std::size_t i = 0; i < p.nLocal; ++i)
        {
            rMax = std::max(rMax, p.radius[i]);
        }
        list.setContactRange(rMax);
        list.chooseReach(p);
        periodic.makeGhosts(p, list.ghostMargins(rMax));
        ASSERT_TRUE(list.build(p, periodic, sleeping, rMax));
    }
};

} // namespace

TEST(NeighbourList, listsEveryPairWithinReachOnceSlowAndFast)
{
    // 600 spheres (about 20% of the box's volume), one in five at 3 m/s:
    // its reach is |v| H dt + skin/2 = 1.75 mm instead of 0.25 mm, and its
    // pairs across the periodic faces are listed from its ghosts.
    for (const double fastSpeed : {0.0, 3.0})
    {
        Scene scene;
        ParticleStore p = randomSpheres(600, 0.03, 7, 5, fastSpeed);
        scene.build(p, false);
        const std::vector<ListedPair> listed =
            scene.list.identities(p, scene.periodic);
        const std::vector<ListedPair> expected =
            bruteForcePairs(p, scene.list, scene.box, scene.periodicAxes);
        EXPECT_GT(expected.size(), 300u);
        EXPECT_EQ(listed, expected) << "fast speed " << fastSpeed;
        EXPECT_EQ(scene.list.nReaching(), fastSpeed > 0 ? 120u : 0u);
        std::size_t acrossFaces = 0;
        for (const ListedPair& pair : expected)
        {
            acrossFaces += pair.image != std::array<int, 3>{{0, 0, 0}};
        }
        EXPECT_GT(acrossFaces, 10u);
    }
}

TEST(NeighbourList, staysValidUntilAParticleHasMovedItsReach)
{
    Scene scene;
    ParticleStore p = randomSpheres(50, 0.03, 3, 0, 0);
    scene.build(p, false);
    std::vector<int> moving(p.nLocal);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        moving[i] = int(i);
    }
    const double reach = scene.list.reach(7);
    EXPECT_DOUBLE_EQ(reach, 0.5*scene.skin);
    p.position[7].x() += 0.99*reach;
    EXPECT_FALSE(scene.list.needsRebuild(p, moving));
    p.position[7].x() += 0.02*reach;
    EXPECT_TRUE(scene.list.needsRebuild(p, moving));
    // a particle not among the moving ones is not tested
    EXPECT_FALSE(scene.list.needsRebuild(p, {1, 2, 3}));
}

TEST(NeighbourList, contactsOfTwoSleepersAreDormantUntilOneWakes)
{
    // Three spheres in a row, touching: 0 and 1 asleep, 2 awake.
    ParticleStore p;
    const double r = 0.002;
    for (int k = 0; k < 3; ++k)
    {
        p.addLocal(Label(k), Vec3(0.01 + k*1.9*r, 0.015, 0.01), Vec3::Zero(), Vec3::Zero(), r, density, 0, 0);
    }
    p.asleep[0] = p.asleep[1] = 1;
    Scene scene;
    scene.build(p, true);
    std::vector<ListedPair> listed = scene.list.identities(p, scene.periodic);
    ASSERT_EQ(listed.size(), 1u);
    EXPECT_EQ(listed[0].a, 1);
    EXPECT_EQ(listed[0].b, 2);

    p.asleep[0] = 0;
    const std::size_t first = scene.list.addWokenPairs(p, {0});
    EXPECT_EQ(first, 1u);
    listed = scene.list.identities(p, scene.periodic);
    ASSERT_EQ(listed.size(), 2u);
    EXPECT_EQ(listed[0].a, 0);
    EXPECT_EQ(listed[0].b, 1);
    // waking it again adds nothing: its pair is listed
    scene.list.addWokenPairs(p, {});
    EXPECT_EQ(scene.list.pairs().size(), 2u);

    // with sleeping off the flags mean nothing: both pairs are listed
    p.asleep[0] = 1;
    scene.build(p, false);
    EXPECT_EQ(scene.list.pairs().size(), 2u);
}
