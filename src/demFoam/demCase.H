/*---------------------------------------------------------------------------*\
  burdenFoam: demCase

Description
    The DEM of a case folder, read the OpenFOAM way: constant/demProperties
    describes materials, size classes, walls, periodicity, insertion, sinks
    and the domain; results go into the time folders (demState for exact
    restarts, particles.vtp for ParaView, and, given the case's mesh, the
    OpenFOAM cloud lagrangian/particles for paraFoam and foamToVTK) with
    particles.pvd at the case root listing the .vtp series. Used by
    burdenDemFoam (DEM only) and, with the gas, by the coupled solver: both advance it with evolveTo() between their
    own time steps.

    Bad input stops with a FatalIOError naming the file, the entry and the
    allowed range. A run started from a written time (startFrom
    latestTime) continues exactly from that time's demState.

    Parallel (-parallel, on the decomposed mesh): in a coupled run each
    processor owns the particles in its cells (parallelDem.H,
    src/dem/Decomposition.H), where the coupling maps them. A DEM-only run
    of a rotational sector owns them by default by azimuthal wedges whose
    cuts follow the measured load (src/dem/BalancedWedges.H), set by the
    optional dictionary

        decomposition
        {
            method          balancedWedges;   // or cells
            balanceInterval 20;     // list builds between moves, >= 1
            sleepingWeight  0.05;   // a resting particle's, in [0, 1]
        }

    and writes its cloud regrouped by the processors' cells. Each processor
    writes processorN/<time>/demState with the particles it owns; a run
    finds its state there, or else in the undecomposed case's <time>
    folder (a serial state continued in parallel: every processor reads it
    and keeps its own particles). A serial run with no <time>/demState of
    its own merges the processors' files (a parallel state continued in
    serial). decomposePar and reconstructPar carry the cloud
    lagrangian/particles, and the solvers the demState files, so a burden
    moves between serial and parallel runs without a converter.

\*---------------------------------------------------------------------------*/

#ifndef demCase_H
#define demCase_H

#include "Time.H"
#include "IOdictionary.H"

#include "BalancedWedges.H"
#include "Simulation.H"
#include "demCloud.H"
#include "parallelDem.H"

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

namespace Foam
{

class demCase
{
    const Time& runTime_;
    IOdictionary properties_;
    std::unique_ptr<dem::Simulation> simulation_;
    std::vector<dem::SizeClass> sizeClasses_;
    bool writeVtk_;
    std::unique_ptr<demCloud> cloud_;

    // Parallel runs only: the processors' cells, and in a DEM-only run of
    // a sector the wedges that own the particles instead
    std::unique_ptr<pstreamCommunicator> communicator_;
    std::unique_ptr<meshPartition> partition_;
    std::optional<dem::WedgeBalance> wedgeBalance_;  // method balancedWedges
    std::unique_ptr<dem::BalancedWedges> wedges_;
    std::unique_ptr<dem::Decomposition> decomposition_;

    // Log and progress
    double rayleighTime_;
    double contactTime_;
    double springLimit_;            // TimeStep.H, of the pair springPair_
    std::string springPair_;
    double restitutionLimit_;       // TimeStep.H, of restitutionPair_
    std::string restitutionPair_;
    double impactSpeed_;
    std::chrono::steady_clock::time_point wallClockStart_;
    struct ReportPoint
    {
        double wall, time;
        long steps, rebuilds;
        double communication;   // wall time in collective operations
    };
    mutable ReportPoint lastReport_;     // rates are over the last interval

    void read();
    //- demProperties decomposition (checked in serial runs too)
    void readDecomposition();
    void setTimeStep();
    void restart();
    //- The state files of the current time: this processor's, or the
    //  undecomposed case's (whole: to distribute), or in a serial run the
    //  processors' ones.
    std::vector<std::string> stateFiles(bool& whole) const;
    void updatePvd() const;
    //- Appends the loads on the walls now to
    //  postProcessing/demWallLoads/<start time>/wallLoads.csv and logs them.
    void writeWallLoads() const;
    //- How many particles still move (faster than 0.1 m/s) at the end.
    void reportStillMoving(Ostream& os) const;

public:

    //- The DEM of runTime's case; with a mesh, particles are also written
    //  as the OpenFOAM cloud `particles` at each write. Coupled: a
    //  parallel run owns the particles by the processors' cells.
    explicit demCase
    (
        const Time& runTime,
        const polyMesh* mesh = nullptr,
        bool coupled = false
    );

    //- The DEM step, chosen to divide the caller's time step exactly.
    double timeStep() const;

    //- Advances the DEM to time t (a whole number of DEM steps).
    void evolveTo(double t);

    //- Writes demState and particles (.vtp, and the cloud given a mesh)
    //  into the current time folder, and the loads on the walls.
    void write() const;

    //- One log line: simulated time, particles, steps/s, dt as % of the
    //  Rayleigh and contact times, kinetic energy, ledger, time left (the
    //  rates over the interval since the previous line).
    void report(Ostream& os) const;

    //- Runs the DEM alone (no gas) to runTime's end: written at each write
    //  time, reported at the start, then, at least every 10 s of wall time
    //  and at the end.
    void runAlone(Time& runTime);

    const dem::Simulation& simulation() const { return *simulation_; }
    dem::Simulation& simulation() { return *simulation_; }
};

//- The case's mesh (constant/polyMesh) if it has one, else null. A DEM-only
//  run needs it only to write the particles as an OpenFOAM cloud.
autoPtr<polyMesh> readMeshIfPresent(const Time& runTime);

} // End namespace Foam

#endif
