#include "Decomposition.H"
#include "CellGrid.H"
#include "System.H"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <unordered_set>

namespace dem
{

namespace
{

// A coarse grid over the owned particles of all ranks, cells of the halo
// width, and which cells are within one cell of a rank's owned particles.
struct Occupancy
{
    CellGrid grid;
    Vec3 lower = Vec3::Zero();
    Vec3 upper = Vec3::Zero();

    bool inside(const Vec3& x) const
    {
        return (x.array() >= lower.array()).all()
            && (x.array() <= upper.array()).all();
    }
    std::size_t cellOf(const Vec3& x) const
    {
        int cx, cy, cz;
        return grid.index(x, cx, cy, cz);
    }
};

// Index of each halo copy by id.
IdIndex haloIndexOf(const ParticleStore& p)
{
    IdIndex index(p.nLocal - p.nOwned());
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (p.isHalo(i))
        {
            index.insert(p.id[i], int(i));
        }
    }
    return index;
}

template<class Writer>
void putVector(Writer& w, const Vec3& v)
{
    w.put(v.x()); w.put(v.y()); w.put(v.z());
}

Vec3 getVector(ByteReader& r)
{
    const double x = r.get<double>();
    const double y = r.get<double>();
    return Vec3(x, y, r.get<double>());
}

} // namespace

Decomposition::Decomposition(Communicator& communicator, Partition& partition)
:
    comm_(communicator),
    partition_(partition),
    exportIds_(communicator.size()),
    exportIndex_(communicator.size()),
    importIndex_(communicator.size()),
    sentAsleep_(communicator.size())
{}

void Decomposition::distribute(System& system)
{
    partition_.update(system, comm_);
    ParticleStore& p = system.particles();
    const std::size_t n = p.nLocal;
    Bytes mine(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        mine[i] = partition_.contains(p.position[i], p.id[i]);
    }
    const std::vector<Bytes> all = comm_.allGather(mine);
    std::vector<std::size_t> others;
    std::vector<char> leaves(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        int owner = 0;
        for (int r = 0; r < nRanks(); ++r)
        {
            if (all[r].at(i))
            {
                owner = r;
                break;
            }
        }
        if (owner != rank())
        {
            others.push_back(i);
            leaves[i] = 1;
        }
    }
    // Their contacts with particles kept here come back with the halo.
    held_ = system.springsOf(leaves);
    system.removeParticles(others, true);
}

std::vector<int> Decomposition::claim
(
    Partition& partition,
    const std::vector<Vec3>& position,
    const std::vector<Label>& id
)
{
    Bytes mine;
    ByteWriter w(mine);
    for (std::size_t k = 0; k < position.size(); ++k)
    {
        putVector(w, position[k]);
        w.put(id[k]);
    }
    const std::vector<Bytes> all = comm_.allGather(mine);
    std::vector<Bytes> replies(nRanks());
    for (int r = 0; r < nRanks(); ++r)
    {
        if (r == rank())
        {
            continue;
        }
        ByteReader in(all[r]);
        ByteWriter out(replies[r]);
        for (std::uint32_t k = 0; !in.done(); ++k)
        {
            const Vec3 x = getVector(in);
            const Label particle = in.get<Label>();
            if (partition.contains(x, particle))
            {
                out.put(k);
            }
        }
    }
    const std::vector<Bytes> claims = comm_.allToAll(replies);
    std::vector<int> owner(position.size(), -1);
    for (int r = 0; r < nRanks(); ++r)      // lowest rank first
    {
        if (r == rank())
        {
            continue;
        }
        ByteReader in(claims[r]);
        while (!in.done())
        {
            const std::uint32_t k = in.get<std::uint32_t>();
            if (owner[k] < 0)
            {
                owner[k] = r;
            }
        }
    }
    return owner;
}

template<class Point>
Decomposition::Away Decomposition::notHeld
(
    Partition& partition,
    const ParticleStore& p,
    const Point& point
)
{
    std::vector<Vec3> position;
    std::vector<Label> id;
    Away away;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (p.isHalo(i))
        {
            continue;
        }
        const Vec3 x = point(i);
        if (!partition.contains(x, p.id[i]))
        {
            position.push_back(x);
            id.push_back(p.id[i]);
            away.index.push_back(i);
        }
    }
    away.owner = claim(partition, position, id);
    return away;
}

void Decomposition::pack
(
    System& system,
    const std::vector<std::size_t>& indices,
    const std::vector<PairSpring>& arrived,
    ByteWriter& out
)
{
    ParticleStore& p = system.particles();
    std::vector<char> flagged(p.nLocal, 0);
    std::unordered_set<Label> ids;
    for (const std::size_t i : indices)
    {
        flagged[i] = 1;
        ids.insert(p.id[i]);
    }
    std::vector<PairSpring> springs;
    if (!indices.empty())
    {
        springs = system.springsOf(flagged);
    }
    for (const PairSpring& s : arrived)
    {
        if (ids.count(s.idA) || ids.count(s.idB))
        {
            springs.push_back(s);
        }
    }
    out.put(std::uint64_t(indices.size()));
    for (const std::size_t i : indices)
    {
        p.packLocal(i, out);
    }
    out.put(std::uint64_t(springs.size()));
    for (const PairSpring& s : springs)
    {
        out.put(s);
    }
}

void Decomposition::unpack
(
    ParticleStore& p,
    ByteReader& in,
    int owner,
    const IdIndex& haloIndex,
    std::vector<PairSpring>& arrived
)
{
    const std::uint64_t nParticles = in.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < nParticles; ++k)
    {
        p.unpackLocal(in, owner, haloIndex);
    }
    const std::uint64_t nSprings = in.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < nSprings; ++k)
    {
        arrived.push_back(in.get<PairSpring>());
    }
}

void Decomposition::migrate
(
    System& system,
    const std::vector<std::vector<std::size_t>>& leaving,
    std::vector<PairSpring>& arrived
)
{
    ParticleStore& p = system.particles();
    std::vector<Bytes> send(nRanks());
    std::vector<std::size_t> gone;
    for (int r = 0; r < nRanks(); ++r)
    {
        if (r != rank())
        {
            ByteWriter w(send[r]);
            pack(system, leaving[r], arrived, w);
            gone.insert(gone.end(), leaving[r].begin(), leaving[r].end());
        }
    }
    system.removeParticles(gone, true);     // they bring their loads
    nMigrated_ += long(gone.size());
    const std::vector<Bytes> received = comm_.allToAll(send);
    const IdIndex haloIndex = haloIndexOf(p);
    // A migrant this rank had as a halo copy takes the copy's place.
    for (int r = 0; r < nRanks(); ++r)
    {
        if (r != rank())
        {
            ByteReader in(received[r]);
            unpack(p, in, -1, haloIndex, arrived);
        }
    }
}

void Decomposition::refreshHalo
(
    System& system,
    const std::vector<std::vector<std::size_t>>& exports,
    std::vector<PairSpring>& arrived
)
{
    ParticleStore& p = system.particles();
    std::vector<Bytes> send(nRanks());
    for (int r = 0; r < nRanks(); ++r)
    {
        if (r == rank())
        {
            continue;
        }
        // Copies already there are kept (their states follow each step);
        // the rank drops those no longer sent and gets the new ones whole.
        std::vector<Label> now;
        for (const std::size_t i : exports[r])
        {
            now.push_back(p.id[i]);
        }
        std::sort(now.begin(), now.end());
        std::vector<Label> dropped;
        std::set_difference
        (
            exportIds_[r].begin(), exportIds_[r].end(), now.begin(), now.end(),
            std::back_inserter(dropped)
        );
        std::vector<std::size_t> added;
        for (const std::size_t i : exports[r])
        {
            if (!std::binary_search(exportIds_[r].begin(), exportIds_[r].end(), p.id[i]))
            {
                added.push_back(i);
            }
        }
        ByteWriter w(send[r]);
        w.put(std::uint64_t(dropped.size()));
        for (const Label d : dropped)
        {
            w.put(d);
        }
        pack(system, added, arrived, w);
        exportIds_[r].swap(now);
    }
    const std::vector<Bytes> received = comm_.allToAll(send);

    // The copies each rank dropped go first, then the new ones arrive.
    std::vector<ByteReader> in;
    in.reserve(received.size());
    for (const Bytes& bytes : received)
    {
        in.emplace_back(bytes);
    }
    const IdIndex haloIndex = haloIndexOf(p);
    std::vector<std::size_t> drop;
    for (int r = 0; r < nRanks(); ++r)
    {
        if (r == rank())
        {
            continue;
        }
        const std::uint64_t nDropped = in[r].get<std::uint64_t>();
        for (std::uint64_t k = 0; k < nDropped; ++k)
        {
            const int copy = haloIndex.find(in[r].get<Label>());
            if (copy >= 0 && p.haloOwner[copy] == r)
            {
                drop.push_back(copy);
            }
        }
    }
    system.removeParticles(drop, true);
    const IdIndex none;
    for (int r = 0; r < nRanks(); ++r)
    {
        if (r != rank())
        {
            unpack(p, in[r], r, none, arrived);
        }
    }
}

std::vector<std::vector<std::size_t>> Decomposition::haloExports
(
    const System& system,
    double contactRange
)
{
    const ParticleStore& p = system.particles();
    const PeriodicBoundary& periodic = system.periodic();
    std::vector<std::vector<std::size_t>> exports(nRanks());

    // The neighbour list pairs i and j closer than ri + rj + ai + aj, at
    // most 2 rMax + ai + aj, the reach a being skin/2 for a slow particle
    // and at most one contact range h = 2 rMax + skin for a fast one
    // (NeighbourList.H). On a grid of cells h, j is so within 1 cell of a slow i
    // when both are slow, 2 cells when one is fast and 3 when both are:
    // each rank marks the cells within 1 and 2 cells of its particles and
    // within 2 and 3 of its fast ones, and receives the others' particles
    // in them. The few fast ones (a falling stream) widen the halo only
    // around themselves.
    enum : char { near1 = 1, near2 = 2, fast2 = 4, fast3 = 8 };
    const double huge = std::numeric_limits<double>::max();
    std::vector<double> extent(6, -huge);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (p.isHalo(i))
        {
            continue;
        }
        for (int d = 0; d < 3; ++d)
        {
            extent[d] = std::max(extent[d], p.position[i][d]);
            extent[3 + d] = std::max(extent[3 + d], -p.position[i][d]);
        }
    }
    comm_.max(extent);
    if (extent[0] == -huge)
    {
        return exports;         // no particles anywhere
    }
    Occupancy occ;
    for (int d = 0; d < 3; ++d)
    {
        occ.upper[d] = extent[d] + 3*contactRange;
        occ.lower[d] = -extent[3 + d] - 3*contactRange;
    }
    // Cells no smaller than the contact range; at most about 4 million, so
    // the maps stay small to gather.
    double cell = contactRange;
    while (CellGrid(occ.lower, occ.upper, cell).size() > (1u << 22))
    {
        cell *= 2;
    }
    occ.grid = CellGrid(occ.lower, occ.upper, cell);
    const CellGrid& g = occ.grid;

    std::vector<char> fast(p.nLocal);
    Bytes occupied(g.size(), 0);        // 1: a particle, 2: a fast one
    std::vector<std::size_t> occupiedCells;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (p.isHalo(i))
        {
            continue;
        }
        fast[i] = system.reachOf(i) > 0.5*system.skin();
        const std::size_t c = occ.cellOf(p.position[i]);
        if (!occupied[c])
        {
            occupiedCells.push_back(c);
        }
        occupied[c] = std::max(occupied[c], char(fast[i] ? 2 : 1));
    }
    Bytes marks(g.size(), 0);
    for (const std::size_t c : occupiedCells)
    {
        const int cx = int(c % g.nx), cy = int((c/g.nx) % g.ny), cz = int(c/(std::size_t(g.nx)*g.ny));
        const int shells = occupied[c] == 2 ? 3 : 2;
        for (int z = std::max(cz - shells, 0); z <= std::min(cz + shells, g.nz - 1); ++z)
        for (int y = std::max(cy - shells, 0); y <= std::min(cy + shells, g.ny - 1); ++y)
        for (int x = std::max(cx - shells, 0); x <= std::min(cx + shells, g.nx - 1); ++x)
        {
            const int d = std::max({std::abs(x - cx), std::abs(y - cy), std::abs(z - cz)});
            char& m = marks[(std::size_t(z)*g.ny + y)*g.nx + x];
            m |= (d <= 1 ? near1 : 0) | (d <= 2 ? near2 : 0);
            if (occupied[c] == 2)
            {
                m |= (d <= 2 ? fast2 : 0) | fast3;
            }
        }
    }
    const std::vector<Bytes> marksOf = comm_.allGather(marks);

    const bool periodicDomain =
        periodic.kind() != PeriodicBoundary::Kind::none;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (p.isHalo(i))
        {
            continue;
        }
        const Vec3& x = p.position[i];
        const char wanted = fast[i] ? (near2 | fast3) : (near1 | fast2);
        const bool nearFace =
            periodicDomain && periodic.distanceToBoundary(x) < 4*contactRange;
        for (int r = 0; r < nRanks(); ++r)
        {
            if (r == rank())
            {
                continue;
            }
            bool needed = marksOf[r][occ.cellOf(x)] & wanted;
            for (int k = 0; nearFace && !needed && k < periodic.nTransforms(); ++k)
            {
                const Vec3 y = periodic.transformPoint(k, x);
                needed = occ.inside(y) && (marksOf[r][occ.cellOf(y)] & wanted);
            }
            if (needed)
            {
                exports[r].push_back(i);
            }
        }
    }
    return exports;
}

void Decomposition::exchange(System& system, double contactRange)
{
    partition_.update(system, comm_);
    ParticleStore& p = system.particles();
    // Springs that arrive (with those held by distribute) are added once
    // all particles are in place.
    std::vector<PairSpring> arrived;
    arrived.swap(held_);

    // Particles that left this rank's part go to the rank that holds them
    // (the rebuild has wrapped them into the domain).
    const Away away = notHeld
    (
        partition_, p, [&p](std::size_t i) { return p.position[i]; }
    );
    std::vector<std::vector<std::size_t>> leaving(nRanks());
    for (std::size_t k = 0; k < away.owner.size(); ++k)
    {
        if (away.owner[k] >= 0)
        {
            leaving[away.owner[k]].push_back(away.index[k]);
        }
    }
    migrate(system, leaving, arrived);

    refreshHalo(system, haloExports(system, contactRange), arrived);
    system.addSprings(arrived);
}

void Decomposition::indexHalo(const ParticleStore& p)
{
    IdIndex indexOfId(p.nLocal);
    std::vector<std::vector<std::pair<Label, int>>> imports(nRanks());
    nHalo_ = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (p.isHalo(i))
        {
            imports[p.haloOwner[i]].emplace_back(p.id[i], int(i));
            ++nHalo_;
        }
        else
        {
            indexOfId.insert(p.id[i], int(i));
        }
    }
    for (int r = 0; r < nRanks(); ++r)
    {
        exportIndex_[r].clear();
        for (const Label particle : exportIds_[r])
        {
            const int i = indexOfId.find(particle);
            if (i < 0)
            {
                throw std::logic_error("DEM: an exported particle is not here");
            }
            exportIndex_[r].push_back(i);
        }
        sentAsleep_[r].clear();
        for (const int i : exportIndex_[r])
        {
            sentAsleep_[r].push_back(p.asleep[i]);
        }
        std::sort(imports[r].begin(), imports[r].end());
        importIndex_[r].clear();
        for (const auto& entry : imports[r])
        {
            importIndex_[r].push_back(entry.second);
        }
    }
}

bool Decomposition::updateHalo
(
    ParticleStore& p,
    std::vector<int>& woken,
    bool rebuild
)
{
    // Sleeping particles do not move: only the awake, and those that fell
    // asleep or woke since the last message, are sent, by their place in
    // the export list.
    constexpr std::size_t recordBytes =
        sizeof(std::uint32_t) + 9*sizeof(double) + sizeof(char);
    haloSend_.resize(nRanks());
    for (int r = 0; r < nRanks(); ++r)
    {
        Bytes& message = haloSend_[r];
        if (r == rank())
        {
            message.clear();
            continue;
        }
        const std::vector<int>& exports = exportIndex_[r];
        std::vector<char>& sent = sentAsleep_[r];
        std::size_t nRecords = 0;
        for (std::size_t k = 0; k < exports.size(); ++k)
        {
            nRecords += !(p.asleep[exports[k]] && sent[k]);
        }
        // (resized, not cleared first: only a growth is zeroed)
        message.resize(1 + nRecords*recordBytes);
        SizedByteWriter w(message.data());
        w.put(char(rebuild));
        for (std::size_t k = 0; k < exports.size(); ++k)
        {
            const int i = exports[k];
            if (p.asleep[i] && sent[k])
            {
                continue;
            }
            w.put(std::uint32_t(k));
            putVector(w, p.position[i]);
            putVector(w, p.velocity[i]);
            putVector(w, p.angularVelocity[i]);
            w.put(p.asleep[i]);
            sent[k] = p.asleep[i];
        }
    }
    comm_.allToAll(haloSend_, haloReceived_);
    for (int r = 0; r < nRanks(); ++r)
    {
        if (r == rank())
        {
            continue;
        }
        ByteReader in(haloReceived_[r]);
        rebuild = in.get<char>() || rebuild;
        while (!in.done())
        {
            const int i = importIndex_[r].at(in.get<std::uint32_t>());
            p.position[i] = getVector(in);
            p.velocity[i] = getVector(in);
            p.angularVelocity[i] = getVector(in);
            const char asleep = in.get<char>();
            if (p.asleep[i] && !asleep)
            {
                woken.push_back(i);
            }
            p.asleep[i] = asleep;
        }
    }
    return rebuild;
}

ParticleStore Decomposition::ownedBy(Partition& other, System& system)
{
    ParticleStore& p = system.particles();
    // (a particle may be up to its reach out of a periodic domain between
    // two list builds: its image inside is tested)
    const PeriodicBoundary& periodic = system.periodic();
    const Away away = notHeld
    (
        other, p,
        [&](std::size_t i)
        {
            Eigen::Matrix3d rotation;
            return periodic.wrappedPoint(p.position[i], rotation);
        }
    );
    std::vector<int> goesTo(p.nLocal, -1);  // -1: stays
    for (std::size_t k = 0; k < away.owner.size(); ++k)
    {
        goesTo[away.index[k]] = away.owner[k];
    }
    std::vector<Bytes> send(nRanks());
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (!p.isHalo(i))
        {
            ByteWriter w(send[goesTo[i] < 0 ? rank() : goesTo[i]]);
            p.packLocal(i, w);
        }
    }
    std::vector<Bytes> received = comm_.allToAll(send);
    received[rank()].swap(send[rank()]);

    ParticleStore grouped;
    const IdIndex none;
    for (const Bytes& bytes : received)
    {
        ByteReader in(bytes);
        while (!in.done())
        {
            grouped.unpackLocal(in, -1, none);
        }
    }
    return grouped;
}

std::vector<Obstacle> Decomposition::ownedNear
(
    const System& system,
    const Vec3& lower,
    const Vec3& upper
)
{
    const ParticleStore& p = system.particles();
    const PeriodicBoundary& periodic = system.periodic();
    auto inBox = [&](const Vec3& x)
    {
        return (x.array() >= lower.array()).all()
            && (x.array() <= upper.array()).all();
    };
    Bytes mine;
    ByteWriter w(mine);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (p.isHalo(i))
        {
            continue;
        }
        bool near = inBox(p.position[i]);
        for (int k = 0; !near && k < periodic.nTransforms(); ++k)
        {
            near = inBox(periodic.transformPoint(k, p.position[i]));
        }
        if (near)
        {
            putVector(w, p.position[i]);
            w.put(p.radius[i]);
        }
    }
    std::vector<Obstacle> all;
    for (const Bytes& bytes : comm_.allGather(mine))
    {
        ByteReader in(bytes);
        while (!in.done())
        {
            Obstacle o;
            o.position = getVector(in);
            o.radius = in.get<double>();
            all.push_back(o);
        }
    }
    return all;
}

} // namespace dem
