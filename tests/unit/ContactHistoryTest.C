// The contact history as a unit (ContactHistory.H): springs kept through a
// rebuild that renumbers the particles, through a restart (all, set), and
// while their contact is dormant.
#include "ContactHistory.H"

#include <gtest/gtest.h>

#include <random>

using namespace dem;

namespace
{

constexpr double density = 3500;

struct Scene
{
    PeriodicBoundary periodic = PeriodicBoundary::translational
    (
        Vec3::Zero(), Vec3(0.03, 0.03, 0.03), {{true, true, false}}
    );
    NeighbourList list{0.0005, 1e-5};
    ContactHistory history;

    // The steps of System::rebuild: save, (renumber,) build, recover.
    void rebuild(ParticleStore& p, bool sleeping)
    {
        history.save(list, p, periodic, sleeping);
        p.clearGhosts();
        build(p, sleeping);
    }

    void build(ParticleStore& p, bool sleeping)
    {
        for (std::size_t i = 0; i < p.nLocal; ++i)
        {
            periodic.wrap(p, i);
        }
        const double rMax = 0.002;
        list.setContactRange(rMax);
        list.chooseReach(p);
        periodic.makeGhosts(p, list.ghostMargins(rMax));
        ASSERT_TRUE(list.build(p, periodic, sleeping, rMax));
        for (std::size_t q = 0; q < list.pairs().size(); ++q)
        {
            history.recover(list.pairs(), q, p, periodic);
        }
        history.endBuild();
    }
};

// A chain of touching spheres along x, the last ones across the periodic
// face at x = 0.03.
ParticleStore chain(int n)
{
    ParticleStore p;
    const double r = 0.002;
    for (int k = 0; k < n; ++k)
    {
        p.addLocal(Label(10 + k), Vec3(0.03 - (n - 2)*1.9*r + k*1.9*r, 0.015, 0.01), Vec3::Zero(), Vec3::Zero(), r, density, 0, 0);
    }
    return p;
}

// Gives every listed pair a distinct spring; returns them by key.
std::vector<PairSpring> stretch(Scene& s, ParticleStore& p)
{
    ListedPairs& pairs = s.list.pairs();
    for (std::size_t q = 0; q < pairs.size(); ++q)
    {
        pairs.spring[q] = Vec3(1e-6*(q + 1), -2e-6*(q + 1), 0);
    }
    return s.history.all(&pairs, p, s.periodic);
}

void expectSameSprings
(
    const std::vector<PairSpring>& found, const std::vector<PairSpring>& expected
)
{
    ASSERT_EQ(found.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k)
    {
        EXPECT_EQ(found[k].idA, expected[k].idA);
        EXPECT_EQ(found[k].idB, expected[k].idB);
        EXPECT_EQ(found[k].relativeImage, expected[k].relativeImage);
        EXPECT_EQ(found[k].tangentialOverlap, expected[k].tangentialOverlap);
    }
}

} // namespace

TEST(ContactHistory, springsSurviveARebuildThatRenumbersAndWraps)
{
    Scene s;
    ParticleStore p = chain(5);
    s.rebuild(p, false);
    const std::vector<PairSpring> before = stretch(s, p);
    ASSERT_EQ(before.size(), 4u);

    // saved, then renumbered (reversed), the last sphere moved a little
    s.history.save(s.list, p, s.periodic, false);
    p.clearGhosts();
    p.permuteLocal({4, 3, 2, 1, 0});
    p.position[0].x() += 0.0001;
    s.build(p, false);
    EXPECT_EQ(s.list.pairs().size(), 4u);
    const std::vector<PairSpring> after = s.history.all(&s.list.pairs(), p, s.periodic);
    expectSameSprings(after, before);
}

TEST(ContactHistory, restartSpringsReturnToTheirContacts)
{
    Scene s;
    ParticleStore p = chain(4);
    s.rebuild(p, false);
    const std::vector<PairSpring> written = stretch(s, p);

    Scene restarted;
    ParticleStore q = chain(4);
    // a spring of a contact that no longer exists is dropped at the build
    std::vector<PairSpring> withStale = written;
    withStale.push_back({10, 13, ImageShift::Zero(), Vec3(1, 1, 1)});
    restarted.history.set(withStale, q, false);
    restarted.rebuild(q, false);
    const std::vector<PairSpring> read =
        restarted.history.all(&restarted.list.pairs(), q, restarted.periodic);
    expectSameSprings(read, written);
}

TEST(ContactHistory, dormantSpringWaitsUntilAPartnerWakes)
{
    Scene s;
    ParticleStore p = chain(3);
    s.rebuild(p, true);
    const std::vector<PairSpring> springs = stretch(s, p);
    ASSERT_EQ(springs.size(), 2u);

    // 10 and 11 fall asleep: their contact goes dormant at the next build
    p.asleep[0] = p.asleep[1] = 1;
    s.rebuild(p, true);
    EXPECT_EQ(s.list.pairs().size(), 1u);
    EXPECT_EQ(p.dormantContacts[0], 1);
    EXPECT_EQ(p.dormantContacts[1], 1);
    EXPECT_EQ(s.history.all(&s.list.pairs(), p, s.periodic).size(), 2u);
    const std::vector<PairSpring> ofSleeper =
        s.history.of({1, 0, 0}, p);
    ASSERT_EQ(ofSleeper.size(), 1u);
    EXPECT_EQ(ofSleeper[0].tangentialOverlap, springs[0].tangentialOverlap);

    // 10 wakes: the contact is listed again with its spring
    p.asleep[0] = 0;
    ListedPairs& pairs = s.list.pairs();
    for (std::size_t q = s.list.addWokenPairs(p, {0}); q < pairs.size(); ++q)
    {
        s.history.recover(pairs, q, p, s.periodic);
    }
    EXPECT_EQ(pairs.size(), 2u);
    EXPECT_EQ(p.dormantContacts[0], 0);
    EXPECT_EQ(p.dormantContacts[1], 0);
    EXPECT_EQ(s.history.all(&pairs, p, s.periodic)[0].tangentialOverlap, springs[0].tangentialOverlap);
}

TEST(ContactHistory, dormantContactsOfARemovedParticleEnd)
{
    Scene s;
    ParticleStore p = chain(3);
    s.rebuild(p, true);
    stretch(s, p);
    p.asleep[0] = p.asleep[1] = p.asleep[2] = 1;
    s.rebuild(p, true);
    EXPECT_EQ(p.dormantContacts[1], 2);
    s.history.save(s.list, p, s.periodic, true);
    p.clearGhosts();
    p.removeLocal(2);           // id 12
    s.history.endContactsOf({12}, p);
    EXPECT_EQ(p.dormantContacts[1], 1);
    EXPECT_EQ(s.history.all(nullptr, p, s.periodic).size(), 1u);
}
