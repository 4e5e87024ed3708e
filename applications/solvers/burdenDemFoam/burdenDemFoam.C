/*---------------------------------------------------------------------------*\
  burdenFoam: burdenDemFoam

Description
    DEM-only run of a case folder (the charging stage, bed generation, DEM
    verification cases): no gas solve and no voidage mapping.

    constant/demProperties describes the particles, walls, periodicity,
    insertion and sinks (see src/demFoam/demCase.H); system/controlDict
    gives startTime/endTime, writeInterval and deltaT, the interval at
    which the DEM reports (the DEM step divides it exactly). Each written
    time holds demState (exact restart) and particles.vtp; particles.pvd at
    the case root opens the series in ParaView. With a mesh in
    constant/polyMesh, each written time also holds the particles as the
    OpenFOAM cloud lagrangian/particles (paraFoam, foamToVTK). startFrom
    latestTime continues a stopped run from its last written time.

    Parallel: mpirun -np N burdenDemFoam -parallel on the decomposed case
    (decomposePar; burdenDecompose balances it on the particles). Each
    processor writes processorN/<time>/demState; burdenDemFoam -reconstruct
    then writes the processors' latest time as one <time>/demState (with
    particles.vtp and the cloud), for a serial continuation, burdenAnalysis
    or the next stage (reconstructPar carries the cloud and the fields).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"

#include "caseGuards.H"
#include "demCase.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "DEM-only run of a burdenFoam case (constant/demProperties)"
    );
    argList::addBoolOption
    (
        "reconstruct",
        "write the processors' DEM state of their latest time as one"
        " <time>/demState (with particles.vtp and the cloud), and stop"
    );
    #include "setRootCase.H"
    caseGuards::beforeTime(args);
    #include "createTime.H"

    if (args.found("reconstruct"))
    {
        const instantList times =
            TimePaths::findTimes(runTime.path()/"processor0");
        if (Pstream::parRun() || times.empty())
        {
            FatalErrorInFunction
                << "-reconstruct runs in serial on a case with processor*"
                << " time folders; " << runTime.path()/"processor0"
                << " has none" << exit(FatalError);
        }
        runTime.setTime(times.last(), times.size() - 1);
        const autoPtr<polyMesh> mesh = readMeshIfPresent(runTime);
        const demCase dem(runTime, mesh.get());    // merges the processors'
        dem.write();
        Info<< "DEM state of time " << runTime.timeName()
            << " written to " << runTime.timePath()/"demState" << nl;
    }
    else
    {
        const autoPtr<polyMesh> mesh = readMeshIfPresent(runTime);
        demCase dem(runTime, mesh.get());
        dem.runAlone(runTime);
    }

    Info<< "End" << nl << endl;
    return 0;
}
