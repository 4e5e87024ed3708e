#include "System.H"
#include "RankExchange.H"
#include "VelocityVerlet.H"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace dem
{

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
    list_(skin, timeStep)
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
    wallContacts_ = WallContacts(walls_.size());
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

void System::dropList()
{
    history_.save(list_, particles_, periodic_, sleeping_.enabled());
    particles_.clearGhosts();
}

void System::wakeAll()
{
    // The list is made anew with the woken particles' contacts, their
    // springs from the dormant store, and their loads before the next kick.
    if (sleeping_.enabled())
    {
        dropList();
        sleeping_.wakeAll(particles_);
        sleeping_.listMoving(particles_);
        forcesValid_ = false;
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
    dropList();
    particles_.addLocal
    (
        id, x, v, omega, radius, materials_.material(material).density,
        material, sizeClass
    );
    forcesValid_ = false;
}

void System::removeParticles(std::vector<std::size_t> indices, bool keepLoads)
{
    dropList();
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
    history_.endContactsOf(removedIds, particles_);
    forcesValid_ = forcesValid_ && keepLoads;
}

double System::maxRadius() const
{
    double r = 0;
    for (std::size_t i = 0; i < particles_.nLocal; ++i)
    {
        r = std::max(r, particles_.radius[i]);
    }
    return ranks_ ? ranks_->communicator().max(r) : r;
}

void System::wrapIntoDomain()
{
    // A particle wrapped across a periodic face turns its wall springs with
    // it.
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
}

void System::rebuild()
{
    dropList();
    wrapIntoDomain();

    ParticleStore& p = particles_;
    const double rMax = maxRadius();
    list_.setContactRange(rMax);
    if (ranks_)
    {
        ranks_->exchange(*this, list_.contactRange());
    }
    if (stepCount_ >= nextSortStep_)
    {
        sortByCell(p, list_.contactRange());
        nextSortStep_ = stepCount_ + sortIntervalSteps;
    }
    if (ranks_)
    {
        ranks_->indexHalo(p);
    }
    updateAxisCore(rMax);
    list_.chooseReach(p);
    periodic_.makeGhosts(p, list_.ghostMargins(rMax));
    if (!list_.build(p, periodic_, sleeping_.enabled(), rMax))
    {
        throw std::runtime_error
        (
            "DEM: a particle position is not finite at time "
          + std::to_string(time_) + " s (the step is unstable)"
        );
    }
    // Springs of contacts that existed before this rebuild: listed at the
    // last build, read from a restart file, or dormant until now.
    ListedPairs& pairs = list_.pairs();
    for (std::size_t q = 0; q < pairs.size(); ++q)
    {
        history_.recover(pairs, q, p, periodic_);
    }
    history_.endBuild();
    wallContacts_.findNearWalls(p, walls_, list_);
    sleeping_.listMoving(p);
}

void System::listWoken(const std::vector<int>& woken)
{
    if (!list_.valid())
    {
        return;
    }
    ListedPairs& pairs = list_.pairs();
    for (std::size_t q = list_.addWokenPairs(particles_, woken); q < pairs.size(); ++q)
    {
        history_.recover(pairs, q, particles_, periodic_);
    }
}

void System::step()
{
    // Decomposed, every rank rebuilds and recomputes when any must: a
    // particle inserted or removed on one changes the contacts of all.
    bool rebuildNow = !list_.valid(), recompute = !forcesValid_;
    if (ranks_)
    {
        // (summed: one round of messages for the two)
        std::vector<double> flags{double(rebuildNow), double(recompute)};
        ranks_->communicator().sum(flags);
        rebuildNow = flags[0] > 0;
        recompute = flags[1] > 0;
    }
    if (ranks_ && (rebuildNow || recompute))
    {
        // Forces now need the halo copies' full-step states (the step's
        // own update comes after the drift).
        std::vector<int> woken;
        ranks_->updateHalo(particles_, woken, false);
        if (!rebuildNow && sleeping_.enabled() && !woken.empty())
        {
            listWoken(woken);
        }
    }
    if (rebuildNow)
    {
        rebuild();
    }
    // (before the forces: the wall contacts are of the moving particles)
    sleeping_.updateMoving(particles_);
    if (recompute)
    {
        computeForces();
    }

    const double dt = timeStep_;
    ParticleStore& p = particles_;
    halfKick(p, sleeping_.moving(), 0.5*dt);
    drift(p, sleeping_.moving(), dt);
    // A halo copy's owner tests it on its own rank, a step earlier (the
    // copies here get the drift of a step only after this test).
    std::vector<int> wokenHalo;
    bool rebuildNeeded = list_.needsRebuild(p, sleeping_.moving());
    if (ranks_)
    {
        rebuildNeeded = ranks_->updateHalo(p, wokenHalo, rebuildNeeded);
    }
    if (rebuildNeeded)
    {
        rebuild();
    }
    else
    {
        periodic_.updateGhosts(p, sleeping_.enabled());
        if (sleeping_.enabled() && !wokenHalo.empty())
        {
            listWoken(wokenHalo);
        }
    }
    computeForces();
    halfKick(p, sleeping_.moving(), 0.5*dt);
    if (sleeping_.enabled())
    {
        wakeAndSleep();
    }

    ++stepCount_;
    time_ += dt;
}

void System::wakeAndSleep()
{
    std::vector<int> woken = sleeping_.wakeHit(particles_);
    if (!woken.empty())
    {
        listWoken(woken);
    }
    sleeping_.putQuietToSleep(particles_, std::move(woken));
}

void System::computeForces()
{
    // A sleeping particle keeps the zero load it fell asleep with: only the
    // moving particles, the halo copies and the ghosts are loaded.
    ParticleStore& p = particles_;
    auto clearLoad = [&](std::size_t i, const Vec3& force)
    {
        p.force[i] = force;
        p.torque[i].setZero();
        p.rollingTorque[i].setZero();
        p.rollingLimit[i] = 0;
    };
    for (const int i : sleeping_.moving())
    {
        clearLoad(i, p.mass[i]*gravity_);
    }
    for (const int i : sleeping_.halo())
    {
        clearLoad(i, p.mass[i]*gravity_);
    }
    for (std::size_t i = p.nLocal; i < p.size(); ++i)
    {
        clearLoad(i, Vec3::Zero());
    }
    if (sleeping_.enabled())
    {
        sleeping_.startContacts(p.nLocal);
    }
    pairForces();
    periodic_.foldGhostLoads(p, sleeping_.enabled());
    wallContacts_.addForces(p, walls_, materials_, list_, sleeping_, timeStep_);
    forcesValid_ = true;
}

void System::pairForces()
{
    ParticleStore& p = particles_;
    ListedPairs& pairs = list_.pairs();
    const bool sleeping = sleeping_.enabled();
    PairContactBlock& block = contactBlock_;
    const std::size_t nPair = pairs.size();
    if (apart_.size() < nPair)
    {
        apart_.resize(nPair);
    }
    std::size_t q = 0;
    while (q < nPair)
    {
        // The pairs to load of the next stretch of the list: touching, or
        // within the kick's reach of it. Branch-free: whether a listed pair
        // touches is close to a coin toss in a
        // packed bed, and a mispredicted branch per pair cost more than
        // its contact force.
        int nLoaded = 0, nApart = 0;
        for (; q < nPair && nLoaded < PairContactBlock::capacity; ++q)
        {
            const int i = pairs.i[q];
            const int j = pairs.j[q];
            if (sleeping && p.asleep[i] && p.asleep[j])
            {
                continue;
            }
            // Loaded once the kick's window reaches contact (HertzMindlin.H):
            // |d| < Ri + Rj + s, s = dt/2 |vi - vj|, tested without a root
            // as |d|^2 - (Ri + Rj)^2 - s^2 < 2 (Ri + Rj) s.
            const double radiusSum = p.radius[i] + p.radius[j];
            const double reach2 = 0.25*timeStep_*timeStep_
               *(p.velocity[i] - p.velocity[j]).squaredNorm();
            const double excess =
                (p.position[i] - p.position[j]).squaredNorm()
              - radiusSum*radiusSum - reach2;
            const bool loaded = excess < 0
             || excess*excess < 4*radiusSum*radiusSum*reach2;
            block.pair[nLoaded] = int(q);
            nLoaded += loaded;
            apart_[nApart] = int(q);
            nApart += !loaded;
        }
        for (int a = 0; a < nApart; ++a)
        {
            pairs.spring[apart_[a]].setZero();
        }

        block.size = nLoaded;
        for (int c = 0; c < nLoaded; ++c)
        {
            const int pq = block.pair[c];
            const int i = pairs.i[pq];
            const int j = pairs.j[pq];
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
            block.spring.set(c, pairs.spring[pq]);
            block.setCoefficients
            (
                c, materials_.pair(p.material[i], p.material[j])
            );
        }

        block.evaluate(timeStep_);

        for (int c = 0; c < block.size; ++c)
        {
            const int pq = block.pair[c];
            const int i = pairs.i[pq];
            const int j = pairs.j[pq];
            pairs.spring[pq] = block.spring[c].vec();
            // (a pair damped before it overlaps is not yet a contact for
            // the sleeping rules)
            const double radiusSum = block.radiusI[c] + block.radiusJ[c];
            if (sleeping && block.distance2[c] < radiusSum*radiusSum)
            {
                sleeping_.noteContact(p, i, j, block.contactSpeed2[c]);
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
            if (pairs.reaction[pq] && !(sleeping && p.asleep[j]))
            {
                p.force[j] -= force;
                p.torque[j] += block.torqueOnJ[c].vec();
                p.rollingTorque[j] -= rollingTorque;
                p.rollingLimit[j] += rollingLimit;
            }
        }
    }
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
    const ListedPairs& pairs = list_.pairs();
    for (std::size_t q = 0; q < pairs.size(); ++q)
    {
        const int i = pairs.i[q], j = pairs.j[q];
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
                        p.material[i], walls_.materialMeeting(w, p.material[i])
                    ).effectiveYoungs,
                    p.radius[i], t.overlap
                );
            }
        }
    }
    return energy;
}

std::vector<Vec3> System::wallLoads() const
{
    std::vector<Vec3> load = wallContacts_.wallForces();
    if (sleeping_.enabled())
    {
        const ParticleStore& p = particles_;
        std::vector<char> resting(p.nLocal, 1);
        for (const int i : sleeping_.moving())
        {
            resting[i] = 0;
        }
        for (const int i : sleeping_.halo())
        {
            resting[i] = 0;
        }
        wallContacts_.addRestingLoads
        (
            p, walls_, materials_, resting, timeStep_, load
        );
    }
    return load;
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

std::vector<PairSpring> System::pairSprings() const
{
    return history_.all
    (
        list_.valid() ? &list_.pairs() : nullptr, particles_, periodic_
    );
}

void System::setPairSprings(const std::vector<PairSpring>& springs)
{
    dropList();
    history_.set(springs, particles_, sleeping_.enabled());
    forcesValid_ = false;
}

void System::checkpoint()
{
    dropList();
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
