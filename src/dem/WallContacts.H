// The particle-wall contacts of a DEM system: which walls each particle may
// touch before the next neighbour-list build, and each step's contact
// forces with their tangential springs (doc/theory.md §2 contact law).
//
// A particle's wall contacts keep their springs in its wall history
// (ParticleStore::wallHistory, a few slots): a touch is the same contact as
// last step's if it is on the same wall and its normal turned by less than
// 60 degrees (it slid onto a neighbouring facet, or rolled over an edge); a
// larger turn is a new contact, a slot not matched is freed.
//
// The walls near a particle are those within its reach (NeighbourList.H) at
// the build. A particle asleep at the build cannot reach a wall before it
// wakes: its walls are found when it first moves, so a build costs nothing
// for a resting bed.
#pragma once

#include "Material.H"
#include "NeighbourList.H"
#include "ParticleStore.H"
#include "Sleeping.H"
#include "WallSet.H"
#include "WallTouch.H"

#include <vector>

namespace dem
{

class WallContacts
{
public:
    explicit WallContacts(int nWalls = 0)
    :
        wallForce_(nWalls, Vec3::Zero())
    {}

    // After a neighbour-list build.
    void findNearWalls(const ParticleStore& p, const WallSet& walls, const NeighbourList& list);

    // Adds the wall contacts' loads to the moving particles (noting each
    // touch when sleeping is on).
    void addForces
    (
        ParticleStore& p,
        const WallSet& walls,
        const MaterialTable& materials,
        const NeighbourList& list,
        Sleeping& sleeping,
        double dt
    );

    // Total force of the moving particles on each wall in the last
    // evaluation.
    const std::vector<Vec3>& wallForces() const { return wallForce_; }

    // Adds to `load` (per wall) the force each flagged local particle puts
    // on the walls as it rests: the elastic normal force of its overlap
    // and its stored tangential spring, capped by friction; no damping, as
    // it does not move. For the sleeping particles, whose contacts are not
    // evaluated. Taken over a step dt as a moving particle's are (the
    // relaxed damping of HertzMindlin.H softens a resting contact's force
    // by phi(X): a sleeper carries what it carried when it fell asleep).
    void addRestingLoads
    (
        const ParticleStore& p,
        const WallSet& walls,
        const MaterialTable& materials,
        const std::vector<char>& resting,
        double dt,
        std::vector<Vec3>& load
    ) const;

private:
    // Walls of local particle i: nearWall_[begin_[i] .. end_[i]),
    // `unsearched` until it first moves if it was asleep at the build.
    static constexpr int unsearched = -1;
    std::vector<int> begin_;
    std::vector<int> end_;
    std::vector<int> nearWall_;
    void findNearWallsOf(std::size_t i, const ParticleStore& p, const WallSet& walls, const NeighbourList& list);

    struct Touch
    {
        int wall;
        WallTouch touch;
        int slot;
    };
    std::vector<Touch> touches_;        // scratch: one particle's touches
    std::vector<WallTouch> found_;      // scratch: on one wall
    // Gives the touches their history slots.
    void matchSlots(WallContactHistory& h);
    // The slot of h that a touch of `wall` with `normal` continues (-1:
    // none), among those not `used`.
    static int continuedSlot(const WallContactHistory& h, int wall, const Vec3& normal, const bool* used);

    std::vector<Vec3> wallForce_;
};

} // namespace dem
