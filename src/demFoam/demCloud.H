/*---------------------------------------------------------------------------*\
  burdenFoam: demCloud

Description
    Writes the DEM particles into a time folder as an OpenFOAM lagrangian
    cloud (<time>/lagrangian/<cloudName>: positions, d, U, omega, sizeClass,
    material, and origId = the DEM particle id), so that paraFoam and
    foamToVTK show them with the mesh.

    A particle is written at its image in the mesh's sector (a DEM particle
    may sit up to its neighbour-list reach outside the sector between two
    list builds), its velocity and spin turned with it. Particles outside
    every cell (in a pipe above the mesh, say) are not written; their
    number is reported. Locating uses each particle's cell of the previous
    write as the search seed, so a resting bed costs one cell test per
    particle.

\*---------------------------------------------------------------------------*/

#ifndef demCloud_H
#define demCloud_H

#include "polyMesh.H"
#include "meshSearch.H"
#include "cellLocation.H"

#include "System.H"

namespace Foam
{

class demCloud
{
    const polyMesh& mesh_;
    const word cloudName_;
    meshSearch search_;
    mutable particleCellTracker cells_;

public:

    demCloud(const polyMesh& mesh, const word& cloudName);

    //- Writes the owned particles of `p` (a periodic domain's) into the
    //  mesh's current time folder; returns the number outside the mesh
    //  (not written).
    label write
    (
        const dem::ParticleStore& p,
        const dem::PeriodicBoundary& periodic
    ) const;

    const word& name() const { return cloudName_; }
};

} // End namespace Foam

#endif
