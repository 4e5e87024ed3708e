#include "parallelDem.H"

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


namespace
{

// values combined element-wise over the processors with op, on every one
template<class CombineOp>
void combine(std::vector<double>& values, const CombineOp& op)
{
    List<scalar> list(label(values.size()));
    std::copy(values.begin(), values.end(), list.begin());
    Pstream::listCombineGather(list, op);
    Pstream::listCombineScatter(list);
    std::copy(list.begin(), list.end(), values.begin());
}

} // namespace


void pstreamCommunicator::sum(std::vector<double>& values)
{
    combine(values, plusEqOp<scalar>());
}


void pstreamCommunicator::max(std::vector<double>& values)
{
    combine(values, maxEqOp<scalar>());
}


meshPartition::meshPartition(const polyMesh& mesh)
:
    search_(mesh)
{}


bool meshPartition::contains(const dem::Vec3& x, dem::Label id)
{
    // A particle still within half its clearance of where it was found
    // (or, outside this piece, where it has not moved) keeps its answer.
    const auto last = last_.find(id);
    if (last != last_.end() && last->second.holds(x))
    {
        return last->second.cell >= 0;
    }
    const cellFound found =
        locate(search_, x, last == last_.end() ? -1 : last->second.cell);
    last_[id] = found;
    return found.cell >= 0;
}

} // End namespace Foam
