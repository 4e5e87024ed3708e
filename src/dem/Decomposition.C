#include "Decomposition.H"
#include "CellGrid.H"
#include "System.H"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>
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

void putVector(ByteWriter& w, const Vec3& v)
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
    importIndex_(communicator.size())
{}

void Decomposition::distribute(System& system)
{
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
            if (partition_.contains(x, particle))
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

void Decomposition::transfer
(
    System& system,
    const std::vector<std::vector<std::size_t>>& outgoing,
    bool move,
    std::vector<System::PairSpring>& arrived
)
{
    ParticleStore& p = system.particles();
    std::vector<Bytes> send(nRanks());
    std::vector<std::size_t> leaving;
    for (int r = 0; r < nRanks(); ++r)
    {
        if (outgoing[r].empty())
        {
            continue;
        }
        std::vector<char> flagged(p.nLocal, 0);
        for (const std::size_t i : outgoing[r])
        {
            flagged[i] = 1;
        }
        std::vector<System::PairSpring> springs = system.springsOf(flagged);
        std::unordered_set<Label> ids;
        for (const std::size_t i : outgoing[r])
        {
            ids.insert(p.id[i]);
        }
        for (const System::PairSpring& s : arrived)
        {
            if (ids.count(s.idA) || ids.count(s.idB))
            {
                springs.push_back(s);
            }
        }
        ByteWriter w(send[r]);
        w.put(std::uint64_t(outgoing[r].size()));
        for (const std::size_t i : outgoing[r])
        {
            p.packLocal(i, w);
        }
        w.put(std::uint64_t(springs.size()));
        for (const System::PairSpring& s : springs)
        {
            w.put(s);
        }
        if (move)
        {
            leaving.insert(leaving.end(), outgoing[r].begin(), outgoing[r].end());
        }
    }
    if (move)
    {
        system.removeParticles(leaving, true);    // they bring their loads
        nMigrated_ += long(leaving.size());
    }
    const std::vector<Bytes> received = comm_.allToAll(send);
    for (int r = 0; r < nRanks(); ++r)
    {
        if (received[r].empty())
        {
            continue;
        }
        ByteReader in(received[r]);
        const std::uint64_t nParticles = in.get<std::uint64_t>();
        for (std::uint64_t k = 0; k < nParticles; ++k)
        {
            p.unpackLocal(in, move ? -1 : r);
        }
        const std::uint64_t nSprings = in.get<std::uint64_t>();
        for (std::uint64_t k = 0; k < nSprings; ++k)
        {
            arrived.push_back(in.get<System::PairSpring>());
        }
    }
}

std::vector<std::vector<std::size_t>> Decomposition::haloExports
(
    const System& system,
    double haloWidth
)
{
    const ParticleStore& p = system.particles();
    const PeriodicBoundary& periodic = system.periodic();
    std::vector<std::vector<std::size_t>> exports(nRanks());

    // The grid spans every rank's owned particles and a halo width more.
    const double huge = std::numeric_limits<double>::max();
    std::vector<double> extent(6, -huge);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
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
        occ.upper[d] = extent[d] + haloWidth;
        occ.lower[d] = -extent[3 + d] - haloWidth;
    }
    // Cells no smaller than the halo width; at most about a million, so
    // the maps stay small to gather.
    double cell = haloWidth;
    while (CellGrid(occ.lower, occ.upper, cell).size() > (1u << 20))
    {
        cell *= 2;
    }
    occ.grid = CellGrid(occ.lower, occ.upper, cell);
    const CellGrid& g = occ.grid;

    Bytes near(g.size(), 0);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        int cx, cy, cz;
        g.index(p.position[i], cx, cy, cz);
        for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, g.nz - 1); ++z)
        for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, g.ny - 1); ++y)
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, g.nx - 1); ++x)
        {
            near[(std::size_t(z)*g.ny + y)*g.nx + x] = 1;
        }
    }
    const std::vector<Bytes> nearOf = comm_.allGather(near);

    const bool periodicDomain =
        periodic.kind() != PeriodicBoundary::Kind::none;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        const Vec3& x = p.position[i];
        const std::size_t c = occ.cellOf(x);
        const bool nearFace =
            periodicDomain && periodic.distanceToBoundary(x) < 2*haloWidth;
        for (int r = 0; r < nRanks(); ++r)
        {
            if (r == rank())
            {
                continue;
            }
            bool needed = nearOf[r][c];
            for (int k = 0; nearFace && !needed && k < periodic.nTransforms(); ++k)
            {
                const Vec3 y = periodic.transformPoint(k, x);
                needed = occ.inside(y) && nearOf[r][occ.cellOf(y)];
            }
            if (needed)
            {
                exports[r].push_back(i);
            }
        }
    }
    return exports;
}

void Decomposition::exchange(System& system, double haloWidth)
{
    ParticleStore& p = system.particles();

    // Halo copies are made anew from their owners. Their springs are held
    // (with any from distribute) and added again, with the springs that
    // arrive, once both particles of each are here.
    std::vector<System::PairSpring> arrived;
    arrived.swap(held_);
    std::vector<std::size_t> halo;
    std::vector<char> isHalo(p.nLocal, 0);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (p.isHalo(i))
        {
            halo.push_back(i);
            isHalo[i] = 1;
        }
    }
    const std::vector<System::PairSpring> ofHalo = system.springsOf(isHalo);
    arrived.insert(arrived.end(), ofHalo.begin(), ofHalo.end());
    system.removeParticles(halo, true);

    // Particles that left this rank's part go to the rank that holds them.
    std::vector<Vec3> position;
    std::vector<Label> id;
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (!partition_.contains(p.position[i], p.id[i]))
        {
            position.push_back(p.position[i]);
            id.push_back(p.id[i]);
            index.push_back(i);
        }
    }
    const std::vector<int> owner = claim(position, id);
    std::vector<std::vector<std::size_t>> leaving(nRanks());
    for (std::size_t k = 0; k < owner.size(); ++k)
    {
        if (owner[k] >= 0)
        {
            leaving[owner[k]].push_back(index[k]);
        }
    }
    transfer(system, leaving, true, arrived);

    // The halo.
    const std::vector<std::vector<std::size_t>> exports =
        haloExports(system, haloWidth);
    for (int r = 0; r < nRanks(); ++r)
    {
        exportIds_[r].clear();
        for (const std::size_t i : exports[r])
        {
            exportIds_[r].push_back(p.id[i]);
        }
        std::sort(exportIds_[r].begin(), exportIds_[r].end());
    }
    transfer(system, exports, false, arrived);
    system.addSprings(arrived);
}

void Decomposition::indexHalo(const ParticleStore& p)
{
    std::unordered_map<Label, int> indexOfId;
    indexOfId.reserve(p.nLocal);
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
            indexOfId.emplace(p.id[i], int(i));
        }
    }
    for (int r = 0; r < nRanks(); ++r)
    {
        exportIndex_[r].clear();
        for (const Label particle : exportIds_[r])
        {
            exportIndex_[r].push_back(indexOfId.at(particle));
        }
        std::sort(imports[r].begin(), imports[r].end());
        importIndex_[r].clear();
        for (const auto& entry : imports[r])
        {
            importIndex_[r].push_back(entry.second);
        }
    }
}

void Decomposition::updateHalo(ParticleStore& p, std::vector<int>& woken)
{
    std::vector<Bytes> send(nRanks());
    for (int r = 0; r < nRanks(); ++r)
    {
        ByteWriter w(send[r]);
        for (const int i : exportIndex_[r])
        {
            putVector(w, p.position[i]);
            putVector(w, p.velocity[i]);
            putVector(w, p.angularVelocity[i]);
            w.put(p.asleep[i]);
        }
    }
    const std::vector<Bytes> received = comm_.allToAll(send);
    for (int r = 0; r < nRanks(); ++r)
    {
        if (importIndex_[r].empty())
        {
            continue;
        }
        ByteReader in(received[r]);
        for (const int i : importIndex_[r])
        {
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
