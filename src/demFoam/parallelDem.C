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
    const point location = toVector(x);
    const auto last = lastCell_.find(id);
    if
    (
        last != lastCell_.end()
     && mesh_.pointInCell(location, last->second, search_.decompMode())
    )
    {
        return true;
    }
    const label celli = findCellFrom
    (
        search_, location, last == lastCell_.end() ? -1 : last->second
    );
    if (celli < 0)
    {
        return false;
    }
    lastCell_[id] = celli;
    return true;
}

} // End namespace Foam
