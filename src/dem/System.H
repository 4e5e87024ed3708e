// A DEM system: particles, walls, periodic boundaries and the contact law,
// advanced by velocity Verlet. System orchestrates a step over its units:
//
//   halfKick, drift      VelocityVerlet.H (with the rolling-friction limit)
//   neighbour list       NeighbourList.H (Verlet list over a cell list; its
//                        reach, rebuild test and ownership rules)
//   contact history      ContactHistory.H (springs between builds, dormant
//                        contacts, restart and migration)
//   sleeping             Sleeping.H (and the list of moving particles)
//   wall contacts        WallContacts.H (near walls, wall springs)
//   pair contacts        PairContactBlock.H (the SIMD contact kernel)
//   periodic ghosts      PeriodicBoundary.H
//   other ranks          RankExchange.H (Decomposition.H implements it)
//
// One step of length dt (doc/theory.md §2):
//   v += dt/2 (F + Fe)/m,  w += dt/2 T/I   (half kick)
//   x += dt v                               (drift)
//   rebuild the neighbour list if any particle moved its reach since the
//   last build (wrapping particles into the periodic domain and making new
//   ghosts then), else move the ghosts with their owners
//   F, T = gravity + contacts
//   v += dt/2 (F + Fe)/m,  w += dt/2 T/I   (half kick)
//   wake the sleeping particles hit, put the quiet ones to sleep
// The state written for a restart (F, T) holds no external force Fe.
//
// Near the axis of a rotational periodic sector a sphere would overlap its
// own images in the neighbouring sectors (below rho = R/sin(theta/2)), which
// no real vessel allows and which jams the sector. The system therefore
// keeps an axis core: a cylinder of radius rMax (1/sin(theta/2) - 1) about
// the axis that particles meet as they would meet another particle.
//
// Decomposed (setRankExchange, Decomposition.H), some local particles are
// halo copies of other ranks' particles: they take part in the contacts
// of the owned ones but are not integrated, put to sleep or woken here,
// and pairs of two halo copies are not listed. Rebuilds and force
// recomputations at the start of a step are then collective.
#pragma once

#include "ContactHistory.H"
#include "Material.H"
#include "NeighbourList.H"
#include "PairContactBlock.H"
#include "ParticleStore.H"
#include "PeriodicBoundary.H"
#include "Sleeping.H"
#include "WallContacts.H"
#include "WallSet.H"

#include <vector>

namespace dem
{

class RankExchange;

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

    // Runs this system as one rank of a decomposed DEM (null: alone).
    // Steps are then collective.
    void setRankExchange(RankExchange* ranks) { ranks_ = ranks; }

    void setSleep(const SleepSettings& settings)
    {
        sleeping_.setSettings(settings);
        sleeping_.listMoving(particles_);
    }
    const SleepSettings& sleep() const { return sleeping_.settings(); }
    // Wakes every sleeping particle: their contacts are evaluated again
    // from the next step on (a sink that opens under a resting bed takes
    // away load the particles below still carry in their overlaps).
    void wakeAll();
    std::size_t nAsleep() const { return sleeping_.nAsleep(particles_); }

    // The particles the last step integrated, ascending local indices: the
    // owned ones (not halo copies) awake at its start, the only ones that
    // can have moved in it.
    const std::vector<int>& movingParticles() const { return sleeping_.moving(); }

    // Steps H of the fast particles' reach (NeighbourList.H; 0: every
    // particle reaches skin/2, the plain Verlet list).
    void setReachHorizonSteps(int steps) { list_.setReachHorizonSteps(steps); }
    int reachHorizonSteps() const { return list_.reachHorizonSteps(); }
    double skin() const { return list_.skin(); }
    // The reach local particle i gets at a rebuild now (from its speed).
    double reachOf(std::size_t i) const { return list_.reachOf(particles_, i); }

    // Radius of the axis core (0 without rotational periodicity).
    double axisCoreRadius() const { return axisCoreRadius_; }

    // Diagnostics
    long nRebuilds() const { return list_.nBuilds(); }
    // Particles fast enough at the last rebuild to reach beyond skin/2.
    std::size_t nReaching() const { return list_.nReaching(); }
    std::size_t nPairs() const { return list_.pairs().size(); }
    std::size_t nContacts() const { return list_.nContacts(particles_); }
    // The pairs in the neighbour list by identity, sorted.
    std::vector<ListedPair> listedPairs() const
    {
        return list_.identities(particles_, periodic_);
    }
    // Whether the list holds every pair within reach now (after a step in
    // which a particle has moved past its reach it does not, until the
    // next step rebuilds it before any force is computed).
    bool listIsCurrent() const { return !list_.needsRebuild(particles_, sleeping_.moving()); }
    // Elastic energy stored in the normal springs, sum of 2/5 kn dn^(5/2).
    double elasticEnergy() const;
    // Gravitational potential energy -m g.x of the local particles.
    double potentialEnergy() const;
    // Total force of the particles owned here on each wall: the last
    // step's contact forces of the moving particles and, with sleeping,
    // the resting loads of the sleeping ones, whose contacts are not
    // evaluated (WallContacts::addRestingLoads).
    std::vector<Vec3> wallLoads() const;

    // Tangential springs of the particle-particle contacts, for restart
    // files (ContactHistory.H).
    std::vector<PairSpring> pairSprings() const;
    void setPairSprings(const std::vector<PairSpring>& springs);

    // For the decomposition, while the list is down for a rebuild: the
    // springs of every contact of a flagged local particle (by index), and
    // springs brought from another rank for pairs of two local particles,
    // those not known here already.
    std::vector<PairSpring> springsOf(const std::vector<char>& flagged) const
    {
        return history_.of(flagged, particles_);
    }
    void addSprings(const std::vector<PairSpring>& springs)
    {
        history_.add(springs, particles_, sleeping_.enabled());
    }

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
    RankExchange* ranks_ = nullptr;

    ParticleStore particles_;
    double time_ = 0;
    long stepCount_ = 0;

    NeighbourList list_;
    ContactHistory history_;
    Sleeping sleeping_;
    WallContacts wallContacts_;
    // Scratch of pairForces: the touching pairs of one block, and the
    // listed pairs apart in the same stretch of the list.
    PairContactBlock contactBlock_;
    std::vector<int> apart_;
    bool forcesValid_ = false;

    int axisCoreWall_ = -1;
    double axisCoreRadius_ = 0;
    void updateAxisCore(double rMax);

    // Sorting by cell costs O(N log N) per rebuild, and a rebuild may come
    // every few steps while most particles rest: it is done at most once in
    // sortIntervalSteps (and at the first rebuild after a checkpoint).
    static constexpr long sortIntervalSteps = 200;
    long nextSortStep_ = 0;

    // Over all ranks of a decomposed run.
    double maxRadius() const;
    // Saves the list's springs and drops the ghosts, before the particles
    // change.
    void dropList();
    void rebuild();
    void wrapIntoDomain();
    void listWoken(const std::vector<int>& woken);
    void computeForces();
    void pairForces();
    void wakeAndSleep();
};

} // namespace dem
