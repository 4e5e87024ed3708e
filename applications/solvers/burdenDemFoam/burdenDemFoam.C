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

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"

#include "demCase.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "DEM-only run of a burdenFoam case (constant/demProperties)"
    );
    #include "setRootCase.H"
    #include "createTime.H"

    const autoPtr<polyMesh> mesh = readMeshIfPresent(runTime);
    demCase dem(runTime, mesh.get());
    dem.runAlone(runTime);

    Info<< "End" << nl << endl;
    return 0;
}
