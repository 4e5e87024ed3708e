// A DEM system: particles, walls, periodic boundaries and the contact law,
// advanced by velocity Verlet (doc/theory.md §2).
//
// One step of length dt:
//   v += dt/2 (F + Fe)/m,  w += dt/2 T/I   (half kick)
//   x += dt v                               (drift)
//   rebuild the neighbour list if any particle moved more than skin/2 since
//   the last build (wrapping particles into the periodic domain and making
//   new ghosts then), else move the ghosts with their owners
//   F, T = gravity + contacts               (doc/theory.md §2 contact law)
//   v += dt/2 (F + Fe)/m,  w += dt/2 T/I   (half kick)
// with Fe the external force (ParticleStore::externalForce, the gas in
// coupled runs) as it is at the kick, so a force set between two steps
// acts, constant, over the whole of the next one (both its half kicks),
// and the state written for a restart (F, T) holds no external force.
//
// Sleeping (off by default; doc/theory.md §7, "skip what a scene does not need"): a
// particle that has touched something and moved slower than `speed` (its
// centre and its surface spin) for `steps` steps in a row falls asleep: it
// is no longer integrated nor loaded (its load is zero, as its state file
// shows; nor are its periodic ghosts moved or folded, so a resting
// particle costs no work in a step), and contacts between two sleeping particles are
// dormant: not listed nor evaluated, their springs kept by the particles'
// ids, so a resting bed costs nothing in the neighbour search either. A
// contact of a sleeping particle with an awake one whose contact point moves
// faster than `wakeSpeed` wakes it at the end of the step; it restarts from
// rest, and its dormant contacts (with their springs) join the list: found
// in the cells of the last build, where every sleeping particle still is,
// or by a rebuild at the next step if it lies near a periodic face.
//
// Rolling friction acts per particle after the other torques in each half
// kick: if the sum of its contacts' limits mu_r |Fn| Rr can stop the spin
// within the half step, the spin is set to zero (static rolling friction,
// with a torque below the limit); otherwise the sum of the contacts'
// directional torques Tr acts, bringing the spin component along -Tr to
// zero at most, never past it. So the torque never exceeds its limit, never
// reverses the rolling, and a resting heap comes to rest instead of
// jittering (doc/theory.md §2).
//
// The neighbour list is a Verlet list of pairs whose gap is below the sum
// of the two particles' reaches a_i + a_j, found with a cell list; it holds
// each physical pair once (pairs with ghosts from the side of the smaller
// particle id) and carries the tangential spring of every contact, also
// when a contact moves across a periodic boundary. The list is rebuilt when
// a particle has moved its reach since the last build, so two particles
// not listed cannot touch before then (their gap exceeds the sum of their
// moves). The reach is skin/2 (pairs closer than ri + rj + skin are
// listed), except for a particle faster than skin/(2 H), H =
// reachHorizonSteps dt (50 unless set): it reaches |v| H + skin/2, at most one cell, and
// searches as many cells as that needs. A falling stream, or a particle
// thrown off the bed, then forces a rebuild about every reachHorizonSteps
// steps rather than every skin/(2 |v| dt) steps (doc/theory.md §7), at the price of
// a few more listed pairs for the few fast particles. Their ghosts are made
// within 2 rMax + 2 ai of a periodic face, so a fast particle crossing the
// face meets the particles beyond it through its ghost.
//
// Near the axis of a rotational periodic sector a sphere would overlap its
// own images in the neighbouring sectors (below rho = R/sin(theta/2)), which
// no real vessel allows and which jams the sector. The system therefore
// keeps an axis core: a cylinder of radius rMax (1/sin(theta/2) - 1) about
// the axis that particles meet as they would meet another particle.
//
// Decomposed (setDecomposition, Decomposition.H), some local particles are
// halo copies of other ranks' particles: they take part in the contacts
// of the owned ones but are not integrated, put to sleep or woken here,
// and pairs of two halo copies are not listed. Rebuilds and force
// recomputations at the start of a step are then collective.
#pragma once

#include "CellGrid.H"
#include "Material.H"
#include "ParticleStore.H"
#include "PairContactBlock.H"
#include "PeriodicBoundary.H"
#include "SpringTable.H"
#include "WallSet.H"

#include <array>
#include <tuple>
#include <vector>

namespace dem
{

class Decomposition;

struct SleepSettings
{
    bool enabled = false;
    double speed = 1e-4;        // m/s
    int steps = 2000;
    double wakeSpeed = 1e-3;    // m/s
};

class System
{
public:
    System
    (
        MaterialTable materials,
        WallSet walls,
        PeriodicBoundary periodic,
        const Vec3& gravity,
        double timeStep,
        double skin
    );

    // Adds a particle; its id must be new. Takes effect at once (the
    // neighbour list is rebuilt before the next force evaluation).
    void addParticle
    (
        Label id,
        const Vec3& x,
        const Vec3& v,
        const Vec3& omega,
        double radius,
        int material,
        int sizeClass
    );

    // Removes the local particles whose indices are listed. With
    // keepLoads they are no loss to the others (halo copies, or particles
    // another rank of a decomposed run owns and integrates): the loads of
    // the rest stay valid, as they would in a serial run.
    void removeParticles(std::vector<std::size_t> indices, bool keepLoads = false);

    // One velocity-Verlet step.
    void step();

    void advance(long nSteps)
    {
        for (long n = 0; n < nSteps; ++n)
        {
            step();
        }
    }

    // State
    const ParticleStore& particles() const { return particles_; }
    ParticleStore& particles() { return particles_; }
    const MaterialTable& materials() const { return materials_; }
    const WallSet& walls() const { return walls_; }
    const PeriodicBoundary& periodic() const { return periodic_; }
    double time() const { return time_; }
    long stepCount() const { return stepCount_; }
    double timeStep() const { return timeStep_; }
    const Vec3& gravity() const { return gravity_; }
    void setTime(double t, long steps) { time_ = t; stepCount_ = steps; }

    // Runs this system as one rank of a decomposed DEM (Decomposition.H;
    // null: alone). Steps are then collective.
    void setDecomposition(Decomposition* d) { decomposition_ = d; }
    Decomposition* decomposition() const { return decomposition_; }

    void setSleep(const SleepSettings& settings)
    {
        sleep_ = settings;
        listMoving();
    }
    const SleepSettings& sleep() const { return sleep_; }
    std::size_t nAsleep() const;

    // The particles the last step integrated, ascending local indices: the
    // owned ones (not halo copies) awake at its start, the only ones that
    // can have moved in it.
    const std::vector<int>& movingParticles() const { return moving_; }

    // Steps H of the fast particles' reach (see the neighbour list above;
    // 0: every particle reaches skin/2, the plain Verlet list).
    void setReachHorizonSteps(int steps) { reachHorizonSteps_ = steps; }
    int reachHorizonSteps() const { return reachHorizonSteps_; }
    double skin() const { return skin_; }
    // The reach local particle i gets at a rebuild now (from its speed).
    double reachOf(std::size_t i) const;

    // Radius of the axis core (0 without rotational periodicity).
    double axisCoreRadius() const { return axisCoreRadius_; }

    // Diagnostics
    long nRebuilds() const { return nRebuilds_; }
    // Particles fast enough at the last rebuild to reach beyond skin/2.
    std::size_t nReaching() const { return nReaching_; }
    std::size_t nPairs() const { return pairI_.size(); }
    std::size_t nContacts() const;
    // The pairs in the neighbour list: ids (smaller first) and the
    // periodic image of the second relative to the first (zero for a pair
    // of two local particles), sorted. A pair near the axis of a sector may
    // be listed with two images.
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
    std::vector<ListedPair> listedPairs() const;
    // Whether the list holds every pair within reach now (after a step in
    // which a particle has moved past its reach it does not, until the
    // next step rebuilds it before any force is computed).
    bool listIsCurrent() const { return !needsRebuild(); }
    // Elastic energy stored in the normal springs, sum of 2/5 kn dn^(5/2).
    double elasticEnergy() const;
    // Gravitational potential energy -m g.x of the local particles.
    double potentialEnergy() const;
    // Total force of the particles on each wall in the last step.
    const std::vector<Vec3>& wallForces() const { return wallForce_; }

    // Tangential springs of the particle-particle contacts, keyed by the
    // two ids and their relative periodic image, for restart files.
    struct PairSpring
    {
        Label idA;              // the smaller id
        Label idB;
        ImageShift relativeImage;
        Vec3 tangentialOverlap; // of A relative to B, in A's unwrapped frame
    };
    std::vector<PairSpring> pairSprings() const;
    void setPairSprings(const std::vector<PairSpring>& springs);

    // For the decomposition, while the list is down for a rebuild: the
    // springs of every contact of a flagged local particle (by index), and
    // springs brought from another rank for pairs of two local particles,
    // those not known here already.
    std::vector<PairSpring> springsOf(const std::vector<char>& flagged) const;
    void addSprings(const std::vector<PairSpring>& springs);

    // Makes this instant a restart point: the springs go into the keyed
    // store and the next step starts from a fresh neighbour list, exactly
    // as a run restarted from what is written now does. With the forces of
    // the last step written too (setLoads on reading), N steps + restart +
    // N steps then equals 2N steps bit for bit.
    void checkpoint();
    // The loads (of a state just read) are recomputed before the next kick.
    void invalidateLoads() { forcesValid_ = false; }

    // Forces and torques of the local particles from a restart file.
    void setLoads
    (
        const std::vector<Vec3>& force,
        const std::vector<Vec3>& torque,
        const std::vector<Vec3>& rollingTorque,
        const std::vector<double>& rollingLimit
    );

private:
    MaterialTable materials_;
    WallSet walls_;
    PeriodicBoundary periodic_;
    Vec3 gravity_;
    double timeStep_;
    double skin_;
    Decomposition* decomposition_ = nullptr;

    ParticleStore particles_;
    double time_ = 0;
    long stepCount_ = 0;

    // Verlet list: pair p joins pairI_[p] (local) and pairJ_[p] (local or
    // ghost); pairReaction_[p] is 0 only for a particle touching its own
    // image across the axis of a half-turn, whose reaction is the same
    // contact seen again.
    std::vector<int> pairI_;
    std::vector<int> pairJ_;
    std::vector<char> pairReaction_;
    std::vector<Vec3> pairSpring_;
    // Scratch of pairForces: the touching pairs of one block, and the
    // listed pairs apart in the same stretch of the list.
    PairContactBlock contactBlock_;
    std::vector<int> apart_;

    // Walls each local particle may touch before the next rebuild:
    // nearWall_[nearWallBegin_[i] .. nearWallEnd_[i]), unsearched for a
    // particle asleep at the build until it moves.
    static constexpr int unsearched = -1;
    std::vector<int> nearWallBegin_;
    std::vector<int> nearWallEnd_;
    std::vector<int> nearWall_;
    void findNearWalls(std::size_t i);

    int axisCoreWall_ = -1;
    double axisCoreRadius_ = 0;

    std::vector<Vec3> positionAtBuild_;
    // The largest contact range at the last build, 2 rMax + skin: the
    // cell size of the cell list and the margin of the periodic ghosts.
    double contactRange_ = 0;

    // Local: how far each particle may move before the list is rebuilt.
    int reachHorizonSteps_ = 50;
    std::vector<double> reach_;
    std::size_t nReaching_ = 0;
    std::vector<double> allowedMove2_;  // reach_ squared
    std::vector<double> ghostMargin_;   // 2 rMax + 2 reach_
    bool listValid_ = false;
    bool forcesValid_ = false;
    long nRebuilds_ = 0;

    // Springs saved at a rebuild for the new list, in rows (one per local
    // particle A of a pair, ParticleStore::springRow), and springs read
    // from a restart file, keyed by PairSpring's ids and image, until the
    // next build.
    struct SavedSpring
    {
        SpringKey key;
        Vec3 spring;
    };
    std::vector<int> savedRowStart_;
    std::vector<SavedSpring> savedSprings_;
    SpringTable restartSprings_;
    // Springs of contacts between two sleeping particles, which are not
    // listed (their forces are not evaluated) until one of them wakes.
    SpringTable dormantSprings_;

    // The cell list of the last build (over locals and ghosts).
    CellGrid grid_;
    std::vector<int> cellStart_;        // per cell, into cellMembers_
    std::vector<int> cellMembers_;      // particle indices, cell by cell
    std::vector<char> asleepAtBuild_;   // local: its contacts dormant
    std::vector<char> wokenNow_;        // local, scratch of listWoken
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

    // Appends the pair (i, j) to the neighbour list with no spring yet.
    void listPair(int i, int j, char reaction)
    {
        pairI_.push_back(i);
        pairJ_.push_back(j);
        pairReaction_.push_back(reaction);
        pairSpring_.push_back(Vec3::Zero());
    }

    // By the owner's flag for a ghost: a ghost's copy dates from the last
    // build.
    bool bothAsleep(int i, int j) const
    {
        return sleep_.enabled && particles_.asleep[i]
            && particles_.asleep[ownerIndex(j)];
    }

    std::vector<Vec3> wallForce_;
    std::vector<WallTouch> touchBuffer_;

    SleepSettings sleep_;
    // movingParticles(): kept from step to step, the loops of a step (the
    // kicks, the drift, the rebuild and sleep tests, the wall contacts, the
    // drain) run over it rather than over a resting bed. Those that fell asleep at the
    // end of a step leave it, and those woken then join, at the start of
    // the next; listed anew from the flags after a rebuild (which
    // renumbers the particles).
    std::vector<int> moving_;
    std::vector<int> halo_;             // the halo copies, listed with moving_
    std::vector<int> wokenLastStep_;    // local indices, ascending
    bool someFellAsleep_ = false;
    void listMoving();
    void updateMoving();
    std::vector<char> touching_;        // local: had a contact this step
    std::vector<int> wakeRequests_;     // local indices

    // Over all ranks of a decomposed run.
    double maxRadius() const;
    // Whether pair (i, j) joins two halo copies (or their ghosts), which no
    // rank needs listed here.
    bool haloPair(int i, int j) const
    {
        return particles_.isHalo(ownerIndex(i))
            && particles_.isHalo(ownerIndex(j));
    }
    void updateAxisCore(double rMax);
    int wallMaterial(int wall, int particleMaterial) const
    {
        const int m = walls_.material(wall);
        return m == WallSet::likeParticle ? particleMaterial : m;
    }
    bool needsRebuild() const;
    void rebuild();
    // Sorting by cell costs O(N log N) per rebuild, and a rebuild may come
    // every few steps while most particles rest: it is done at most once in
    // sortIntervalSteps (and at the first rebuild after a checkpoint).
    static constexpr long sortIntervalSteps = 200;
    long nextSortStep_ = 0;
    void sortByCell();
    void chooseReach();
    void saveSprings();
    void buildPairs(double rMax);
    void buildNearWalls();
    void listWoken(const std::vector<int>& woken);
    void computeForces();
    void pairForces();
    void wallContactForces();
    void kick(double halfStep);
    void wakeAndSleep();
    void noteContact(int i, int j, double contactSpeed2);

    // Key of pair p and whether its pairI_ particle is the key's A side.
    SpringKey springKey(int i, int j, bool& iIsA) const;

    // The spring of list entry q as stored under its key: of A relative to
    // B, in A's unwrapped frame.
    Vec3 keyedSpring(std::size_t q, SpringKey& key, int& a) const;
    // Gives list entry q its spring from before the rebuild, if any.
    void recoverSpring(std::size_t q);
    IdIndex localIndexOfId() const;
    int ownerIndex(int j) const
    {
        return particles_.isGhost(j)
          ? particles_.ghostOwner[j - particles_.nLocal] : j;
    }
};

} // namespace dem
