// Ownership by azimuthal wedges whose cuts follow the measured load, for
// DEM-only runs of a rotational sector (Decomposition.H; doc/theory.md §1, parallel
// runs).
//
// Rank r owns the particles whose azimuth phi about the sector's axis
// (PeriodicBoundary) lies in [cut_r, cut_r+1), cut_0 = 0 and cut_N the
// sector angle; a particle not yet wrapped back into the sector belongs to
// the wedge at the nearer face.
//
// Why the cuts move: a charge piles a heap where the stream lands, its
// surface avalanches, and the resting bed sleeps, so the work moves about
// the sector during the run; and the cores of a machine need not be equally
// fast. Fixed cuts leave one rank waiting for the other (a charge on the
// tutorial's mesh wedges waited up to 37% of its time).
//
// How: every `interval` updates (one per neighbour-list build) each rank
// takes its busy time b_r over the interval (wall time less the time in
// collective operations, which is mostly waiting for the others) and the
// weight it owned, W_r, averaged over the interval's updates, with
// w = 1 for an awake particle and w_s (sleepingWeight) for a resting one
// (it is only binned at list builds). Its cost per weight is c_r = b_r/W_r;
// the shares that equalise the predicted busy times are f_r ∝ 1/c_r. The
// new shares go half-way from the old ones (measurement noise; a moving
// load), are kept at or above minShare/N each, and become cuts at the
// cumulative weight fractions of a histogram of w over phi (nBins bins,
// summed over the ranks, linear within a bin). The first cuts, before any
// time is measured, split the weight equally.
//
// The trajectories do not depend on the cuts (every particle sees the
// contacts it has serially, Decomposition.H): only the summation order, and
// so the round-off, does.
#pragma once

#include "Decomposition.H"
#include "PeriodicBoundary.H"

#include <functional>
#include <vector>

namespace dem
{

struct WedgeBalance
{
    int interval = 20;              // neighbour-list builds between moves
    double sleepingWeight = 0.05;   // w_s, an awake particle weighing 1
    double relaxation = 0.5;        // fraction of the way to the new shares
    double minShare = 0.1;          // times 1/N, the least share of a rank
    int nBins = 720;
};

// The cuts that give rank r the fraction shares[r] of the weight in
// histogram (bins of equal width over [0, sectorAngle)); N + 1 values,
// from 0 to sectorAngle. Equal shares of an empty histogram: equal angles.
std::vector<double> wedgeCuts
(
    const std::vector<double>& histogram,
    const std::vector<double>& shares,
    double sectorAngle
);

// The shares that equalise the ranks' busy times predicted from the last
// interval (busy[r] seconds with mean weight weight[r]), relaxed from
// `current` and bounded below (WedgeBalance). Unchanged if a rank had no
// weight or no busy time to measure.
std::vector<double> balancedShares
(
    const std::vector<double>& current,
    const std::vector<double>& busy,
    const std::vector<double>& weight,
    const WedgeBalance& settings
);

class BalancedWedges : public Partition
{
public:
    // busySeconds: this rank's busy time so far (wall time less the time
    // in collective operations).
    BalancedWedges
    (
        const PeriodicBoundary& periodic,
        int rank,
        int nRanks,
        std::function<double()> busySeconds,
        const WedgeBalance& settings = WedgeBalance()
    );

    bool contains(const Vec3& x, Label id) override;
    void update(const System& system, Communicator& comm) override;

    // The current cuts [rad], N + 1 values from 0 to the sector angle.
    const std::vector<double>& cuts() const { return cuts_; }
    const std::vector<double>& shares() const { return shares_; }
    // How many times the cuts moved after the first.
    int nMoves() const { return nMoves_; }

private:
    const PeriodicBoundary& periodic_;
    const int rank_;
    const int nRanks_;
    std::function<double()> busySeconds_;
    const WedgeBalance settings_;

    std::vector<double> cuts_;
    std::vector<double> shares_;
    int updates_ = 0;               // since the last move
    double weightSum_ = 0;          // of the owned weight at each update
    double busyAtMove_ = 0;
    int nMoves_ = 0;

    // x's azimuth in [0, sectorAngle]: outside the sector (not yet
    // wrapped), that of the nearer face.
    double sectorAzimuth(const Vec3& x) const;
    int wedgeOf(const Vec3& x) const;
    double weightOf(const ParticleStore& p, std::size_t i) const
    {
        return p.asleep[i] ? settings_.sleepingWeight : 1.0;
    }
    double ownedWeight(const System& system) const;
    // Each owned particle's weight binned by azimuth (no sum over ranks).
    std::vector<double> histogram(const System& system) const;
};

} // namespace dem
