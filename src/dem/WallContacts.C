#include "WallContacts.H"
#include "HertzMindlin.H"

#include <algorithm>

namespace dem
{

namespace
{

// A touch whose normal turned by more than this (60 degrees) is a new contact.
constexpr double sameWallContactCosine = 0.5;

// Particle i touching a wall (walls do not move).
ContactKinematics wallKinematics(const ParticleStore& p, int i, const WallTouch& t)
{
    const double ri = p.radius[i];
    ContactKinematics k;
    k.normal = Plain3(t.normal);
    k.overlap = t.overlap;
    k.effectiveRadius = ri;
    k.effectiveMass = p.mass[i];
    k.armI = ri;
    k.armJ = 0;
    k.rollingArm = ri;
    k.contactVelocity = Plain3(p.velocity[i] - ri*p.angularVelocity[i].cross(t.normal));
    k.relativeSpin = Plain3(p.angularVelocity[i]);
    return k;
}

const PairCoefficients& wallPair
(
    const MaterialTable& materials, const WallSet& walls, int wall, int material
)
{
    return materials.pair(material, walls.materialMeeting(wall, material));
}

} // namespace

void WallContacts::findNearWalls
(
    const ParticleStore& p, const WallSet& walls, const NeighbourList& list
)
{
    begin_.assign(p.nLocal, unsearched);
    end_.assign(p.nLocal, unsearched);
    nearWall_.clear();
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (!list.asleepAtBuild(i))
        {
            findNearWallsOf(i, p, walls, list);
        }
    }
}

void WallContacts::findNearWallsOf
(
    std::size_t i, const ParticleStore& p, const WallSet& walls,
    const NeighbourList& list
)
{
    // Within reach before the next build, when the particle has moved its
    // reach at most since the build (a woken one has not moved yet).
    begin_[i] = int(nearWall_.size());
    for (int w = 0; w < walls.size(); ++w)
    {
        if (walls.gap(w, p.position[i], p.radius[i]) < list.reach(i))
        {
            nearWall_.push_back(w);
        }
    }
    end_[i] = int(nearWall_.size());
}

int WallContacts::continuedSlot
(
    const WallContactHistory& h, int wall, const Vec3& normal, const bool* used
)
{
    int slot = -1;
    double best = sameWallContactCosine;
    for (int s = 0; s < WallContactHistory::nSlots; ++s)
    {
        if (h.wall[s] == wall && !used[s])
        {
            const double c = h.normal[s].dot(normal);
            if (c > best)
            {
                best = c;
                slot = s;
            }
        }
    }
    return slot;
}

void WallContacts::matchSlots(WallContactHistory& h)
{
    // This step's touches take last step's springs, then new touches the
    // free slots; springs not matched are forgotten.
    bool used[WallContactHistory::nSlots] = {};
    for (Touch& t : touches_)
    {
        t.slot = continuedSlot(h, t.wall, t.touch.normal, used);
        if (t.slot >= 0)
        {
            used[t.slot] = true;
        }
    }
    for (Touch& t : touches_)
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
}

void WallContacts::addForces
(
    ParticleStore& p,
    const WallSet& walls,
    const MaterialTable& materials,
    const NeighbourList& list,
    Sleeping& sleeping,
    double dt
)
{
    for (Vec3& f : wallForce_)
    {
        f.setZero();
    }
    for (const int i : sleeping.moving())
    {
        if (begin_[i] == unsearched)
        {
            findNearWallsOf(i, p, walls, list);
        }
        if (begin_[i] == end_[i])
        {
            continue;
        }
        // Loaded once the kick's window reaches the wall (HertzMindlin.H):
        // the touches of a sphere larger by dt/2 |v|, their overlaps less it
        // (for a mesh at most up to the radius its bins were made for).
        touches_.clear();
        const double windowReach = 0.5*dt*p.velocity[i].norm();
        for (int q = begin_[i]; q < end_[i]; ++q)
        {
            const int w = nearWall_[q];
            const double reach = std::min
            (
                windowReach, walls.largestTouchRadius(w) - p.radius[i]
            );
            found_.clear();
            walls.findTouches(w, p.position[i], p.radius[i] + reach, found_);
            for (WallTouch& t : found_)
            {
                t.overlap -= reach;
                touches_.push_back({w, t, -1});
            }
        }
        WallContactHistory& h = p.wallHistory[i];
        matchSlots(h);

        for (const Touch& t : touches_)
        {
            const ContactKinematics k = wallKinematics(p, i, t.touch);
            Plain3 spring = t.slot >= 0
              ? Plain3(h.tangentialOverlap[t.slot]) : Plain3::zero();
            if (t.slot >= 0)
            {
                h.normal[t.slot] = t.touch.normal;
            }
            ContactLoad load;
            hertzMindlin(wallPair(materials, walls, t.wall, p.material[i]), k, dt, spring, load);
            if (t.slot >= 0)
            {
                h.tangentialOverlap[t.slot] = spring.vec();
            }
            // (a wall damped before it is touched is not yet a contact for
            // the sleeping rules)
            if (sleeping.enabled() && t.touch.overlap > 0)
            {
                sleeping.noteWallContact(i);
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

void WallContacts::addRestingLoads
(
    const ParticleStore& p,
    const WallSet& walls,
    const MaterialTable& materials,
    const std::vector<char>& resting,
    double dt,
    std::vector<Vec3>& load
) const
{
    std::vector<WallTouch> found;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        if (!resting[i])
        {
            continue;
        }
        const WallContactHistory& h = p.wallHistory[i];
        bool used[WallContactHistory::nSlots] = {};
        for (int w = 0; w < walls.size(); ++w)
        {
            found.clear();
            walls.findTouches(w, p.position[i], p.radius[i], found);
            for (const WallTouch& t : found)
            {
                const int slot = continuedSlot(h, w, t.normal, used);
                if (slot >= 0)
                {
                    used[slot] = true;
                }
                // (a sleeping particle is at rest: no damping, no spring
                // increment)
                Plain3 spring = slot >= 0
                  ? Plain3(h.tangentialOverlap[slot]) : Plain3::zero();
                ContactLoad contact;
                hertzMindlin
                (
                    wallPair(materials, walls, w, p.material[i]),
                    wallKinematics(p, int(i), t), dt, spring, contact
                );
                load[w] -= contact.forceOnI.vec();
            }
        }
    }
}

} // namespace dem
