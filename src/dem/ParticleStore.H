// Particle storage laid out for speed: one array per quantity (structure of
// arrays), so the contact and integration loops stream through memory.
//
// Indices [0, nLocal) are the local particles; [nLocal, size()) are ghost
// images of local particles across periodic boundaries, rebuilt with the
// neighbour list and never integrated. In a decomposed run (Decomposition.H)
// some local particles are halo copies of particles another rank owns: they
// are partners in contacts but neither integrated nor reported here.
#pragma once

#include "Communicator.H"
#include "IdIndex.H"
#include "Types.H"

#include <Eigen/Core>
#include <vector>

namespace dem
{

using ImageShift = Eigen::Vector3i;   // periodic image counter, see
                                      // PeriodicBoundary.H

// Tangential springs of a particle's wall contacts, kept from step to step.
// A contact is recognised again by its wall and its normal (a particle
// sliding from one facet of a flat wall to the next keeps its spring).
// More simultaneous wall contacts than slots (deep corners) restart their
// springs each step.
struct WallContactHistory
{
    static constexpr int nSlots = 4;
    int wall[nSlots] = {-1, -1, -1, -1};
    Vec3 normal[nSlots];
    Vec3 tangentialOverlap[nSlots];
};

struct ParticleStore
{
    // Per particle, local and ghost
    std::vector<Vec3> position;
    std::vector<Vec3> velocity;
    std::vector<Vec3> angularVelocity;
    std::vector<Vec3> force;
    std::vector<Vec3> torque;
    std::vector<Vec3> rollingTorque;    // rolling friction, kept apart
    std::vector<double> rollingLimit;   // sum of mu_r |Fn| Rr of contacts
    std::vector<double> radius;
    std::vector<double> mass;
    std::vector<double> inertia;        // 2/5 m r^2 (solid sphere)
    std::vector<int> material;
    std::vector<int> sizeClass;
    std::vector<Label> id;
    // Resting particles that are not integrated (Sleeping.H);
    // ghosts carry their owner's flag.
    std::vector<char> asleep;

    // Local particles only: how many times each crossed a periodic boundary
    // (the transform that maps its stored position to its unwrapped one).
    std::vector<ImageShift> image;
    std::vector<WallContactHistory> wallHistory;
    std::vector<int> quietSteps;        // consecutive steps at rest
    // Force from outside the DEM (the gas: drag and pressure gradient, set
    // by the coupled solver once per CFD step), added to gravity and the
    // contacts in every half kick (VelocityVerlet.H); zero unless a caller sets
    // it. A sleeping particle stays asleep whatever its external force.
    std::vector<Vec3> externalForce;
    // Neighbour-list bookkeeping of System, moved with the particles when
    // they are re-sorted: the row of the particle's saved springs at the
    // last rebuild (-1: none), and how many of its contacts are dormant.
    std::vector<int> springRow;
    std::vector<int> dormantContacts;
    // The rank that owns a halo copy; -1 for a particle owned here.
    std::vector<int> haloOwner;

    // Ghosts only, indexed from 0 at nLocal: owner's index and the transform
    // that maps the owner onto the ghost.
    std::vector<int> ghostOwner;
    std::vector<int> ghostTransform;

    std::size_t nLocal = 0;

    // Applies f(array) to the per-particle arrays: all of them, or with
    // onlyWithGhosts those that hold ghosts as well as local particles.
    template<class F>
    void forEachArray(bool onlyWithGhosts, F&& f)
    {
        f(position); f(velocity); f(angularVelocity); f(force); f(torque);
        f(rollingTorque); f(rollingLimit); f(radius); f(mass); f(inertia);
        f(material); f(sizeClass); f(id); f(asleep);
        if (!onlyWithGhosts)
        {
            f(image); f(wallHistory); f(quietSteps); f(externalForce);
            f(springRow); f(dormantContacts); f(haloOwner);
        }
    }

    bool isHalo(std::size_t i) const { return haloOwner[i] >= 0; }
    // Local particles owned here (all of them unless decomposed).
    std::size_t nOwned() const;

    // Appends local particle i's whole state to out (the neighbour-list
    // bookkeeping and the halo owner excepted).
    void packLocal(std::size_t i, ByteWriter& out);
    // Appends a local particle from what packLocal wrote, as a halo copy
    // owned by `owner` (-1: owned here), or, if `copies` (id to index)
    // holds its id, puts it in that particle's place.
    void unpackLocal
    (
        ByteReader& in,
        int owner,
        const IdIndex& copies
    );

    std::size_t size() const { return position.size(); }
    std::size_t nGhost() const { return size() - nLocal; }
    bool isGhost(std::size_t i) const { return i >= nLocal; }
    // The local particle a ghost copies (a local particle: itself).
    int ownerOf(int i) const
    {
        return isGhost(i) ? ghostOwner[i - nLocal] : i;
    }

    // Appends a local particle (only while there are no ghosts).
    void addLocal
    (
        Label particleId,
        const Vec3& x,
        const Vec3& v,
        const Vec3& omega,
        double r,
        double density,
        int materialIndex,
        int sizeClassIndex
    );

    // Removes local particle i by moving the last local particle into its
    // slot (only while there are no ghosts).
    void removeLocal(std::size_t i);

    // Reorders the local particles: new index k holds old index order[k]
    // (only while there are no ghosts).
    void permuteLocal(const std::vector<int>& order);

    // Drops every ghost.
    void clearGhosts();

    // Appends a ghost copy of local particle `owner` at x, v, omega.
    void addGhost
    (
        std::size_t owner,
        int transform,
        const Vec3& x,
        const Vec3& v,
        const Vec3& omega
    );

    // Total mass and kinetic energy (translational + rotational) of the
    // particles owned here.
    double totalMass() const;
    double kineticEnergy() const;
};

} // namespace dem
