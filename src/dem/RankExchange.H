// What a System asks of the other ranks of a decomposed run, and all it
// knows of the decomposition (Decomposition.H implements it): sums and
// maxima over the ranks, the migration and halo exchange of a rebuild, and
// the halo states after each drift.
#pragma once

#include "Communicator.H"
#include "ParticleStore.H"

#include <vector>

namespace dem
{

class System;

class RankExchange
{
public:
    virtual ~RankExchange() = default;

    virtual Communicator& communicator() = 0;

    // At a rebuild, after the owned particles are wrapped into the domain:
    // migrations and the halo made anew (contactRange: 2 rMax + skin).
    virtual void exchange(System& system, double contactRange) = 0;

    // After the rebuild has (re)sorted the particles.
    virtual void indexHalo(const ParticleStore& p) = 0;

    // After the drift: owners' states to their halo copies, appending the
    // copies woken since the last call to `woken`. Takes this rank's need
    // of a rebuild and returns whether any rank needs one.
    virtual bool updateHalo(ParticleStore& p, std::vector<int>& woken, bool rebuild) = 0;
};

} // namespace dem
