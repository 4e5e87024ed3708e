#include "System.H"
#include "CellGrid.H"
#include "Decomposition.H"
#include "HertzMindlin.H"
#include "PairContactBlock.H"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_set>

namespace dem
{

namespace
{

// A wall contact is the same as last step's if its normal turned by less
// than 60 degrees (it slid onto a neighbouring facet, or rolled over an
// edge); a larger turn is a new contact.
constexpr double sameWallContactCosine = 0.5;

// Bounding box of the first n points; false if a point is not finite.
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

} // namespace

System::System
(
    MaterialTable materials,
    WallSet walls,
    PeriodicBoundary periodic,
    const Vec3& gravity,
    double timeStep,
    double skin
)
:
    materials_(std::move(materials)),
    walls_(std::move(walls)),
    periodic_(std::move(periodic)),
    gravity_(gravity),
    timeStep_(timeStep),
    skin_(skin),
    wallForce_()
{
    if (periodic_.kind() == PeriodicBoundary::Kind::rotational)
    {
        axisCoreWall_ = walls_.addCylinder
        (
            {
                periodic_.axisOrigin(), periodic_.axis(), 0,
                -std::numeric_limits<double>::max(),
                std::numeric_limits<double>::max(), false
            },
            WallSet::likeParticle, "axisCore"
        );
    }
    wallForce_.assign(walls_.size(), Vec3::Zero());
}

void System::updateAxisCore(double rMax)
{
    if (axisCoreWall_ < 0)
    {
        return;
    }
    const double core = rMax*(1/std::sin(0.5*periodic_.sectorAngle()) - 1);
    if (core > axisCoreRadius_)
    {
        axisCoreRadius_ = core;
        walls_.setCylinderRadius(axisCoreWall_, core);
    }
}

void System::addParticle
(
    Label id,
    const Vec3& x,
    const Vec3& v,
    const Vec3& omega,
    double radius,
    int material,
    int sizeClass
)
{
    saveSprings();
    particles_.clearGhosts();
    particles_.addLocal
    (
        id, x, v, omega, radius, materials_.material(material).density,
        material, sizeClass
    );
    forcesValid_ = false;
}

void System::removeParticles(std::vector<std::size_t> indices, bool keepLoads)
{
    saveSprings();
    particles_.clearGhosts();
    std::sort(indices.begin(), indices.end(), std::greater<std::size_t>());
    std::unordered_set<Label> removedIds;
    for (const std::size_t i : indices)
    {
        if (particles_.dormantContacts[i] > 0)
        {
            removedIds.insert(particles_.id[i]);
        }
        particles_.removeLocal(i);
    }
    // Dormant contacts of removed particles end; their partners count one
    // fewer.
    std::vector<SpringKey> ended;
    if (!removedIds.empty())
    {
        dormantSprings_.forEach
        (
            [&](const SpringKey& k, const Vec3&)
            {
                if (removedIds.count(k.a) || removedIds.count(k.b))
                {
                    ended.push_back(k);
                }
            }
        );
    }
    if (!ended.empty())
    {
        const IdIndex index = localIndexOfId();
        for (const SpringKey& k : ended)
        {
            dormantSprings_.erase(k);
            for (const Label id : {k.a, k.b})
            {
                const int found = index.find(id);
                if (found >= 0)
                {
                    --particles_.dormantContacts[found];
                }
            }
        }
    }
    forcesValid_ = forcesValid_ && keepLoads;
}

double System::maxRadius() const
{
    double r = 0;
    for (std::size_t i = 0; i < particles_.nLocal; ++i)
    {
        r = std::max(r, particles_.radius[i]);
    }
    return decomposition_ ? decomposition_->communicator().max(r) : r;
}

bool System::needsRebuild() const
{
    if (!listValid_)
    {
        return true;
    }
    // Only a moving particle can have gone further since the last check.
    // A halo copy's owner tests it on its own rank, a step earlier (the
    // copies here get the drift of a step only after this test).
    for (const int i : moving_)
    {
        if ((particles_.position[i] - positionAtBuild_[i]).squaredNorm()
          > allowedMove2_[i])
        {
            return true;
        }
    }
    return false;
}

void System::listMoving()
{
    const ParticleStore& p = particles_;
    moving_.clear();
    halo_.clear();
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (p.isHalo(i))
        {
            halo_.push_back(int(i));
        }
        else if (!(sleep_.enabled && p.asleep[i]))
        {
            moving_.push_back(int(i));
        }
    }
    wokenLastStep_.clear();
    someFellAsleep_ = false;
}

void System::updateMoving()
{
    if (!wokenLastStep_.empty())
    {
        const std::size_t n = moving_.size();
        moving_.insert(moving_.end(), wokenLastStep_.begin(), wokenLastStep_.end());
        std::inplace_merge(moving_.begin(), moving_.begin() + n, moving_.end());
    }
    // (after the merge: one woken may have fallen asleep at once)
    if (someFellAsleep_)
    {
        moving_.erase
        (
            std::remove_if
            (
                moving_.begin(), moving_.end(),
                [&](int i) { return particles_.asleep[i] != 0; }
            ),
            moving_.end()
        );
    }
    wokenLastStep_.clear();
    someFellAsleep_ = false;
}

SpringKey System::springKey(int i, int j, bool& iIsA) const
{
    const ParticleStore& p = particles_;
    if (!p.isGhost(j))
    {
        iIsA = p.id[i] < p.id[j];
        const int a = iIsA ? i : j;
        const int b = iIsA ? j : i;
        const ImageShift c = periodic_.normalised(p.image[a] - p.image[b]);
        return {p.id[a], p.id[b], c.x(), c.y(), c.z()};
    }
    // Pairs with ghosts are listed from the side of the smaller id (or the
    // particle's own image), so i is A.
    iIsA = true;
    const std::size_t g = j - p.nLocal;
    const int owner = p.ghostOwner[g];
    const ImageShift c = periodic_.normalised
    (
        periodic_.shift(p.ghostTransform[g]) + p.image[i] - p.image[owner]
    );
    return {p.id[i], p.id[owner], c.x(), c.y(), c.z()};
}

Vec3 System::keyedSpring(std::size_t q, SpringKey& key, int& a) const
{
    bool iIsA;
    key = springKey(pairI_[q], pairJ_[q], iIsA);
    a = iIsA ? pairI_[q] : pairJ_[q];
    const Vec3 spring = iIsA ? pairSpring_[q] : Vec3(-pairSpring_[q]);
    return periodic_.rotationOfShift(particles_.image[a])*spring;
}

void System::saveSprings()
{
    if (!listValid_)
    {
        return;
    }
    // Each spring goes to the row of the pair's particle A (springRow, its
    // index now, follows it through re-sorting and removals), where the
    // next list finds it among A's few contacts: no hashing, and the rows
    // are read in the order the particles are. Springs of two sleeping
    // particles go to the dormant table instead.
    ParticleStore& p = particles_;
    const std::size_t n = p.nLocal;
    std::vector<std::pair<int, SavedSpring>> pending;
    pending.reserve(pairI_.size());
    savedRowStart_.assign(n + 1, 0);
    for (std::size_t q = 0; q < pairI_.size(); ++q)
    {
        if (pairSpring_[q].squaredNorm() == 0)
        {
            continue;
        }
        SavedSpring saved;
        int a;
        saved.spring = keyedSpring(q, saved.key, a);
        if (bothAsleep(pairI_[q], pairJ_[q]))
        {
            dormantSprings_.set(saved.key, saved.spring);
            ++p.dormantContacts[pairI_[q]];
            ++p.dormantContacts[ownerIndex(pairJ_[q])];
        }
        else
        {
            pending.emplace_back(a, saved);
            ++savedRowStart_[a + 1];
        }
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        savedRowStart_[i + 1] += savedRowStart_[i];
        p.springRow[i] = int(i);
    }
    savedSprings_.resize(pending.size());
    std::vector<int> fill(savedRowStart_.begin(), savedRowStart_.end() - 1);
    for (const auto& entry : pending)
    {
        savedSprings_[fill[entry.first]++] = entry.second;
    }
    pairI_.clear();
    pairJ_.clear();
    pairReaction_.clear();
    pairSpring_.clear();
    listValid_ = false;
}

void System::recoverSpring(std::size_t q)
{
    ParticleStore& p = particles_;
    bool iIsA;
    const SpringKey key = springKey(pairI_[q], pairJ_[q], iIsA);
    const int a = iIsA ? pairI_[q] : pairJ_[q];     // local: ghosts are B
    const int b = ownerIndex(iIsA ? pairJ_[q] : pairI_[q]);
    const Vec3* found = nullptr;
    const int row = p.springRow[a];
    if (row >= 0 && std::size_t(row) + 1 < savedRowStart_.size())
    {
        for (int e = savedRowStart_[row]; e < savedRowStart_[row + 1]; ++e)
        {
            if (savedSprings_[e].key == key)
            {
                found = &savedSprings_[e].spring;
                break;
            }
        }
    }
    if (!found && !restartSprings_.empty())
    {
        found = restartSprings_.find(key);
    }
    bool dormant = false;
    if (!found && p.dormantContacts[a] > 0 && p.dormantContacts[b] > 0)
    {
        found = dormantSprings_.find(key);
        dormant = found;
    }
    if (!found)
    {
        return;
    }
    const Vec3 spring = periodic_.rotationOfShift(-p.image[a])*(*found);
    pairSpring_[q] = iIsA ? spring : Vec3(-spring);
    if (dormant)
    {
        dormantSprings_.erase(key);
        --p.dormantContacts[a];
        --p.dormantContacts[b];
    }
}

void System::rebuild()
{
    saveSprings();
    particles_.clearGhosts();

    ParticleStore& p = particles_;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        const ImageShift applied = periodic_.wrap(p, i);
        if (applied != ImageShift::Zero())
        {
            const Eigen::Matrix3d turn = periodic_.rotationOfShift(applied);
            WallContactHistory& h = p.wallHistory[i];
            for (int s = 0; s < WallContactHistory::nSlots; ++s)
            {
                h.normal[s] = turn*h.normal[s];
                h.tangentialOverlap[s] = turn*h.tangentialOverlap[s];
            }
        }
    }

    const double rMax = maxRadius();
    contactRange_ = 2*rMax + skin_;
    if (decomposition_)
    {
        decomposition_->exchange(*this, contactRange_);
    }
    if (stepCount_ >= nextSortStep_)
    {
        sortByCell();
        nextSortStep_ = stepCount_ + sortIntervalSteps;
    }
    if (decomposition_)
    {
        decomposition_->indexHalo(p);
    }
    updateAxisCore(rMax);
    chooseReach();
    // A ghost is needed wherever its owner can touch a particle across a
    // periodic face before the next rebuild: within ri + rj + ai + aj of the
    // domain, at most 2 rMax + 2 ai when pairs are listed from the side of
    // the larger reach (buildPairs).
    ghostMargin_.resize(p.nLocal);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        ghostMargin_[i] = 2*rMax + 2*reach_[i];
    }
    periodic_.makeGhosts(p, ghostMargin_);
    allowedMove2_.resize(p.nLocal);
    asleepAtBuild_.resize(p.nLocal);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        allowedMove2_[i] = reach_[i]*reach_[i];
        asleepAtBuild_[i] = sleep_.enabled && p.asleep[i];
    }
    buildPairs(rMax);
    buildNearWalls();

    positionAtBuild_.assign
    (
        p.position.begin(), p.position.begin() + p.nLocal
    );
    listMoving();
    listValid_ = true;
    ++nRebuilds_;
}

void System::chooseReach()
{
    // System.H: a particle moving faster than skin/(2 reachHorizon) may
    // move |v| reachHorizon + skin/2 before the next rebuild, at most one
    // cell.
    const ParticleStore& p = particles_;
    reach_.resize(p.nLocal);
    nReaching_ = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        reach_[i] = reachOf(i);
        nReaching_ += reach_[i] > 0.5*skin_;
    }
}

double System::reachOf(std::size_t i) const
{
    const double halfSkin = 0.5*skin_;
    const double flight =
        particles_.velocity[i].norm()*reachHorizonSteps_*timeStep_;
    return flight <= halfSkin || reachHorizonSteps_ == 0
      ? halfSkin : std::min(halfSkin + flight, contactRange_);
}

void System::sortByCell()
{
    // Particles near each other in space are put near each other in
    // memory, so the contact loop reads neighbours from the cache (the
    // arrays of a large bed are far bigger than it). Cells of the largest
    // contact range, ordered z-major: a bed's layers stay together.
    ParticleStore& p = particles_;
    const std::size_t n = p.nLocal;
    if (n < 2)
    {
        return;
    }
    Vec3 lower, upper;
    if (!boundingBox(p.position, n, lower, upper))
    {
        return;     // buildPairs reports it
    }
    const CellGrid grid(lower, upper, contactRange_);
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

void System::buildPairs(double rMax)
{
    const ParticleStore& p = particles_;
    const std::size_t n = p.size();
    pairI_.clear();
    pairJ_.clear();
    pairReaction_.clear();
    pairSpring_.clear();
    if (p.nLocal == 0)
    {
        return;
    }

    // Cell list over the bounding box, cells no smaller than the largest
    // contact range so the 27 neighbouring cells hold every candidate.
    Vec3 lower, upper;
    if (!boundingBox(p.position, n, lower, upper))
    {
        throw std::runtime_error
        (
            "DEM: a particle position is not finite at time "
          + std::to_string(time_) + " s (the step is unstable)"
        );
    }
    // Kept until the next build, for the contacts of particles that wake.
    CellGrid& grid = grid_;
    grid = CellGrid(lower, upper, contactRange_);
    const double cell = grid.cell;

    const std::size_t nCells = grid.size();
    std::vector<int>& cellStart = cellStart_;
    cellStart.assign(nCells + 1, 0);
    std::vector<std::size_t> cellOf(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        int cx, cy, cz;
        cellOf[i] = grid.index(p.position[i], cx, cy, cz);
        ++cellStart[cellOf[i] + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c)
    {
        cellStart[c + 1] += cellStart[c];
    }
    std::vector<int>& sorted = cellMembers_;
    sorted.resize(n);
    {
        std::vector<int> fill(cellStart.begin(), cellStart.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
        {
            sorted[fill[cellOf[i]]++] = int(i);
        }
    }

    const int halfTurn =
        periodic_.kind() == PeriodicBoundary::Kind::rotational
     && periodic_.nSectors() % 2 == 0
      ? periodic_.nSectors()/2 : -1;

    // Whether a (local i, ghost j) pair is listed here: once per physical
    // pair, from the smaller id; a particle's own images once per pair of
    // opposite transforms.
    auto listGhostPair = [&](int i, int j, char& reaction)
    {
        const std::size_t g = j - p.nLocal;
        const int owner = p.ghostOwner[g];
        reaction = 1;
        if (owner != i)
        {
            return p.id[i] < p.id[owner];
        }
        const ImageShift& s = periodic_.shift(p.ghostTransform[g]);
        if (periodic_.kind() == PeriodicBoundary::Kind::rotational)
        {
            if (s.x() == halfTurn)
            {
                reaction = 0;
            }
            return 2*s.x() <= periodic_.nSectors();
        }
        for (int d = 0; d < 3; ++d)
        {
            if (s[d] != 0)
            {
                return s[d] > 0;
            }
        }
        return false;
    };

    // A ghost reaches as far as its owner (it moves with it).
    auto reachOf = [&](int j)
    {
        return reach_[p.isGhost(j) ? p.ghostOwner[j - p.nLocal] : j];
    };
    const double halfSkin = 0.5*skin_;
    auto reaching = [&](int j) { return reachOf(j) > halfSkin; };

    // Pairs of two particles at the base reach (the skin between them):
    // the 27 cells around each. Pairs with a reaching particle or ghost are
    // listed by the loops below.
    // Contacts between two sleeping particles are dormant (System.H): not
    // listed. A sleeping particle deeper than the ghost margin inside the
    // domain has no ghost within reach, so all its listed pairs (with awake
    // particles) are found from the awake side and it need not search.
    const bool periodic = periodic_.kind() != PeriodicBoundary::Kind::none;
    const bool sleeping = sleep_.enabled;
    auto asleep = [&](int j) { return sleeping && p.asleep[j]; };
    for (const int i : sorted)
    {
        if (p.isGhost(i) || reaching(i))
        {
            continue;
        }
        if
        (
            asleep(i)
         && (!periodic || periodic_.distanceToBoundary(p.position[i]) >= contactRange_)
        )
        {
            continue;
        }
        const Vec3& xi = p.position[i];
        const double ri = p.radius[i] + skin_;
        forEachListedNear(xi, 1, [&](const int j)
        {
            char reaction = 1;
            if (reaching(j) || haloPair(i, j))
            {
                return;
            }
            if (p.isGhost(j))
            {
                if (bothAsleep(i, j) || !listGhostPair(i, j, reaction))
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
                listPair(i, j, reaction);
            }
        });
    }

    // Pairs of a reaching particle with local partners of no larger reach
    // (the others list it): it searches the cells within ri + rMax + 2 ai.
    // Its pairs across a periodic face are listed by its ghosts (next
    // loop), whose margin covers its reach (rebuild).
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (!reaching(i))
        {
            continue;
        }
        const Vec3& xi = p.position[i];
        const double ri = p.radius[i] + reach_[i];
        const int shells = int(std::ceil((ri + rMax + reach_[i])/cell));
        forEachListedNear(xi, shells, [&](const int j)
        {
            if (p.isGhost(j) || j == int(i) || haloPair(int(i), j))
            {
                return;
            }
            const bool fromJ = reach_[j] > reach_[i]
              || (reach_[j] == reach_[i] && j < int(i));
            if (reaching(j) && fromJ)
            {
                return;
            }
            const double reach = ri + p.radius[j] + reach_[j];
            if ((p.position[j] - xi).squaredNorm() < reach*reach)
            {
                listPair(int(i), j, 1);
            }
        });
    }

    // Pairs across a periodic face with a reaching particle: from the ghost
    // of the one of larger reach (ties: smaller index) with the local
    // partner, as (local, ghost) like every ghost pair. The mirror pair
    // (the partner's ghost with the local particle) is then not listed.
    for (std::size_t g = p.nLocal; g < p.size(); ++g)
    {
        const int owner = p.ghostOwner[g - p.nLocal];
        if (!reaching(owner))
        {
            continue;
        }
        const Vec3& xg = p.position[g];
        const double rg = p.radius[g] + reach_[owner];
        const int shells = int(std::ceil((rg + rMax + reach_[owner])/cell));
        forEachListedNear(xg, shells, [&](const int j)
        {
            char reaction = 1;
            if (p.isGhost(j) || haloPair(j, int(g)))
            {
                return;
            }
            if (j == owner)
            {
                if (!listGhostPair(j, int(g), reaction))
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
                listPair(j, int(g), reaction);
            }
        });
    }

    // Springs of contacts that existed before this rebuild: listed at the
    // last build, read from a restart file, or dormant until now.
    for (std::size_t q = 0; q < pairI_.size(); ++q)
    {
        recoverSpring(q);
    }
    savedRowStart_.clear();
    savedSprings_.clear();
    restartSprings_.clear();
}

void System::buildNearWalls()
{
    // A particle asleep at the build cannot reach a wall before it wakes:
    // its walls are found when it first moves (nearWallsOf), so a build
    // costs nothing for a resting bed.
    const ParticleStore& p = particles_;
    nearWallBegin_.assign(p.nLocal, unsearched);
    nearWallEnd_.assign(p.nLocal, unsearched);
    nearWall_.clear();
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (!asleepAtBuild_[i])
        {
            findNearWalls(i);
        }
    }
}

void System::findNearWalls(std::size_t i)
{
    // Within reach before the next rebuild, when the particle has moved its
    // reach at most since the build (a woken one has not moved yet).
    const ParticleStore& p = particles_;
    nearWallBegin_[i] = int(nearWall_.size());
    for (int w = 0; w < walls_.size(); ++w)
    {
        if (walls_.gap(w, p.position[i], p.radius[i]) < reach_[i])
        {
            nearWall_.push_back(w);
        }
    }
    nearWallEnd_[i] = int(nearWall_.size());
}

void System::kick(double halfStep)
{
    ParticleStore& p = particles_;
    for (const int i : moving_)
    {
        // (the external force of now: one set between two steps acts
        // from the first half kick of the next, not half a step late)
        p.velocity[i] += halfStep/p.mass[i]*(p.force[i] + p.externalForce[i]);
        Vec3& w = p.angularVelocity[i];
        const double perInertia = halfStep/p.inertia[i];
        w += perInertia*p.torque[i];
        const double stop = perInertia*p.rollingLimit[i];
        if (w.squaredNorm() <= stop*stop)
        {
            // Static rolling friction: the contacts' resistance can stop
            // the spin within this half step, so it holds the particle
            // with a torque below its limit.
            w.setZero();
        }
        else
        {
            const Vec3& rolling = p.rollingTorque[i];
            const double rollingMagnitude = rolling.norm();
            if (rollingMagnitude > 0)
            {
                const double change = perInertia*rollingMagnitude;
                const Vec3 direction = rolling/rollingMagnitude;
                const double opposed = -w.dot(direction);
                w += (opposed > 0 ? std::min(change, opposed) : change)
                    *direction;
            }
        }
    }
}

void System::step()
{
    // Decomposed, every rank rebuilds and recomputes when any must: a
    // particle inserted or removed on one changes the contacts of all.
    bool rebuildNow = !listValid_, recompute = !forcesValid_;
    if (decomposition_)
    {
        // (summed: one round of messages for the two)
        std::vector<double> flags{double(rebuildNow), double(recompute)};
        decomposition_->communicator().sum(flags);
        rebuildNow = flags[0] > 0;
        recompute = flags[1] > 0;
    }
    if (decomposition_ && (rebuildNow || recompute))
    {
        // Forces now need the halo copies' full-step states (the step's
        // own update comes after the drift).
        std::vector<int> woken;
        decomposition_->updateHalo(particles_, woken, false);
        if (!rebuildNow && sleep_.enabled && !woken.empty())
        {
            listWoken(woken);
        }
    }
    if (rebuildNow)
    {
        rebuild();
    }
    // (before the forces: the wall contacts are of the moving particles)
    updateMoving();
    if (recompute)
    {
        computeForces();
    }

    const double dt = timeStep_;
    kick(0.5*dt);
    ParticleStore& p = particles_;
    for (const int i : moving_)
    {
        p.position[i] += dt*p.velocity[i];
    }
    std::vector<int> wokenHalo;
    bool rebuildNeeded = needsRebuild();
    if (decomposition_)
    {
        rebuildNeeded = decomposition_->updateHalo(p, wokenHalo, rebuildNeeded);
    }
    if (rebuildNeeded)
    {
        rebuild();
    }
    else
    {
        periodic_.updateGhosts(p, sleep_.enabled);
        if (sleep_.enabled && !wokenHalo.empty())
        {
            listWoken(wokenHalo);
        }
    }
    computeForces();
    kick(0.5*dt);
    if (sleep_.enabled)
    {
        wakeAndSleep();
    }

    ++stepCount_;
    time_ += dt;
}

void System::computeForces()
{
    // A sleeping particle keeps the load it fell asleep with (System.H):
    // only the moving particles, the halo copies and the ghosts are loaded.
    ParticleStore& p = particles_;
    auto clearLoad = [&](std::size_t i, const Vec3& force)
    {
        p.force[i] = force;
        p.torque[i].setZero();
        p.rollingTorque[i].setZero();
        p.rollingLimit[i] = 0;
    };
    for (const int i : moving_)
    {
        clearLoad(i, p.mass[i]*gravity_);
    }
    for (const int i : halo_)
    {
        clearLoad(i, p.mass[i]*gravity_);
    }
    for (std::size_t i = p.nLocal; i < p.size(); ++i)
    {
        clearLoad(i, Vec3::Zero());
    }
    if (sleep_.enabled)
    {
        touching_.assign(p.nLocal, 0);
        wakeRequests_.clear();
    }
    pairForces();
    periodic_.foldGhostLoads(p, sleep_.enabled);
    wallContactForces();
    forcesValid_ = true;
}

void System::pairForces()
{
    ParticleStore& p = particles_;
    const bool sleeping = sleep_.enabled;
    PairContactBlock& block = contactBlock_;
    const std::size_t nPair = pairI_.size();
    if (apart_.size() < nPair)
    {
        apart_.resize(nPair);
    }
    std::size_t q = 0;
    while (q < nPair)
    {
        // The touching pairs of the next stretch of the list. Branch-free:
        // whether a listed pair touches is close to a coin toss in a
        // packed bed, and a mispredicted branch per pair cost more than
        // its contact force.
        int nTouching = 0, nApart = 0;
        for (; q < nPair && nTouching < PairContactBlock::capacity; ++q)
        {
            const int i = pairI_[q];
            const int j = pairJ_[q];
            if (sleeping && p.asleep[i] && p.asleep[j])
            {
                continue;
            }
            const double radiusSum = p.radius[i] + p.radius[j];
            const bool touching =
                (p.position[i] - p.position[j]).squaredNorm()
              < radiusSum*radiusSum;
            block.pair[nTouching] = int(q);
            nTouching += touching;
            apart_[nApart] = int(q);
            nApart += !touching;
        }
        for (int a = 0; a < nApart; ++a)
        {
            pairSpring_[apart_[a]].setZero();
        }

        block.size = nTouching;
        for (int c = 0; c < nTouching; ++c)
        {
            const int pq = block.pair[c];
            const int i = pairI_[pq];
            const int j = pairJ_[pq];
            const Vec3 d = p.position[i] - p.position[j];
            const double ri = p.radius[i], rj = p.radius[j];
            block.separation.set(c, d);
            block.distance2[c] = d.squaredNorm();
            block.radiusI[c] = ri;
            block.radiusJ[c] = rj;
            block.massI[c] = p.mass[i];
            block.massJ[c] = p.mass[j];
            const Vec3& wi = p.angularVelocity[i];
            const Vec3& wj = p.angularVelocity[j];
            block.velocity.set(c, Vec3(p.velocity[i] - p.velocity[j]));
            block.armSpin.set(c, Vec3(ri*wi + rj*wj));
            block.spin.set(c, Vec3(wi - wj));
            block.spring.set(c, pairSpring_[pq]);
            block.setCoefficients
            (
                c, materials_.pair(p.material[i], p.material[j])
            );
        }

        block.evaluate(timeStep_);

        for (int c = 0; c < block.size; ++c)
        {
            const int pq = block.pair[c];
            const int i = pairI_[pq];
            const int j = pairJ_[pq];
            pairSpring_[pq] = block.spring[c].vec();
            if (sleeping)
            {
                noteContact(i, j, block.contactSpeed2[c]);
            }
            const Vec3 force = block.force[c].vec();
            const Vec3 rollingTorque = block.rollingTorque[c].vec();
            const double rollingLimit = block.rollingLimit[c];
            // (a sleeping particle, or a ghost of one, takes no load)
            if (!(sleeping && p.asleep[i]))
            {
                p.force[i] += force;
                p.torque[i] += block.torqueOnI[c].vec();
                p.rollingTorque[i] += rollingTorque;
                p.rollingLimit[i] += rollingLimit;
            }
            if (pairReaction_[pq] && !(sleeping && p.asleep[j]))
            {
                p.force[j] -= force;
                p.torque[j] += block.torqueOnJ[c].vec();
                p.rollingTorque[j] -= rollingTorque;
                p.rollingLimit[j] += rollingLimit;
            }
        }
    }
}

void System::wallContactForces()
{
    ParticleStore& p = particles_;
    const double dt = timeStep_;
    for (Vec3& f : wallForce_)
    {
        f.setZero();
    }

    struct WallTouchOf
    {
        int wall;
        WallTouch touch;
        int slot;
    };
    std::vector<WallTouchOf> touches;

    for (const int i : moving_)
    {
        if (nearWallBegin_[i] == unsearched)
        {
            findNearWalls(i);
        }
        const int begin = nearWallBegin_[i], end = nearWallEnd_[i];
        if (begin == end)
        {
            continue;
        }
        touches.clear();
        for (int q = begin; q < end; ++q)
        {
            touchBuffer_.clear();
            walls_.findTouches
            (
                nearWall_[q], p.position[i], p.radius[i], touchBuffer_
            );
            for (const WallTouch& t : touchBuffer_)
            {
                touches.push_back({nearWall_[q], t, -1});
            }
        }

        // Match this step's touches to last step's springs, then give new
        // touches the free slots, then forget springs not matched.
        WallContactHistory& h = p.wallHistory[i];
        bool used[WallContactHistory::nSlots] = {};
        for (WallTouchOf& t : touches)
        {
            double best = sameWallContactCosine;
            for (int s = 0; s < WallContactHistory::nSlots; ++s)
            {
                if (h.wall[s] == t.wall && !used[s])
                {
                    const double c = h.normal[s].dot(t.touch.normal);
                    if (c > best)
                    {
                        best = c;
                        t.slot = s;
                    }
                }
            }
            if (t.slot >= 0)
            {
                used[t.slot] = true;
            }
        }
        for (WallTouchOf& t : touches)
        {
            for (int s = 0; t.slot < 0 && s < WallContactHistory::nSlots; ++s)
            {
                if (!used[s])
                {
                    used[s] = true;
                    t.slot = s;
                    h.wall[s] = t.wall;
                    h.tangentialOverlap[s].setZero();
                }
            }
        }
        for (int s = 0; s < WallContactHistory::nSlots; ++s)
        {
            if (!used[s])
            {
                h.wall[s] = -1;
            }
        }

        const double ri = p.radius[i];
        for (const WallTouchOf& t : touches)
        {
            ContactKinematics k;
            k.normal = Plain3(t.touch.normal);
            k.overlap = t.touch.overlap;
            k.effectiveRadius = ri;
            k.effectiveMass = p.mass[i];
            k.armI = ri;
            k.armJ = 0;
            k.rollingArm = ri;
            k.contactVelocity = Plain3
            (
                p.velocity[i] - ri*p.angularVelocity[i].cross(t.touch.normal)
            );
            k.relativeSpin = Plain3(p.angularVelocity[i]);

            Plain3 spring = t.slot >= 0
              ? Plain3(h.tangentialOverlap[t.slot]) : Plain3::zero();
            if (t.slot >= 0)
            {
                h.normal[t.slot] = t.touch.normal;
            }
            ContactLoad load;
            hertzMindlin
            (
                materials_.pair
                (
                    p.material[i], wallMaterial(t.wall, p.material[i])
                ),
                k, dt, spring, load
            );
            if (t.slot >= 0)
            {
                h.tangentialOverlap[t.slot] = spring.vec();
            }
            if (sleep_.enabled)
            {
                touching_[i] = 1;
            }
            const Vec3 force = load.forceOnI.vec();
            p.force[i] += force;
            p.torque[i] += load.torqueOnI.vec();
            p.rollingTorque[i] += load.rollingTorqueOnI.vec();
            p.rollingLimit[i] += load.rollingLimit;
            wallForce_[t.wall] -= force;
        }
    }
}

void System::noteContact(int i, int j, double contactSpeed2)
{
    const ParticleStore& p = particles_;
    const int ownerJ =
        p.isGhost(j) ? p.ghostOwner[j - p.nLocal] : j;
    touching_[i] = 1;
    touching_[ownerJ] = 1;
    if (p.asleep[i] != p.asleep[ownerJ]
     && contactSpeed2 > sleep_.wakeSpeed*sleep_.wakeSpeed)
    {
        wakeRequests_.push_back(p.asleep[i] ? i : ownerJ);
    }
}

void System::wakeAndSleep()
{
    ParticleStore& p = particles_;
    // Woken particles restart from rest: the first half kick of the next
    // step must not use this step's incomplete load.
    std::vector<int> woken;
    // Halo copies follow their owners (Decomposition::updateHalo).
    for (const int i : wakeRequests_)
    {
        if (p.asleep[i] && !p.isHalo(i))
        {
            woken.push_back(i);
            p.asleep[i] = 0;
            p.quietSteps[i] = 0;
            p.force[i].setZero();
            p.torque[i].setZero();
            p.rollingTorque[i].setZero();
            p.rollingLimit[i] = 0;
        }
    }
    if (!woken.empty())
    {
        listWoken(woken);
    }
    const double limit2 = sleep_.speed*sleep_.speed;
    auto mayFallAsleep = [&](const int i)
    {
        const double r = p.radius[i];
        if
        (
            touching_[i]
         && p.velocity[i].squaredNorm() < limit2
         && p.angularVelocity[i].squaredNorm()*r*r < limit2
        )
        {
            if (++p.quietSteps[i] >= sleep_.steps)
            {
                // (it carries no load while asleep, and restarts from rest)
                p.asleep[i] = 1;
                p.velocity[i].setZero();
                p.angularVelocity[i].setZero();
                p.force[i].setZero();
                p.torque[i].setZero();
                p.rollingTorque[i].setZero();
                p.rollingLimit[i] = 0;
                someFellAsleep_ = true;
            }
        }
        else
        {
            p.quietSteps[i] = 0;
        }
    };
    for (const int i : moving_)
    {
        mayFallAsleep(i);
    }
    for (const int i : woken)
    {
        mayFallAsleep(i);
    }
    // They move from the next step on.
    std::sort(woken.begin(), woken.end());
    wokenLastStep_ = std::move(woken);
}

void System::listWoken(const std::vector<int>& woken)
{
    // A particle asleep at the last build has not moved since; its pairs
    // with particles awake at the build are listed (from their side), those
    // with particles asleep at the build were dormant and are added here
    // with their springs, once: a pair of two that wake in the same step
    // from the side buildPairs would list it from. Pairs across a periodic
    // face are (local of the smaller id, ghost of the larger), found
    // around the woken particle for ghost partners and around its own
    // ghosts for local partners. Sleeping particles and their ghosts are
    // where the last build put them in the cell list.
    ParticleStore& p = particles_;
    if (!listValid_)
    {
        return;
    }
    wokenNow_.assign(p.nLocal, 0);
    for (const int i : woken)
    {
        wokenNow_[i] = asleepAtBuild_[i];   // awake at the build: all listed
    }
    auto addPair = [&](int i, int j, char reaction)
    {
        if (haloPair(i, j))
        {
            return;
        }
        listPair(i, j, reaction);
        recoverSpring(pairI_.size() - 1);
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
                    addPair(i, j, 1);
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
                addPair(i, j, 1);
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
                addPair(j, int(g), 1);
            }
        });
    }
}

std::size_t System::nAsleep() const
{
    // With sleeping off, flags read from a state file mean nothing.
    std::size_t n = 0;
    if (!sleep_.enabled)
    {
        return 0;
    }
    for (std::size_t i = 0; i < particles_.nLocal; ++i)
    {
        n += particles_.asleep[i] && !particles_.isHalo(i);
    }
    return n;
}

std::size_t System::nContacts() const
{
    std::size_t n = 0;
    for (std::size_t q = 0; q < pairI_.size(); ++q)
    {
        const double reach =
            particles_.radius[pairI_[q]] + particles_.radius[pairJ_[q]];
        n += (particles_.position[pairI_[q]] - particles_.position[pairJ_[q]])
            .squaredNorm() < reach*reach;
    }
    return n;
}

std::vector<System::ListedPair> System::listedPairs() const
{
    const ParticleStore& p = particles_;
    std::vector<ListedPair> pairs;
    pairs.reserve(pairI_.size());
    for (std::size_t q = 0; q < pairI_.size(); ++q)
    {
        const int i = pairI_[q], j = pairJ_[q];
        ImageShift shift = ImageShift::Zero();
        Label other = p.id[j];
        if (p.isGhost(j))
        {
            other = p.id[p.ghostOwner[j - p.nLocal]];
            shift = periodic_.shift(p.ghostTransform[j - p.nLocal]);
        }
        if (other < p.id[i])
        {
            shift = periodic_.normalised(-shift);
        }
        pairs.push_back
        (
            {
                std::min(p.id[i], other), std::max(p.id[i], other),
                {{shift.x(), shift.y(), shift.z()}}
            }
        );
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

double System::elasticEnergy() const
{
    // Hertz: Fn = kn dn^(3/2) stores 2/5 kn dn^(5/2), kn = 4/3 E* sqrt(R*).
    const ParticleStore& p = particles_;
    auto hertzEnergy = [](double eStar, double rStar, double overlap)
    {
        return 0.4*4.0/3.0*eStar*std::sqrt(rStar)*std::pow(overlap, 2.5);
    };
    double energy = 0;
    for (std::size_t q = 0; q < pairI_.size(); ++q)
    {
        const int i = pairI_[q], j = pairJ_[q];
        const double radiusSum = p.radius[i] + p.radius[j];
        const double distance = (p.position[i] - p.position[j]).norm();
        if (distance < radiusSum)
        {
            energy += hertzEnergy
            (
                materials_.pair(p.material[i], p.material[j]).effectiveYoungs,
                p.radius[i]*p.radius[j]/radiusSum, radiusSum - distance
            );
        }
    }
    std::vector<WallTouch> touches;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        for (int w = 0; w < walls_.size(); ++w)
        {
            touches.clear();
            walls_.findTouches(w, p.position[i], p.radius[i], touches);
            for (const WallTouch& t : touches)
            {
                energy += hertzEnergy
                (
                    materials_.pair
                    (
                        p.material[i], wallMaterial(w, p.material[i])
                    ).effectiveYoungs,
                    p.radius[i], t.overlap
                );
            }
        }
    }
    return energy;
}

double System::potentialEnergy() const
{
    double energy = 0;
    for (std::size_t i = 0; i < particles_.nLocal; ++i)
    {
        energy -= particles_.mass[i]*gravity_.dot(particles_.position[i]);
    }
    return energy;
}

std::vector<System::PairSpring> System::pairSprings() const
{
    std::vector<PairSpring> springs;
    for (const SavedSpring& saved : savedSprings_)
    {
        const SpringKey& k = saved.key;
        springs.push_back({k.a, k.b, ImageShift(k.cx, k.cy, k.cz), saved.spring});
    }
    for (const SpringTable* store : {&restartSprings_, &dormantSprings_})
    {
        store->forEach
        (
            [&](const SpringKey& k, const Vec3& spring)
            {
                springs.push_back
                (
                    {k.a, k.b, ImageShift(k.cx, k.cy, k.cz), spring}
                );
            }
        );
    }
    if (listValid_)
    {
        for (std::size_t q = 0; q < pairI_.size(); ++q)
        {
            if (pairSpring_[q].squaredNorm() == 0)
            {
                continue;
            }
            SpringKey k;
            int a;
            const Vec3 spring = keyedSpring(q, k, a);
            springs.push_back({k.a, k.b, ImageShift(k.cx, k.cy, k.cz), spring});
        }
    }
    // Hash maps have no fixed order; restart files do.
    auto order = [](const PairSpring& s)
    {
        return std::make_tuple
        (
            s.idA, s.idB, s.relativeImage.x(), s.relativeImage.y(),
            s.relativeImage.z()
        );
    };
    std::sort
    (
        springs.begin(), springs.end(),
        [&](const PairSpring& x, const PairSpring& y) { return order(x) < order(y); }
    );
    return springs;
}

void System::setPairSprings(const std::vector<PairSpring>& springs)
{
    saveSprings();
    particles_.clearGhosts();
    savedRowStart_.clear();
    savedSprings_.clear();
    restartSprings_.clear();
    dormantSprings_.clear();
    ParticleStore& p = particles_;
    std::fill(p.dormantContacts.begin(), p.dormantContacts.end(), 0);
    // Contacts of two sleeping particles are dormant, as saveSprings files
    // them, so a restarted run lists the same pairs as the one it continues.
    const IdIndex index = localIndexOfId();
    auto asleepIndex = [&](Label id)
    {
        const int found = index.find(id);
        return found >= 0 && sleep_.enabled && p.asleep[found] ? found : -1;
    };
    for (const PairSpring& s : springs)
    {
        const SpringKey key
        {
            s.idA, s.idB, s.relativeImage.x(), s.relativeImage.y(),
            s.relativeImage.z()
        };
        const int a = asleepIndex(s.idA), b = asleepIndex(s.idB);
        if (a >= 0 && b >= 0)
        {
            dormantSprings_.set(key, s.tangentialOverlap);
            ++p.dormantContacts[a];
            ++p.dormantContacts[b];
        }
        else
        {
            restartSprings_.set(key, s.tangentialOverlap);
        }
    }
    forcesValid_ = false;
}

std::vector<System::PairSpring> System::springsOf
(
    const std::vector<char>& flagged
) const
{
    const ParticleStore& p = particles_;
    Label maxId = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        maxId = std::max(maxId, p.id[i]);
    }
    std::vector<char> flaggedId(maxId + 1, 0);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        flaggedId[p.id[i]] = flagged[i];
    }
    auto involved = [&](const SpringKey& k)
    {
        return (k.a <= maxId && flaggedId[k.a]) || (k.b <= maxId && flaggedId[k.b]);
    };
    std::vector<PairSpring> springs;
    auto add = [&](const SpringKey& k, const Vec3& spring)
    {
        springs.push_back({k.a, k.b, ImageShift(k.cx, k.cy, k.cz), spring});
    };
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        const int row = p.springRow[i];
        if (row < 0 || std::size_t(row) + 1 >= savedRowStart_.size())
        {
            continue;
        }
        for (int e = savedRowStart_[row]; e < savedRowStart_[row + 1]; ++e)
        {
            if (involved(savedSprings_[e].key))
            {
                add(savedSprings_[e].key, savedSprings_[e].spring);
            }
        }
    }
    // The dormant store holds a whole resting bed's springs: it is read only
    // when a flagged particle has one (most that migrate or join a halo are
    // moving).
    bool anyDormant = false;
    for (std::size_t i = 0; i < p.nLocal && !anyDormant; ++i)
    {
        anyDormant = flagged[i] && p.dormantContacts[i] > 0;
    }
    for (const SpringTable* store : {&restartSprings_, &dormantSprings_})
    {
        if (store == &dormantSprings_ && !anyDormant)
        {
            continue;
        }
        store->forEach
        (
            [&](const SpringKey& k, const Vec3& spring)
            {
                if (involved(k))
                {
                    add(k, spring);
                }
            }
        );
    }
    return springs;
}

void System::addSprings(const std::vector<PairSpring>& springs)
{
    if (springs.empty())
    {
        return;
    }
    ParticleStore& p = particles_;
    const IdIndex index = localIndexOfId();
    for (const PairSpring& s : springs)
    {
        const int a = index.find(s.idA), b = index.find(s.idB);
        if (a < 0 || b < 0 || (p.isHalo(a) && p.isHalo(b)))
        {
            continue;   // not both here, or a pair no rank lists here
        }
        const SpringKey key
        {
            s.idA, s.idB, s.relativeImage.x(), s.relativeImage.y(),
            s.relativeImage.z()
        };
        const bool dormant = sleep_.enabled && p.asleep[a] && p.asleep[b];
        SpringTable& store = dormant ? dormantSprings_ : restartSprings_;
        if (store.find(key))
        {
            continue;
        }
        store.set(key, s.tangentialOverlap);
        if (dormant)
        {
            ++p.dormantContacts[a];
            ++p.dormantContacts[b];
        }
    }
}

IdIndex System::localIndexOfId() const
{
    IdIndex index(particles_.nLocal);
    for (std::size_t i = 0; i < particles_.nLocal; ++i)
    {
        index.insert(particles_.id[i], int(i));
    }
    return index;
}

} // namespace dem

namespace dem
{

void System::checkpoint()
{
    saveSprings();
    particles_.clearGhosts();
    nextSortStep_ = 0;          // as in a run restarted from here
}

void System::setLoads
(
    const std::vector<Vec3>& force,
    const std::vector<Vec3>& torque,
    const std::vector<Vec3>& rollingTorque,
    const std::vector<double>& rollingLimit
)
{
    particles_.clearGhosts();
    particles_.force = force;
    particles_.torque = torque;
    particles_.rollingTorque = rollingTorque;
    particles_.rollingLimit = rollingLimit;
    forcesValid_ = true;
}

} // namespace dem
