// Sleeping (off by default; doc/theory.md §7, "skip what a scene does not
// need"), and the list of the particles a step moves.
//
// A particle that has touched something and moved slower than `speed` (its
// centre and its surface spin) for `steps` steps in a row falls asleep: it
// is no longer integrated nor loaded (its load is zero, as its state file
// shows; nor are its periodic ghosts moved or folded), and contacts
// between two sleeping particles are dormant (NeighbourList.H,
// ContactHistory.H), so a resting bed costs no work in a step. A contact of
// a sleeping particle with an awake one whose contact point moves faster
// than `wakeSpeed` wakes it at the end of the step; it restarts from rest.
// A sink that opens wakes every particle (Simulation.C): what it takes away
// the particles below no longer carry, and asleep they would keep the
// overlaps of their former load.
//
// The moving particles (the owned ones awake at the start of a step; halo
// copies of a decomposed run are listed apart) are kept from step to step,
// so the loops of a step (the kicks, the drift, the rebuild and sleep
// tests, the wall contacts) run over them rather than over a resting bed.
// Those that fell asleep at the end of a step leave the list, and those
// woken then join, at the start of the next; it is listed anew from the
// flags after a rebuild (which renumbers the particles).
#pragma once

#include "ParticleStore.H"

#include <vector>

namespace dem
{

struct SleepSettings
{
    bool enabled = false;
    double speed = 1e-4;        // m/s
    int steps = 2000;
    double wakeSpeed = 1e-3;    // m/s
};

class Sleeping
{
public:
    const SleepSettings& settings() const { return settings_; }
    bool enabled() const { return settings_.enabled; }
    void setSettings(const SleepSettings& s) { settings_ = s; }

    // Whether local particle i is asleep (never with sleeping off: flags
    // read from a state file then mean nothing).
    bool asleep(const ParticleStore& p, std::size_t i) const
    {
        return settings_.enabled && p.asleep[i];
    }
    // Owned particles asleep.
    std::size_t nAsleep(const ParticleStore& p) const;

    // The moving particles and the halo copies, ascending local indices.
    const std::vector<int>& moving() const { return moving_; }
    const std::vector<int>& halo() const { return halo_; }
    // Lists them anew from the flags.
    void listMoving(const ParticleStore& p);
    // At the start of a step: those woken at the end of the last join,
    // those that fell asleep leave.
    void updateMoving(const ParticleStore& p);

    // Contacts of a force evaluation (with sleeping on): started, then
    // noted one by one (contactSpeed2: the squared speed of the contact
    // point; inline: it runs for every touching pair).
    void startContacts(std::size_t nLocal);
    void noteContact(const ParticleStore& p, int i, int j, double contactSpeed2)
    {
        const int ownerJ = p.ownerOf(j);
        touching_[i] = 1;
        touching_[ownerJ] = 1;
        const double wake = settings_.wakeSpeed;
        if (p.asleep[i] != p.asleep[ownerJ] && contactSpeed2 > wake*wake)
        {
            wakeRequests_.push_back(p.asleep[i] ? i : ownerJ);
        }
    }
    void noteWallContact(int i) { touching_[i] = 1; }

    // At the end of a step, in this order: wakes the particles hit fast
    // enough (their loads zeroed: they restart from rest) and returns them
    // in the order they were hit; then, once their contacts are listed, puts the moving and
    // the woken particles that have been quiet long enough to sleep.
    std::vector<int> wakeHit(ParticleStore& p);
    // Wakes every owned sleeping particle (their loads zeroed); returns
    // how many.
    std::size_t wakeAll(ParticleStore& p);
    void putQuietToSleep(ParticleStore& p, std::vector<int> woken);

private:
    SleepSettings settings_;
    std::vector<int> moving_;
    std::vector<int> halo_;
    std::vector<int> wokenLastStep_;    // local indices, ascending
    bool someFellAsleep_ = false;
    std::vector<char> touching_;        // local: had a contact this step
    std::vector<int> wakeRequests_;     // local indices
};

} // namespace dem
