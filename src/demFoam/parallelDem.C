#include "parallelDem.H"

#include "PstreamCombineReduceOps.H"

namespace Foam
{

void pstreamCommunicator::allToAll
(
    const std::vector<dem::Bytes>& send,
    std::vector<dem::Bytes>& received
)
{
    const timed clock(seconds_);
    labelList sendSizes(size(), Zero);
    for (int r = 0; r < size(); ++r)
    {
        if (r != rank())
        {
            sendSizes[r] = label(send[r].size());
        }
    }
    labelList receiveSizes(size(), Zero);
    UPstream::allToAll(sendSizes, receiveSizes);

    received.resize(size());
    received[rank()].clear();
    const label firstRequest = UPstream::nRequests();
    for (int r = 0; r < size(); ++r)
    {
        if (r == rank())
        {
            continue;
        }
        received[r].resize(receiveSizes[r]);
        if (receiveSizes[r] > 0)
        {
            UIPstream::read
            (
                UPstream::commsTypes::nonBlocking, r,
                received[r].data(), std::streamsize(receiveSizes[r])
            );
        }
    }
    for (int r = 0; r < size(); ++r)
    {
        if (r != rank() && sendSizes[r] > 0)
        {
            UOPstream::write
            (
                UPstream::commsTypes::nonBlocking, r,
                send[r].data(), std::streamsize(sendSizes[r])
            );
        }
    }
    UPstream::waitRequests(firstRequest);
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


// One or two values (the flags every step exchanges) go in one MPI
// all-reduce, a single round of messages; longer lists up the processor
// tree and back.
void pstreamCommunicator::sum(std::vector<double>& values)
{
    const timed clock(seconds_);
    if (values.size() == 1)
    {
        reduce(values[0], sumOp<scalar>());
    }
    else if (values.size() == 2)
    {
        vector2D both(values[0], values[1]);
        reduce(both, sumOp<vector2D>());
        values = {both.x(), both.y()};
    }
    else
    {
        combine(values, plusEqOp<scalar>());
    }
}


void pstreamCommunicator::max(std::vector<double>& values)
{
    const timed clock(seconds_);
    if (values.size() == 1)
    {
        // the largest is minus the smallest of the negated values
        scalar negated = -values[0];
        reduce(negated, minOp<scalar>());
        values[0] = -negated;
    }
    else
    {
        combine(values, maxEqOp<scalar>());
    }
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
