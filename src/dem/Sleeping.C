#include "Sleeping.H"

#include <algorithm>

namespace dem
{

std::size_t Sleeping::nAsleep(const ParticleStore& p) const
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        n += asleep(p, i) && !p.isHalo(i);
    }
    return n;
}

void Sleeping::listMoving(const ParticleStore& p)
{
    moving_.clear();
    halo_.clear();
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (p.isHalo(i))
        {
            halo_.push_back(int(i));
        }
        else if (!asleep(p, i))
        {
            moving_.push_back(int(i));
        }
    }
    wokenLastStep_.clear();
    someFellAsleep_ = false;
}

void Sleeping::updateMoving(const ParticleStore& p)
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
                [&](int i) { return p.asleep[i] != 0; }
            ),
            moving_.end()
        );
    }
    wokenLastStep_.clear();
    someFellAsleep_ = false;
}

void Sleeping::startContacts(std::size_t nLocal)
{
    touching_.assign(nLocal, 0);
    wakeRequests_.clear();
}

namespace
{

void clearLoad(ParticleStore& p, int i)
{
    p.force[i].setZero();
    p.torque[i].setZero();
    p.rollingTorque[i].setZero();
    p.rollingLimit[i] = 0;
}

} // namespace

std::vector<int> Sleeping::wakeHit(ParticleStore& p)
{
    // Woken particles restart from rest: the first half kick of the next
    // step must not use this step's incomplete load. Halo copies follow
    // their owners (Decomposition::updateHalo).
    std::vector<int> woken;
    for (const int i : wakeRequests_)
    {
        if (p.asleep[i] && !p.isHalo(i))
        {
            woken.push_back(i);
            p.asleep[i] = 0;
            p.quietSteps[i] = 0;
            clearLoad(p, i);
        }
    }
    return woken;
}

std::size_t Sleeping::wakeAll(ParticleStore& p)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (asleep(p, i) && !p.isHalo(i))
        {
            p.asleep[i] = 0;
            p.quietSteps[i] = 0;
            clearLoad(p, int(i));
            ++n;
        }
    }
    return n;
}

void Sleeping::putQuietToSleep(ParticleStore& p, std::vector<int> woken)
{
    const double limit2 = settings_.speed*settings_.speed;
    auto mayFallAsleep = [&](const int i)
    {
        const double r = p.radius[i];
        const bool quiet = touching_[i]
         && p.velocity[i].squaredNorm() < limit2
         && p.angularVelocity[i].squaredNorm()*r*r < limit2;
        if (!quiet)
        {
            p.quietSteps[i] = 0;
        }
        else if (++p.quietSteps[i] >= settings_.steps)
        {
            // (it carries no load while asleep, and restarts from rest)
            p.asleep[i] = 1;
            p.velocity[i].setZero();
            p.angularVelocity[i].setZero();
            clearLoad(p, i);
            someFellAsleep_ = true;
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

} // namespace dem
