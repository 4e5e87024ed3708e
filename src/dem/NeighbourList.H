// The neighbour list of a DEM system (doc/theory.md §2, §7): a Verlet list
// of the pairs whose gap is below the sum of the two particles' reaches
// a_i + a_j, found with a cell list.
//
// It holds each physical pair once: pairs of two local particles from the
// smaller index (or from the awake side), pairs with a periodic ghost from
// the side of the smaller id (a particle's own images once per pair of
// opposite transforms), pairs with a fast particle from the side of the
// larger reach. Each listed pair carries its tangential spring from step to
// step (ContactHistory.H keeps the springs between builds).
//
// The list stays valid until a particle has moved its reach since the
// build: two particles not listed cannot touch before then (their gap
// exceeds the sum of their moves). The reach is skin/2 (pairs closer than
// ri + rj + skin are listed), except for a particle faster than skin/(2 H),
// H = reachHorizonSteps dt (50 unless set): it reaches |v| H + skin/2, at
// most one cell of the cell list, and searches as many cells as that needs.
// A falling stream, or a particle thrown off the bed, then forces a rebuild
// about every reachHorizonSteps steps rather than every skin/(2 |v| dt)
// steps, at the price of a few more listed pairs for the few fast particles.
// The periodic ghosts of a particle are needed within 2 rMax + 2 a_i of a
// periodic face (ghostMargins), so a fast particle crossing the face meets
// the particles beyond it through its ghost.
//
// With sleeping (Sleeping.H), a contact between two particles asleep at the
// build is dormant: not listed, so a resting bed costs nothing here. When a
// particle wakes, addWokenPairs lists its dormant contacts from the cells of
// the build, where every sleeping particle still is.
//
// Decomposed (Decomposition.H), pairs of two halo copies (or their ghosts)
// are not listed: no rank needs them here.
#pragma once

#include "CellGrid.H"
#include "ParticleStore.H"
#include "PeriodicBoundary.H"

#include <algorithm>
#include <array>
#include <tuple>
#include <vector>

namespace dem
{

// The listed pairs: pair q joins i[q] (a local particle) and j[q] (local or
// ghost). reaction[q] is 0 only for a particle touching its own image
// across the axis of a half-turn, whose reaction is the same contact seen
// again; spring[q] is the tangential overlap of i relative to j.
struct ListedPairs
{
    std::vector<int> i;
    std::vector<int> j;
    std::vector<char> reaction;
    std::vector<Vec3> spring;

    std::size_t size() const { return i.size(); }

    // Appends the pair (a, b) with no spring yet.
    void append(int a, int b, char reacts)
    {
        i.push_back(a);
        j.push_back(b);
        reaction.push_back(reacts);
        spring.push_back(Vec3::Zero());
    }

    void clear()
    {
        i.clear();
        j.clear();
        reaction.clear();
        spring.clear();
    }
};

// A listed pair by identity: ids (smaller first) and the periodic image of
// the second relative to the first (zero for two local particles).
struct ListedPair
{
    Label a, b;
    std::array<int, 3> image;
    bool operator<(const ListedPair& o) const
    {
        return std::tie(a, b, image) < std::tie(o.a, o.b, o.image);
    }
    bool operator==(const ListedPair& o) const
    {
        return a == o.a && b == o.b && image == o.image;
    }
};

class NeighbourList
{
public:
    NeighbourList(double skin, double timeStep)
    :
        skin_(skin),
        timeStep_(timeStep)
    {}

    // Settings
    double skin() const { return skin_; }
    void setReachHorizonSteps(int steps) { reachHorizonSteps_ = steps; }
    int reachHorizonSteps() const { return reachHorizonSteps_; }

    // Steps of a build, in this order (System::rebuild):
    // the largest contact range 2 rMax + skin, also the cell size;
    void setContactRange(double rMax) { contactRange_ = 2*rMax + skin_; }
    double contactRange() const { return contactRange_; }
    // each local particle's reach from its speed now;
    void chooseReach(const ParticleStore& p);
    // the margins within which each needs periodic ghosts, 2 rMax + 2 a_i;
    std::vector<double> ghostMargins(double rMax) const;
    // the pairs (with no springs: ContactHistory::recover gives them);
    // false, and no list, if a position is not finite.
    bool build(const ParticleStore& p, const PeriodicBoundary& periodic, bool sleeping, double rMax);

    // The reach local particle i would get at a build now, and the one it
    // got at the last build.
    double reachOf(const ParticleStore& p, std::size_t i) const;
    double reach(std::size_t i) const { return reach_[i]; }
    // Particles fast enough at the last build to reach beyond skin/2.
    std::size_t nReaching() const { return nReaching_; }
    bool asleepAtBuild(std::size_t i) const { return asleepAtBuild_[i]; }

    // Whether one of the moving particles has gone past its reach since
    // the build (or the list was emptied): the list must be rebuilt.
    bool needsRebuild(const ParticleStore& p, const std::vector<int>& moving) const;
    bool valid() const { return valid_; }
    // Empties the list (its springs saved first, ContactHistory::save).
    void invalidate()
    {
        pairs_.clear();
        valid_ = false;
    }
    long nBuilds() const { return nBuilds_; }

    // Lists the dormant contacts of the particles just woken (local
    // indices), each once; returns the index of the first new pair.
    std::size_t addWokenPairs(const ParticleStore& p, const std::vector<int>& woken);

    ListedPairs& pairs() { return pairs_; }
    const ListedPairs& pairs() const { return pairs_; }
    // Listed pairs that touch now.
    std::size_t nContacts(const ParticleStore& p) const;
    // The listed pairs by identity, sorted. A pair near the axis of a
    // sector may be listed with two images.
    std::vector<ListedPair> identities(const ParticleStore& p, const PeriodicBoundary& periodic) const;

private:
    double skin_;
    double timeStep_;
    int reachHorizonSteps_ = 50;
    double contactRange_ = 0;

    ListedPairs pairs_;
    bool valid_ = false;
    long nBuilds_ = 0;

    // Local particles, at the last build
    std::vector<double> reach_;
    std::vector<double> allowedMove2_;      // reach_ squared
    std::vector<Vec3> positionAtBuild_;
    std::vector<char> asleepAtBuild_;       // its contacts dormant
    std::size_t nReaching_ = 0;
    std::vector<char> wokenNow_;            // scratch of addWokenPairs

    // The cell list of the last build, over locals and ghosts.
    CellGrid grid_;
    std::vector<int> cellStart_;            // per cell, into cellMembers_
    std::vector<int> cellMembers_;          // particle indices, cell by cell

    void fillCells(const ParticleStore& p);
    // The three searches of a build (NeighbourList.C says which pairs each
    // lists).
    void listBaseReachPairs(const ParticleStore& p, const PeriodicBoundary& periodic, bool sleeping);
    void listReachingPairs(const ParticleStore& p, double rMax);
    void listReachingGhostPairs(const ParticleStore& p, const PeriodicBoundary& periodic, double rMax);

    // A ghost reaches as far as its owner (it moves with it).
    double reachOfAny(const ParticleStore& p, int j) const
    {
        return reach_[p.ownerOf(j)];
    }
    bool reaching(const ParticleStore& p, int j) const
    {
        return reachOfAny(p, j) > 0.5*skin_;
    }

    // Calls visit(j) for every particle and ghost j that the last build put
    // in the cells within `shells` cells of x's cell (1: the 27 around it).
    template<class Visit>
    void forEachListedNear(const Vec3& x, int shells, Visit visit) const
    {
        const CellGrid& g = grid_;
        int cx, cy, cz;
        g.index(x, cx, cy, cz);
        for (int dz = std::max(cz - shells, 0); dz <= std::min(cz + shells, g.nz - 1); ++dz)
        for (int dy = std::max(cy - shells, 0); dy <= std::min(cy + shells, g.ny - 1); ++dy)
        for (int dx = std::max(cx - shells, 0); dx <= std::min(cx + shells, g.nx - 1); ++dx)
        {
            const std::size_t c = (std::size_t(dz)*g.ny + dy)*g.nx + dx;
            for (int s = cellStart_[c]; s < cellStart_[c + 1]; ++s)
            {
                visit(cellMembers_[s]);
            }
        }
    }
};

// Whether pair (i, j) joins two halo copies (or their ghosts), which no
// rank needs listed here.
inline bool haloPair(const ParticleStore& p, int i, int j)
{
    return p.isHalo(p.ownerOf(i)) && p.isHalo(p.ownerOf(j));
}

// Bounding box of the first n points; false if a point is not finite.
bool boundingBox(const std::vector<Vec3>& x, std::size_t n, Vec3& lower, Vec3& upper);

// Puts the local particles near each other in space near each other in
// memory (cells of size `cell`, z-major), so the contact loop reads
// neighbours from the cache.
void sortByCell(ParticleStore& p, double cell);

} // namespace dem
