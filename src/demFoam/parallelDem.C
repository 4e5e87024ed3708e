#include "parallelDem.H"
#include "cellLocation.H"

#include "PstreamBuffers.H"
#include "PstreamCombineReduceOps.H"

namespace Foam
{

std::vector<dem::Bytes> pstreamCommunicator::allToAll
(
    const std::vector<dem::Bytes>& send
)
{
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (int r = 0; r < size(); ++r)
    {
        if (r == rank())
        {
            continue;
        }
        UOPstream os(r, buffers);
        os << label(send[r].size());
        if (!send[r].empty())
        {
            os.write(send[r].data(), std::streamsize(send[r].size()));
        }
    }
    buffers.finishedSends();
    std::vector<dem::Bytes> received(size());
    for (int r = 0; r < size(); ++r)
    {
        if (r == rank())
        {
            continue;
        }
        UIPstream is(r, buffers);
        label n = 0;
        is >> n;
        received[r].resize(n);
        if (n > 0)
        {
            is.read(received[r].data(), std::streamsize(n));
        }
    }
    return received;
}


std::vector<dem::Bytes> pstreamCommunicator::allGather(const dem::Bytes& mine)
{
    std::vector<dem::Bytes> all = allToAll
    (
        std::vector<dem::Bytes>(size(), mine)
    );
    all[rank()] = mine;
    return all;
}


void pstreamCommunicator::sum(std::vector<double>& values)
{
    List<scalar> list(label(values.size()));
    std::copy(values.begin(), values.end(), list.begin());
    Pstream::listCombineGather(list, plusEqOp<scalar>());
    Pstream::listCombineScatter(list);
    std::copy(list.begin(), list.end(), values.begin());
}


void pstreamCommunicator::max(std::vector<double>& values)
{
    List<scalar> list(label(values.size()));
    std::copy(values.begin(), values.end(), list.begin());
    Pstream::listCombineGather(list, maxEqOp<scalar>());
    Pstream::listCombineScatter(list);
    std::copy(list.begin(), list.end(), values.begin());
}


meshPartition::meshPartition(const polyMesh& mesh)
:
    mesh_(mesh),
    search_(mesh)
{}


bool meshPartition::contains(const dem::Vec3& x, dem::Label id)
{
    // A particle still within half its clearance of where it was last
    // found (or not found: then the reach is zero, only if it has not
    // moved) keeps its answer.
    const auto last = last_.find(id);
    if
    (
        last != last_.end()
     && (x - last->second.position).squaredNorm()
     <= last->second.reach*last->second.reach
    )
    {
        return last->second.inside;
    }
    const point location = toVector(x);
    const label seed = last == last_.end() ? -1 : last->second.cell;
    const label celli = findCellFrom(search_, location, seed);
    last_[id] =
    {
        x, celli >= 0 ? celli : seed, celli >= 0,
        celli >= 0 ? max(0.5*cellClearance(mesh_, celli, location), 0.0) : 0.0
    };
    return celli >= 0;
}

} // End namespace Foam
