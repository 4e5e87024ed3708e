// A DEM decomposed over ranks (doc/theory.md §1, parallel runs).
//
// Ownership: each rank owns the particles whose centre lies in its part of
// the domain (Partition; for the OpenFOAM solvers the cells of its piece of
// the decomposed mesh, so a particle's voidage and drag stay on the rank
// that integrates it). A particle that no part holds (outside the mesh)
// stays with the rank that has it. Ownership is settled at every neighbour
// list rebuild, which all ranks make together: a particle that has left its
// owner's part migrates, with its whole state and its contact springs.
//
// Halo: at the same time every rank receives copies of the particles other
// ranks own that its neighbour list may pair with its own ones before the
// next rebuild, directly or through a periodic image (the rank then makes
// the periodic ghosts of its halo copies itself, so processor and cyclic
// boundaries combine): those within 2 rMax + ai + aj, a the reach of each
// (haloExports). Each rank lists the pairs of its owned particles with every
// partner, halo copies included, and applies their forces to its own
// particle only; pairs of two halo copies are not listed. A contact across
// ranks is so evaluated on both sides from the same states, and each
// owned particle sees exactly the contacts it has in a serial run: the
// trajectories equal the serial ones up to the order of summation.
//
// Halo states are sent each step after the drift (position, velocity, spin,
// sleep flag; sleeping particles only when the flag changes), so a copy
// always equals its owner when forces are computed;
// a copy its owner woke gets its dormant contacts listed (NeighbourList.H). Springs
// travel with the particles, keyed by the two ids and the periodic image
// (ContactHistory.H; System::springsOf, addSprings), so a contact keeps its history through
// migration and through a partner's arrival in the halo.
//
// The coupled solver owns particles by the mesh's cells: that maps onto
// whatever decomposition decomposePar made (METIS included), and the
// coupling then needs no communication of particles. A DEM-only run needs
// no cells and may own them by a part that follows the load instead
// (BalancedWedges.H); its cloud output is then regrouped by cells
// (ownedBy).
#pragma once

#include "Communicator.H"
#include "ParticleStore.H"
#include "RankExchange.H"
#include "System.H"
#include "Types.H"

#include <vector>

namespace dem
{

// The part of the domain this rank owns. Parts of different ranks must not
// overlap; a point on a shared face may be claimed by both (the lower rank
// takes it).
class Partition
{
public:
    virtual ~Partition() = default;

    // Whether this rank's part holds x, the centre of particle `id` (the id
    // lets a search start from where the particle was last found).
    virtual bool contains(const Vec3& x, Label id) = 0;

    // Called by all ranks together before ownership is settled (distribute
    // and every exchange): a part that follows the load may move here.
    virtual void update(const System&, Communicator&) {}
};

struct Obstacle
{
    Vec3 position;
    double radius;
};

class Decomposition : public RankExchange
{
public:
    Decomposition(Communicator& communicator, Partition& partition);

    Communicator& communicator() override { return comm_; }
    int rank() const { return comm_.rank(); }
    int nRanks() const { return comm_.size(); }

    // All ranks hold the same particles (one state file read by all): each
    // keeps those its part holds; rank 0 keeps those no part holds.
    void distribute(System& system);

    // At a rebuild, after the owned particles are wrapped into the domain:
    // migrates particles that left this rank's part and makes the halo
    // anew (contactRange: 2 rMax + skin).
    void exchange(System& system, double contactRange) override;

    // After the rebuild has (re)sorted the particles: the order in which
    // halo states go out and come in each step (by id on both sides).
    void indexHalo(const ParticleStore& p) override;

    // After the drift: owners' states to their halo copies. Appends the
    // halo copies whose owners woke them since the last call. Takes this
    // rank's need of a rebuild and returns whether any rank needs one
    // (sent along, so a step costs one exchange).
    bool updateHalo(ParticleStore& p, std::vector<int>& woken, bool rebuild) override;

    // The owned particles of all ranks whose centre, or a periodic image
    // of it, lies in the box (for insertion, which must see them all).
    std::vector<Obstacle> ownedNear
    (
        const System& system,
        const Vec3& lower,
        const Vec3& upper
    );

    // For output by another partition (the mesh's cloud): the owned
    // particles of all ranks that `other` gives this rank, and those of this
    // rank's own that it gives to none. Ownership is unchanged.
    ParticleStore ownedBy(Partition& other, System& system);

    // Halo copies held here, for the log.
    std::size_t nHalo() const { return nHalo_; }
    long nMigrated() const { return nMigrated_; }

private:
    Communicator& comm_;
    Partition& partition_;

    std::vector<std::vector<Label>> exportIds_;     // per rank, sorted
    std::vector<std::vector<int>> exportIndex_;
    std::vector<std::vector<int>> importIndex_;
    // Per rank and export: the sleep flag its halo copy has now.
    std::vector<std::vector<char>> sentAsleep_;
    // The halo update's messages, kept so their buffers are reused.
    std::vector<Bytes> haloSend_;
    std::vector<Bytes> haloReceived_;
    // Springs of particles distribute removed, until the first exchange.
    std::vector<PairSpring> held_;
    std::size_t nHalo_ = 0;
    long nMigrated_ = 0;

    // For this rank's candidates: the lowest other rank whose part of
    // `partition` holds each, or -1.
    std::vector<int> claim
    (
        Partition& partition,
        const std::vector<Vec3>& position,
        const std::vector<Label>& id
    );

    // The owned particles that this rank's part of `partition` does not
    // hold, tested at point(i), and the rank that holds each (claim).
    struct Away
    {
        std::vector<std::size_t> index;
        std::vector<int> owner;
    };
    template<class Point>
    Away notHeld
    (
        Partition& partition,
        const ParticleStore& p,
        const Point& point
    );

    // Writes the particles (local indices) whole, with their springs: those
    // held here and those in `arrived` from earlier in this exchange.
    void pack
    (
        System& system,
        const std::vector<std::size_t>& indices,
        const std::vector<PairSpring>& arrived,
        ByteWriter& out
    );
    // Reads what pack wrote: particles owned by `owner` (-1: here; those
    // in `copies`, id to index, take the place of this rank's halo copy),
    // springs appended to `arrived`.
    void unpack
    (
        ParticleStore& p,
        ByteReader& in,
        int owner,
        const IdIndex& copies,
        std::vector<PairSpring>& arrived
    );
    // Sends leaving[r] (owned local indices) to rank r to own.
    void migrate
    (
        System& system,
        const std::vector<std::vector<std::size_t>>& leaving,
        std::vector<PairSpring>& arrived
    );
    // Makes each rank r's halo copies of this rank's particles those of
    // exports[r]: it drops those no longer listed and gets the new ones
    // (the others stay, their states sent every step).
    void refreshHalo
    (
        System& system,
        const std::vector<std::vector<std::size_t>>& exports,
        std::vector<PairSpring>& arrived
    );

    // Owned particles within reach of each other rank's owned ones.
    std::vector<std::vector<std::size_t>> haloExports
    (
        const System& system,
        double contactRange
    );
};

} // namespace dem
