/*---------------------------------------------------------------------------*\
  burdenFoam: parallelDem

Description
    The OpenFOAM side of a decomposed DEM run (src/dem/Decomposition.H):

    pstreamCommunicator: the DEM's collective operations over Pstream
    (MPI), with non-blocking buffers for the exchanges between ranks.

    meshPartition: a rank owns the particles whose centre lies in a cell of
    its piece of the decomposed mesh, so a particle is integrated where
    its voidage and drag are mapped. A particle that has moved less than
    half its clearance in its cell since its last test (a resting or
    packed one) keeps its answer; otherwise the search starts from the cell
    where the particle was last found, walks and, failing that, searches
    the octree (cellLocation.H).

\*---------------------------------------------------------------------------*/

#ifndef parallelDem_H
#define parallelDem_H

#include "meshSearch.H"
#include "polyMesh.H"

#include "Decomposition.H"
#include "cellLocation.H"

#include <unordered_map>

namespace Foam
{

class pstreamCommunicator
:
    public dem::Communicator
{
public:

    int rank() const override { return Pstream::myProcNo(); }
    int size() const override { return Pstream::nProcs(); }

    std::vector<dem::Bytes> allToAll
    (
        const std::vector<dem::Bytes>& send
    ) override;

    std::vector<dem::Bytes> allGather(const dem::Bytes& mine) override;

    void sum(std::vector<double>& values) override;
    void max(std::vector<double>& values) override;
};


class meshPartition
:
    public dem::Partition
{
    meshSearch search_;
    // Where each particle was tested last (cellLocation.H)
    std::unordered_map<dem::Label, cellFound> last_;

public:

    explicit meshPartition(const polyMesh& mesh);

    bool contains(const dem::Vec3& x, dem::Label id) override;
};

} // End namespace Foam

#endif
