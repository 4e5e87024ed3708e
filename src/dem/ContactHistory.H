// The contact history of the particle-particle contacts: where a contact's
// tangential spring lives while it is not in the neighbour list
// (NeighbourList.H carries the springs of the listed pairs from step to
// step; the wall contacts keep theirs in ParticleStore::wallHistory).
//
// A spring is known by its contact's key: the two ids (smaller first) and
// the periodic image of the first relative to the second, and stored as
// the overlap of the first relative to the second in its unwrapped frame,
// so it survives re-sorting, wrapping across a periodic face, migration to
// another rank and a restart file. Three stores hold springs between two
// steps that see the list:
//   saved    at a rebuild, in rows (one per particle A of a pair,
//            ParticleStore::springRow), where the next build finds each
//            among A's few contacts without hashing;
//   restart  read from a restart file or brought by another rank, by key,
//            until the next build;
//   dormant  contacts between two sleeping particles, not listed (their
//            forces are not evaluated) until one of them wakes; each
//            particle counts its dormant contacts
//            (ParticleStore::dormantContacts) so the store is searched
//            only when both may have one.
#pragma once

#include "IdIndex.H"
#include "NeighbourList.H"
#include "ParticleStore.H"
#include "PeriodicBoundary.H"
#include "SpringTable.H"

#include <unordered_set>
#include <vector>

namespace dem
{

// A tangential spring by its contact's key, as restart files and messages
// between ranks carry it.
struct PairSpring
{
    Label idA;              // the smaller id
    Label idB;
    ImageShift relativeImage;
    Vec3 tangentialOverlap; // of A relative to B, in A's unwrapped frame
};

class ContactHistory
{
public:
    // Moves the springs of the listed pairs into the saved rows, or into
    // the dormant store for two sleeping particles, and empties the list.
    void save(NeighbourList& list, ParticleStore& p, const PeriodicBoundary& periodic, bool sleeping);

    // Gives listed pair q its spring from before the build, if any store
    // holds one (a dormant spring leaves its store).
    void recover(ListedPairs& pairs, std::size_t q, ParticleStore& p, const PeriodicBoundary& periodic);
    // After a build has recovered its springs: the saved and restart
    // springs not recovered belong to contacts that ended.
    void endBuild();

    // The dormant contacts of removed particles end; their partners count
    // one fewer.
    void endContactsOf(const std::unordered_set<Label>& removedIds, ParticleStore& p);

    // Every spring, sorted by key: the stores', and those of the list
    // unless it is null.
    std::vector<PairSpring> all(const ListedPairs* listed, const ParticleStore& p, const PeriodicBoundary& periodic) const;
    // Replaces every store's springs (a restart file's; the list must be
    // empty): contacts of two sleeping particles go dormant, as save files
    // them, so a restarted run lists the same pairs as the one it continues.
    void set(const std::vector<PairSpring>& springs, ParticleStore& p, bool sleeping);
    // The springs of every contact of a flagged local particle (by index),
    // while the list is empty for a rebuild.
    std::vector<PairSpring> of(const std::vector<char>& flagged, const ParticleStore& p) const;
    // Springs brought from another rank for pairs of two local particles,
    // those not known here already.
    void add(const std::vector<PairSpring>& springs, ParticleStore& p, bool sleeping);

private:
    struct SavedSpring
    {
        SpringKey key;
        Vec3 spring;
    };
    std::vector<int> savedRowStart_;
    std::vector<SavedSpring> saved_;
    SpringTable restart_;
    SpringTable dormant_;
};

// The key of the contact of listed pair (i, j), and whether i is its A side.
SpringKey contactKey(const ParticleStore& p, const PeriodicBoundary& periodic, int i, int j, bool& iIsA);

IdIndex localIndexOfId(const ParticleStore& p);

} // namespace dem
