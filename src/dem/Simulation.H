// A DEM run: the System plus what feeds and drains it (inserters, sinks),
// the mass ledger, and the restart state. The OpenFOAM-side drivers (the
// DEM-only application and, later, the coupled solver) own one of these.
//
// Mass ledger: initial + inserted = present + removed by sinks, exactly,
// in count and in mass. A particle whose centre leaves the domain box other
// than through a sink is an error: the run stops naming it.
#pragma once

#include "Insertion.H"
#include "System.H"

#include <limits>
#include <string>
#include <unordered_set>
#include <vector>

namespace dem
{

class Decomposition;

// Particles whose centre is in the box while the sink is active (from
// startTime on: a sink above a poured bed trims it to its thickness) are
// removed and counted.
struct Sink
{
    std::string name;
    Vec3 lower;
    Vec3 upper;
    double startTime = 0;
    long count = 0;
    double mass = 0;

    bool contains(const Vec3& x) const
    {
        return (x.array() >= lower.array()).all()
            && (x.array() <= upper.array()).all();
    }
};

struct MassLedger
{
    long initialCount = 0;
    double initialMass = 0;
    long insertedCount = 0;
    double insertedMass = 0;
    long presentCount = 0;
    double presentMass = 0;
    long removedCount = 0;
    double removedMass = 0;

    // initial + inserted - present - removed (0 when nothing is lost).
    long countImbalance() const
    {
        return initialCount + insertedCount - presentCount - removedCount;
    }
    double massImbalance() const
    {
        return initialMass + insertedMass - presentMass - removedMass;
    }
};

// The particle positions of a state file (Simulation::writeState).
std::vector<Vec3> statePositions(const std::string& fileName);
// Its particles (id, size, material, class, position, velocity, spin), for
// output written again from a state.
ParticleStore stateParticles(const std::string& fileName);

class Simulation
{
public:
    Simulation
    (
        System system,
        std::vector<Inserter> inserters,
        std::vector<Sink> sinks,
        const Vec3& domainLower,
        const Vec3& domainUpper
    );

    // One step: insert what is due, advance, drain the sinks, check that
    // no particle left the domain.
    void step();

    System& system() { return system_; }
    const System& system() const { return system_; }

    // Runs this simulation as one rank of a decomposed DEM (Decomposition.H;
    // null: alone). Steps are then collective.
    void setDecomposition(Decomposition* d);
    Decomposition* decomposition() const { return decomposition_; }
    const std::vector<Inserter>& inserters() const { return inserters_; }
    const std::vector<Sink>& sinks() const { return sinks_; }

    // Counts the particles present now as the initial ones (after a bed is
    // read, before charging).
    void setInitialFromPresent();

    // Summed over the ranks of a decomposed run (collective).
    MassLedger ledger() const;

    // Exact restart state (hexadecimal floating point): particles in their
    // storage order with their last forces, contact springs, inserters,
    // sinks and ledger, after the tables it must be checked against (the
    // materials with their properties, the size classes, which processor's
    // part of how many) and a header naming the particle columns; the file
    // ends with the CRC-32 of everything before it. Reading refuses a file
    // whose checksum, count, ids or values do not hold, whose materials or
    // size classes the case lacks or defines otherwise (density, diameter),
    // and a merge that misses a processor's part; material and size-class
    // indices are mapped by name, so a case may list them in another order. Writing makes this instant a restart point
    // (System::checkpoint), so a run continued after writing and a run
    // restarted from the file take bit-identical paths. The file appears
    // whole (written as fileName.writing, then renamed) or not at all.
    //
    // Decomposed, each processor writes the particles it owns; reading
    // several files (the processors' states of one time) merges them.
    void writeState(const std::string& fileName);
    // Whether writeState writes the file gzip-compressed (the case's
    // writeCompression; the readers take either form).
    void setStateCompression(bool compressed) { compressState_ = compressed; }
    // The case's size classes, written into and checked against states.
    void setSizeClasses(std::vector<SizeClass> classes)
    {
        sizeClasses_ = std::move(classes);
    }
    const std::vector<SizeClass>& sizeClasses() const { return sizeClasses_; }
    void readState(const std::vector<std::string>& fileNames);

    // Reads only the particles and their contacts of state files (a bed
    // made by another run), as this run's initial particles.
    void readParticles(const std::vector<std::string>& fileNames);

    // Decomposed, after every rank has read the same whole state: each
    // keeps what it owns (Decomposition::distribute), and the sinks'
    // counts stay on rank 0.
    void distribute();

    // Sets the clock (after readParticles: the bed's time is not ours).
    void resetClock(double time) { system_.setTime(time, 0); }

private:
    System system_;
    Decomposition* decomposition_ = nullptr;
    std::vector<Inserter> inserters_;
    std::vector<Sink> sinks_;
    std::vector<SizeClass> sizeClasses_;
    bool compressState_ = false;
    Vec3 domainLower_;
    Vec3 domainUpper_;
    Label nextId_ = 0;
    long initialCount_ = 0;
    double initialMass_ = 0;
    // Time of the last drainAndCheck (none yet: every particle is checked)
    double lastCheckTime_ = -std::numeric_limits<double>::infinity();

    void drainAndCheck();
    void read(const std::vector<std::string>& fileNames, bool particlesOnly);
    // What the files of one state add up to before it is set.
    struct StateParts
    {
        std::vector<PairSpring> springs;
        std::vector<Vec3> force, torque, rollingTorque;
        std::vector<double> rollingLimit;
        double time = 0;
        long steps = 0;
        std::unordered_set<Label> ids;
        int nParts = 0;                 // of the state as written
        std::vector<char> partRead;     // by processor
        // Particles written asleep (without loads), read by a run with
        // sleeping off: their loads must be computed before the first kick.
        bool wokenUnloaded = false;
    };
    // Reads one file of a state into parts (the particles into the
    // system); the first file gives the time, inserters and ledger start.
    void readPart
    (
        const std::string& fileName,
        bool particlesOnly,
        bool first,
        StateParts& parts
    );
};

} // namespace dem
