/*---------------------------------------------------------------------------*\
  burdenFoam: parallelDem

Description
    The OpenFOAM side of a decomposed DEM run (src/dem/Decomposition.H):

    pstreamCommunicator: the DEM's collective operations over Pstream
    (MPI): the exchanges between ranks as raw non-blocking messages from
    and into the callers' buffers. It counts the wall time spent in them
    (the messages and the waiting for slower processors), for the log.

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

#include <chrono>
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

    using dem::Communicator::allToAll;

    // Raw non-blocking messages after an exchange of their sizes, straight
    // from and into the callers' buffers.
    void allToAll
    (
        const std::vector<dem::Bytes>& send,
        std::vector<dem::Bytes>& received
    ) override;

    std::vector<dem::Bytes> allGather(const dem::Bytes& mine) override;

    void sum(std::vector<double>& values) override;
    void max(std::vector<double>& values) override;

    //- Wall time spent in the collective operations so far [s]
    double seconds() const { return seconds_; }

    //- Wall time since construction less seconds(): this processor's own
    //  work [s] (BalancedWedges weighs the processors by it)
    double busySeconds() const
    {
        return std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start_
        ).count() - seconds_;
    }

private:

    double seconds_ = 0;
    const std::chrono::steady_clock::time_point start_ =
        std::chrono::steady_clock::now();

    //- Adds the wall time from its construction to its destruction
    class timed
    {
        double& total_;
        std::chrono::steady_clock::time_point start_;
    public:
        explicit timed(double& total)
        :
            total_(total),
            start_(std::chrono::steady_clock::now())
        {}
        ~timed()
        {
            total_ += std::chrono::duration<double>
            (
                std::chrono::steady_clock::now() - start_
            ).count();
        }
    };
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
