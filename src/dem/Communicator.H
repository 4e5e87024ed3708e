// The ranks of a decomposed DEM run and the few collective operations the
// decomposition needs (Decomposition.H). The OpenFOAM side implements them
// over Pstream (MPI); the unit tests over threads. Every call is
// collective: all ranks make it, in the same order.
#pragma once

#include "Types.H"

#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace dem
{

using Bytes = std::vector<char>;

// Appends plain values (numbers, fixed-size Eigen vectors, structs of
// them) to a byte buffer, byte for byte.
class ByteWriter
{
public:
    explicit ByteWriter(Bytes& out) : out_(out) {}

    template<class T>
    void put(const T& value)
    {
        static_assert(std::is_standard_layout<T>::value, "plain data only");
        const std::size_t at = out_.size();
        out_.resize(at + sizeof(T));
        std::memcpy(out_.data() + at, &value, sizeof(T));
    }

private:
    Bytes& out_;
};

// Writes plain values, as ByteWriter does, into a buffer already sized for
// all of them (for a message written every step: no growth, no zeroing).
class SizedByteWriter
{
public:
    explicit SizedByteWriter(char* at) : at_(at) {}

    template<class T>
    void put(const T& value)
    {
        static_assert(std::is_standard_layout<T>::value, "plain data only");
        std::memcpy(at_, &value, sizeof(T));
        at_ += sizeof(T);
    }

private:
    char* at_;
};

// Reads back what a ByteWriter wrote, in the same order.
class ByteReader
{
public:
    explicit ByteReader(const Bytes& in) : in_(in) {}

    template<class T>
    T get()
    {
        static_assert(std::is_standard_layout<T>::value, "plain data only");
        if (at_ + sizeof(T) > in_.size())
        {
            throw std::runtime_error("DEM: truncated message between ranks");
        }
        T value{};
        std::memcpy(&value, in_.data() + at_, sizeof(T));
        at_ += sizeof(T);
        return value;
    }

    bool done() const { return at_ == in_.size(); }

private:
    const Bytes& in_;
    std::size_t at_ = 0;
};

class Communicator
{
public:
    virtual ~Communicator() = default;

    virtual int rank() const = 0;
    virtual int size() const = 0;

    // Sends send[r] to rank r (send[rank()] is ignored); received[r] is
    // then what rank r sent to this one (empty for this rank). Reusing
    // `received` keeps its buffers: the halo update of every step then
    // allocates nothing.
    virtual void allToAll
    (
        const std::vector<Bytes>& send,
        std::vector<Bytes>& received
    ) = 0;

    std::vector<Bytes> allToAll(const std::vector<Bytes>& send)
    {
        std::vector<Bytes> received;
        allToAll(send, received);
        return received;
    }

    // Every rank's bytes, by rank.
    virtual std::vector<Bytes> allGather(const Bytes& mine) = 0;

    // Element-wise sum or maximum over the ranks, in place.
    virtual void sum(std::vector<double>& values) = 0;
    virtual void max(std::vector<double>& values) = 0;

    double sum(double value)
    {
        std::vector<double> v{value};
        sum(v);
        return v[0];
    }
    double max(double value)
    {
        std::vector<double> v{value};
        max(v);
        return v[0];
    }
};

} // namespace dem
