/*---------------------------------------------------------------------------*\
  burdenFoam: caseGuards

Description
    Checks the solvers make before OpenFOAM reads the time and the mesh,
    where a bad case would otherwise end in a floating-point trap or a hang:

    - system/controlDict: deltaT, writeInterval, startTime and endTime
      finite numbers (deltaT and writeInterval > 0), read with the
      floating-point trap off so that a 0 or an #eval{ } gone wrong is named
      instead of ending in OpenFOAM's stack trace;
    - parallel: every processor's folder and mesh (processorN/constant/
      polyMesh) is there, checked collectively before the mesh is read (a
      missing one would leave the other ranks waiting for it forever);
    - interrupted writes: a time folder holding demState.writing but no
      demState was left by a run stopped while writing it; it is removed,
      on every processor if it is so on any, and the log says so, so the
      run continues from the last complete time.

\*---------------------------------------------------------------------------*/

#ifndef caseGuards_H
#define caseGuards_H

#include "argList.H"

namespace Foam
{
namespace caseGuards
{

//- The checks above; call after setRootCase, before createTime.
void beforeTime(const argList& args);

} // End namespace caseGuards
} // End namespace Foam

#endif
