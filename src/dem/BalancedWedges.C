#include "BalancedWedges.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dem
{

std::vector<double> wedgeCuts
(
    const std::vector<double>& histogram,
    const std::vector<double>& shares,
    double sectorAngle
)
{
    const int nRanks = int(shares.size());
    const int nBins = int(histogram.size());
    double total = 0;
    for (const double w : histogram)
    {
        total += w;
    }
    std::vector<double> cuts(nRanks + 1, 0.0);
    cuts[nRanks] = sectorAngle;
    double wanted = 0;
    int bin = 0;
    double below = 0;           // weight of the bins before `bin`
    for (int r = 1; r < nRanks; ++r)
    {
        wanted += shares[r - 1];
        if (total <= 0)
        {
            cuts[r] = sectorAngle*r/nRanks;
            continue;
        }
        const double target = wanted*total;
        while (bin < nBins - 1 && below + histogram[bin] < target)
        {
            below += histogram[bin];
            ++bin;
        }
        const double inBin = histogram[bin] > 0
          ? std::clamp((target - below)/histogram[bin], 0.0, 1.0) : 0.0;
        cuts[r] = std::max(cuts[r - 1], sectorAngle*(bin + inBin)/nBins);
    }
    return cuts;
}

std::vector<double> balancedShares
(
    const std::vector<double>& current,
    const std::vector<double>& busy,
    const std::vector<double>& weight,
    const WedgeBalance& settings
)
{
    const std::size_t n = current.size();
    std::vector<double> target(n);
    double sum = 0;
    for (std::size_t r = 0; r < n; ++r)
    {
        if (busy[r] <= 0 || weight[r] <= 0)
        {
            return current;     // nothing to measure a cost by
        }
        // f_r ∝ 1/c_r with c_r = b_r/W_r
        target[r] = weight[r]/busy[r];
        sum += target[r];
    }
    // The relaxed shares sum to 1; those below the least share are lifted
    // to it, at the others' expense in proportion (again, should that take
    // one of them below).
    std::vector<double> shares(n);
    for (std::size_t r = 0; r < n; ++r)
    {
        shares[r] =
            current[r] + settings.relaxation*(target[r]/sum - current[r]);
    }
    const double least = settings.minShare/n;
    std::vector<char> lifted(n, 0);
    for (std::size_t pass = 0; pass < n; ++pass)
    {
        double liftedTotal = 0, rest = 0;
        for (std::size_t r = 0; r < n; ++r)
        {
            if (lifted[r])
            {
                liftedTotal += least;
            }
            else
            {
                rest += shares[r];
            }
        }
        bool changed = false;
        for (std::size_t r = 0; r < n; ++r)
        {
            shares[r] = lifted[r] ? least : shares[r]*(1 - liftedTotal)/rest;
            if (!lifted[r] && shares[r] < least)
            {
                lifted[r] = 1;
                changed = true;
            }
        }
        if (!changed)
        {
            break;
        }
    }
    return shares;
}

BalancedWedges::BalancedWedges
(
    const PeriodicBoundary& periodic,
    int rank,
    int nRanks,
    std::function<double()> busySeconds,
    const WedgeBalance& settings
)
:
    periodic_(periodic),
    rank_(rank),
    nRanks_(nRanks),
    busySeconds_(std::move(busySeconds)),
    settings_(settings),
    shares_(nRanks, 1.0/nRanks)
{
    if (periodic.kind() != PeriodicBoundary::Kind::rotational)
    {
        throw std::invalid_argument
        (
            "balanced wedges need a rotational periodic sector"
        );
    }
}

double BalancedWedges::sectorAzimuth(const Vec3& x) const
{
    const double sector = periodic_.sectorAngle();
    const double phi = periodic_.azimuth(x);    // in [0, 2 pi)
    if (phi < sector)
    {
        return phi;
    }
    return phi - sector < 2*pi - phi ? sector : 0.0;
}

int BalancedWedges::wedgeOf(const Vec3& x) const
{
    if (cuts_.empty())
    {
        throw std::logic_error("BalancedWedges: asked before its first update");
    }
    const double phi = sectorAzimuth(x);
    const auto above = std::upper_bound(cuts_.begin() + 1, cuts_.end() - 1, phi);
    return int(above - (cuts_.begin() + 1));
}

bool BalancedWedges::contains(const Vec3& x, Label)
{
    return wedgeOf(x) == rank_;
}

double BalancedWedges::ownedWeight(const System& system) const
{
    const ParticleStore& p = system.particles();
    double w = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (!p.isHalo(i))
        {
            w += weightOf(p, i);
        }
    }
    return w;
}

std::vector<double> BalancedWedges::histogram(const System& system) const
{
    const ParticleStore& p = system.particles();
    const double sector = periodic_.sectorAngle();
    std::vector<double> bins(settings_.nBins, 0.0);
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (!p.isHalo(i))
        {
            const double phi = sectorAzimuth(p.position[i]);
            const int bin = int(phi/sector*settings_.nBins);
            bins[std::min(bin, settings_.nBins - 1)] += weightOf(p, i);
        }
    }
    return bins;
}

void BalancedWedges::update(const System& system, Communicator& comm)
{
    if (cuts_.empty())
    {
        // The first cuts: equal weight (every rank may hold every particle
        // here, which scales the sum but not its fractions).
        std::vector<double> bins = histogram(system);
        comm.sum(bins);
        cuts_ = wedgeCuts(bins, shares_, periodic_.sectorAngle());
        busyAtMove_ = busySeconds_();
        return;
    }
    weightSum_ += ownedWeight(system);
    if (++updates_ < settings_.interval)
    {
        return;
    }
    // One sum: busy times, mean weights, then the histogram.
    const double busyNow = busySeconds_();
    std::vector<double> all(2*nRanks_, 0.0);
    all[rank_] = busyNow - busyAtMove_;
    all[nRanks_ + rank_] = weightSum_/updates_;
    const std::vector<double> bins = histogram(system);
    all.insert(all.end(), bins.begin(), bins.end());
    comm.sum(all);

    const std::vector<double> busy(all.begin(), all.begin() + nRanks_);
    const std::vector<double> weight
    (
        all.begin() + nRanks_, all.begin() + 2*nRanks_
    );
    shares_ = balancedShares(shares_, busy, weight, settings_);
    cuts_ = wedgeCuts
    (
        std::vector<double>(all.begin() + 2*nRanks_, all.end()),
        shares_,
        periodic_.sectorAngle()
    );
    ++nMoves_;
    updates_ = 0;
    weightSum_ = 0;
    busyAtMove_ = busyNow;
}

} // namespace dem
