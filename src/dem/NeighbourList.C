#include "NeighbourList.H"

#include <cmath>

namespace dem
{

bool boundingBox
(
    const std::vector<Vec3>& x, std::size_t n, Vec3& lower, Vec3& upper
)
{
    lower = x[0];
    upper = x[0];
    for (std::size_t i = 1; i < n; ++i)
    {
        lower = lower.cwiseMin(x[i]);
        upper = upper.cwiseMax(x[i]);
    }
    return lower.allFinite() && upper.allFinite();
}

void sortByCell(ParticleStore& p, double cell)
{
    // Cells of the largest contact range, ordered z-major: a bed's layers
    // stay together.
    const std::size_t n = p.nLocal;
    if (n < 2)
    {
        return;
    }
    Vec3 lower, upper;
    if (!boundingBox(p.position, n, lower, upper))
    {
        return;     // the build reports it
    }
    const CellGrid grid(lower, upper, cell);
    std::vector<std::pair<std::size_t, int>> keyed(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        int cx, cy, cz;
        keyed[i] = {grid.index(p.position[i], cx, cy, cz), int(i)};
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<int> order(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        order[k] = keyed[k].second;
    }
    p.permuteLocal(order);
}

void NeighbourList::chooseReach(const ParticleStore& p)
{
    reach_.resize(p.nLocal);
    nReaching_ = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        reach_[i] = reachOf(p, i);
        nReaching_ += reach_[i] > 0.5*skin_;
    }
}

double NeighbourList::reachOf(const ParticleStore& p, std::size_t i) const
{
    // A particle faster than skin/(2 H) may move |v| H + skin/2 before the
    // next build, at most one cell.
    const double halfSkin = 0.5*skin_;
    const double flight = p.velocity[i].norm()*reachHorizonSteps_*timeStep_;
    return flight <= halfSkin || reachHorizonSteps_ == 0
      ? halfSkin : std::min(halfSkin + flight, contactRange_);
}

std::vector<double> NeighbourList::ghostMargins(double rMax) const
{
    // A ghost is needed wherever its owner can touch a particle across a
    // periodic face before the next build: within ri + rj + ai + aj of the
    // domain, at most 2 rMax + 2 ai as pairs are listed from the side of
    // the larger reach.
    std::vector<double> margin(reach_.size());
    for (std::size_t i = 0; i < reach_.size(); ++i)
    {
        margin[i] = 2*rMax + 2*reach_[i];
    }
    return margin;
}

bool NeighbourList::needsRebuild
(
    const ParticleStore& p, const std::vector<int>& moving
) const
{
    if (!valid_)
    {
        return true;
    }
    // Only a moving particle can have gone further since the last check.
    for (const int i : moving)
    {
        if ((p.position[i] - positionAtBuild_[i]).squaredNorm() > allowedMove2_[i])
        {
            return true;
        }
    }
    return false;
}

bool NeighbourList::build
(
    const ParticleStore& p,
    const PeriodicBoundary& periodic,
    bool sleeping,
    double rMax
)
{
    pairs_.clear();
    allowedMove2_.resize(p.nLocal);
    asleepAtBuild_.resize(p.nLocal);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        allowedMove2_[i] = reach_[i]*reach_[i];
        asleepAtBuild_[i] = sleeping && p.asleep[i];
    }
    if (p.nLocal > 0)
    {
        Vec3 lower, upper;
        if (!boundingBox(p.position, p.size(), lower, upper))
        {
            return false;
        }
        // Kept until the next build, for the contacts of particles that
        // wake.
        grid_ = CellGrid(lower, upper, contactRange_);
        fillCells(p);
        listBaseReachPairs(p, periodic, sleeping);
        listReachingPairs(p, rMax);
        listReachingGhostPairs(p, periodic, rMax);
    }
    positionAtBuild_.assign(p.position.begin(), p.position.begin() + p.nLocal);
    valid_ = true;
    ++nBuilds_;
    return true;
}

void NeighbourList::fillCells(const ParticleStore& p)
{
    // Cells no smaller than the largest contact range, so the 27
    // neighbouring cells hold every candidate.
    const std::size_t n = p.size();
    const std::size_t nCells = grid_.size();
    cellStart_.assign(nCells + 1, 0);
    std::vector<std::size_t> cellOf(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        int cx, cy, cz;
        cellOf[i] = grid_.index(p.position[i], cx, cy, cz);
        ++cellStart_[cellOf[i] + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }
    cellMembers_.resize(n);
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
    {
        cellMembers_[fill[cellOf[i]]++] = int(i);
    }
}

namespace
{

// Whether the pair of local particle i with ghost j is listed from i: once
// per physical pair, from the smaller id; a particle's own images once per
// pair of opposite transforms. `reaction` is 0 for a particle's image across
// the axis of a half-turn (the same contact seen again).
bool listsGhostPair
(
    const ParticleStore& p, const PeriodicBoundary& periodic,
    int i, int j, char& reaction
)
{
    const std::size_t g = j - p.nLocal;
    const int owner = p.ghostOwner[g];
    reaction = 1;
    if (owner != i)
    {
        return p.id[i] < p.id[owner];
    }
    const ImageShift& s = periodic.shift(p.ghostTransform[g]);
    if (periodic.kind() == PeriodicBoundary::Kind::rotational)
    {
        const bool halfTurn = periodic.nSectors() % 2 == 0
         && s.x() == periodic.nSectors()/2;
        if (halfTurn)
        {
            reaction = 0;
        }
        return 2*s.x() <= periodic.nSectors();
    }
    for (int d = 0; d < 3; ++d)
    {
        if (s[d] != 0)
        {
            return s[d] > 0;
        }
    }
    return false;
}

} // namespace

void NeighbourList::listBaseReachPairs
(
    const ParticleStore& p, const PeriodicBoundary& periodic, bool sleeping
)
{
    // Pairs of two particles at the base reach (the skin between them): the
    // 27 cells around each. Pairs with a reaching particle or ghost are
    // listed by the other two searches. A sleeping particle deeper than the
    // ghost margin inside the domain has no ghost within reach, so all its
    // listed pairs (with awake particles) are found from the awake side and
    // it need not search.
    const bool hasPeriodic = periodic.kind() != PeriodicBoundary::Kind::none;
    auto asleep = [&](int j) { return sleeping && p.asleep[j]; };
    for (const int i : cellMembers_)
    {
        if (p.isGhost(i) || reaching(p, i))
        {
            continue;
        }
        if
        (
            asleep(i)
         && (!hasPeriodic || periodic.distanceToBoundary(p.position[i]) >= contactRange_)
        )
        {
            continue;
        }
        const Vec3& xi = p.position[i];
        const double ri = p.radius[i] + skin_;
        forEachListedNear(xi, 1, [&](const int j)
        {
            char reaction = 1;
            if (reaching(p, j) || haloPair(p, i, j))
            {
                return;
            }
            if (p.isGhost(j))
            {
                // (by the owner's flag: a ghost's copy dates from the build)
                const bool dormant = asleep(i) && asleep(p.ownerOf(j));
                if (dormant || !listsGhostPair(p, periodic, i, j, reaction))
                {
                    return;
                }
            }
            else if (asleep(i) || (!asleep(j) && j <= i))
            {
                // local pairs of a sleeping particle: from the awake side;
                // two awake ones: from the smaller index
                return;
            }
            const double reach = ri + p.radius[j];
            if ((p.position[j] - xi).squaredNorm() < reach*reach)
            {
                pairs_.append(i, j, reaction);
            }
        });
    }
}

void NeighbourList::listReachingPairs(const ParticleStore& p, double rMax)
{
    // Pairs of a reaching particle with local partners of no larger reach
    // (the others list it): it searches the cells within ri + rMax + 2 ai.
    // Its pairs across a periodic face are listed by its ghosts
    // (listReachingGhostPairs), whose margin covers its reach.
    const double cell = grid_.cell;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (!reaching(p, int(i)))
        {
            continue;
        }
        const Vec3& xi = p.position[i];
        const double ri = p.radius[i] + reach_[i];
        const int shells = int(std::ceil((ri + rMax + reach_[i])/cell));
        forEachListedNear(xi, shells, [&](const int j)
        {
            if (p.isGhost(j) || j == int(i) || haloPair(p, int(i), j))
            {
                return;
            }
            const bool fromJ = reach_[j] > reach_[i]
              || (reach_[j] == reach_[i] && j < int(i));
            if (reaching(p, j) && fromJ)
            {
                return;
            }
            const double reach = ri + p.radius[j] + reach_[j];
            if ((p.position[j] - xi).squaredNorm() < reach*reach)
            {
                pairs_.append(int(i), j, 1);
            }
        });
    }
}

void NeighbourList::listReachingGhostPairs
(
    const ParticleStore& p, const PeriodicBoundary& periodic, double rMax
)
{
    // Pairs across a periodic face with a reaching particle: from the ghost
    // of the one of larger reach (ties: smaller index) with the local
    // partner, as (local, ghost) like every ghost pair. The mirror pair
    // (the partner's ghost with the local particle) is then not listed.
    const double cell = grid_.cell;
    for (std::size_t g = p.nLocal; g < p.size(); ++g)
    {
        const int owner = p.ghostOwner[g - p.nLocal];
        if (!reaching(p, owner))
        {
            continue;
        }
        const Vec3& xg = p.position[g];
        const double rg = p.radius[g] + reach_[owner];
        const int shells = int(std::ceil((rg + rMax + reach_[owner])/cell));
        forEachListedNear(xg, shells, [&](const int j)
        {
            char reaction = 1;
            if (p.isGhost(j) || haloPair(p, j, int(g)))
            {
                return;
            }
            if (j == owner)
            {
                if (!listsGhostPair(p, periodic, j, int(g), reaction))
                {
                    return;
                }
            }
            else if
            (
                reach_[j] > reach_[owner]
             || (reach_[j] == reach_[owner] && j < owner)
            )
            {
                return;
            }
            const double reach = rg + p.radius[j] + reach_[j];
            if ((p.position[j] - xg).squaredNorm() < reach*reach)
            {
                pairs_.append(j, int(g), reaction);
            }
        });
    }
}

std::size_t NeighbourList::addWokenPairs
(
    const ParticleStore& p, const std::vector<int>& woken
)
{
    // A particle asleep at the last build has not moved since; its pairs
    // with particles awake at the build are listed (from their side), those
    // with particles asleep at the build were dormant and are added here,
    // once: a pair of two that wake in the same step from the side build
    // would list it from. Pairs across a periodic face are (local of the
    // smaller id, ghost of the larger), found around the woken particle for
    // ghost partners and around its own ghosts for local partners.
    const std::size_t first = pairs_.size();
    wokenNow_.assign(p.nLocal, 0);
    for (const int i : woken)
    {
        wokenNow_[i] = asleepAtBuild_[i];   // awake at the build: all listed
    }
    auto addPair = [&](int i, int j)
    {
        if (!haloPair(p, i, j))
        {
            pairs_.append(i, j, 1);
        }
    };
    auto within = [&](int i, int j)
    {
        const double reach = p.radius[i] + p.radius[j] + skin_;
        return (p.position[j] - p.position[i]).squaredNorm() < reach*reach;
    };
    // Dormant with a woken local i and not added from the other side.
    auto dormantWith = [&](int i, int j)
    {
        return asleepAtBuild_[j] && (p.asleep[j] || (wokenNow_[j] && j > i));
    };

    for (const int i : woken)
    {
        if (!wokenNow_[i])
        {
            continue;
        }
        forEachListedNear(p.position[i], 1, [&](int j)
        {
            if (!p.isGhost(j))
            {
                if (j != i && dormantWith(i, j) && within(i, j))
                {
                    addPair(i, j);
                }
                return;
            }
            // ghost of o: listed from here when id i < id o
            const int o = p.ghostOwner[j - p.nLocal];
            if
            (
                o != i && p.id[i] < p.id[o] && asleepAtBuild_[o]
             && (p.asleep[o] || wokenNow_[o]) && within(i, j)
            )
            {
                addPair(i, j);
            }
        });
    }
    // The woken particles' ghosts with sleeping local partners of smaller
    // id (woken partners added them above).
    for (std::size_t g = p.nLocal; g < p.size(); ++g)
    {
        const int o = p.ghostOwner[g - p.nLocal];
        if (!wokenNow_[o])
        {
            continue;
        }
        forEachListedNear(p.position[g], 1, [&](int j)
        {
            if
            (
                !p.isGhost(j) && j != o && p.id[j] < p.id[o]
             && asleepAtBuild_[j] && p.asleep[j] && within(j, int(g))
            )
            {
                addPair(j, int(g));
            }
        });
    }
    return first;
}

std::size_t NeighbourList::nContacts(const ParticleStore& p) const
{
    std::size_t n = 0;
    for (std::size_t q = 0; q < pairs_.size(); ++q)
    {
        const int i = pairs_.i[q], j = pairs_.j[q];
        const double reach = p.radius[i] + p.radius[j];
        n += (p.position[i] - p.position[j]).squaredNorm() < reach*reach;
    }
    return n;
}

std::vector<ListedPair> NeighbourList::identities
(
    const ParticleStore& p, const PeriodicBoundary& periodic
) const
{
    std::vector<ListedPair> identified;
    identified.reserve(pairs_.size());
    for (std::size_t q = 0; q < pairs_.size(); ++q)
    {
        const int i = pairs_.i[q], j = pairs_.j[q];
        ImageShift shift = ImageShift::Zero();
        Label other = p.id[j];
        if (p.isGhost(j))
        {
            other = p.id[p.ghostOwner[j - p.nLocal]];
            shift = periodic.shift(p.ghostTransform[j - p.nLocal]);
        }
        if (other < p.id[i])
        {
            shift = periodic.normalised(-shift);
        }
        identified.push_back
        (
            {
                std::min(p.id[i], other), std::max(p.id[i], other),
                {{shift.x(), shift.y(), shift.z()}}
            }
        );
    }
    std::sort(identified.begin(), identified.end());
    return identified;
}

} // namespace dem
