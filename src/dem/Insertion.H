// Insertion of particles at a mass flow rate (doc/theory.md §4: 0.14 kg/s of the
// 5/8/11 mm mix through the inner pipe; bed generation by pouring).
//
// The size mix is given by mass fractions. The inserter keeps the inserted
// mass of each class on its share of the target: each new particle is of
// the class furthest below f_c * M(t), and particles are added while the
// total stays within half a particle of M(t) = rate * (t - start). Each is
// placed at a random point of the region (wholly inside it), rejected if it
// lies outside the periodic domain or would overlap a particle, a periodic
// image or a wall, and retried; a
// particle that finds no room is tried again next step, so the rate is kept
// on average and nothing is ever inserted overlapping.
//
// With an insertion interval the due mass is inserted in batches at most
// that often: a fast pour (bed generation) then does not force a new
// neighbour list every step.
//
// An inserter that has never placed a particle after maxDeferredWithoutAny
// deferrals stops the run (std::runtime_error naming it and the likely
// cause): a region that lies in a wall, for example behind a plane whose
// normal points the wrong way, would otherwise run on with no particle.
#pragma once

#include "Decomposition.H"
#include "SizeClass.H"
#include "System.H"
#include "Types.H"

#include <random>
#include <string>
#include <vector>

namespace dem
{

// Where new particles appear: a box, or a cylinder (base centre, axis,
// radius, length), e.g. a short length of the inner pipe.
struct InsertionRegion
{
    enum class Shape { box, cylinder };
    Shape shape = Shape::box;
    Vec3 lower = Vec3::Zero();      // box
    Vec3 upper = Vec3::Zero();
    Vec3 base = Vec3::Zero();       // cylinder
    Vec3 axis = Vec3::UnitZ();
    double radius = 0;
    double length = 0;

    // A uniformly random point at which a sphere of radius r lies wholly
    // inside the region; false if the region is too small for it.
    bool randomPoint(std::mt19937_64& random, double r, Vec3& point) const;
    double volume() const;
    // A box that holds the region.
    void bounds(Vec3& lower, Vec3& upper) const;
};

class Inserter
{
public:
    Inserter
    (
        std::string name,
        InsertionRegion region,
        std::vector<SizeClass> classes,
        double massFlowRate,        // kg/s
        double startTime,
        double endTime,
        const Vec3& velocity,
        std::uint64_t seed,
        double interval = 0
    );

    // Inserts what is due by system.time(); new ids from nextId on.
    // Returns the number inserted. Decomposed, every rank runs the same
    // inserter against the owned particles of all ranks near the region,
    // so all draw the same particles; rank 0 adds them, and the next
    // rebuild hands them to their owners.
    int insertDue
    (
        System& system,
        Label& nextId,
        Decomposition* decomposition = nullptr
    );

    const std::string& name() const { return name_; }
    double insertedMass() const;
    long insertedCount() const { return insertedCount_; }
    const std::vector<double>& insertedMassPerClass() const
    {
        return classMass_;
    }
    // Target mass by time t.
    double targetMass(double t) const;
    // Particles that found no room so far (retried later).
    long nDeferred() const { return nDeferred_; }
    static constexpr long maxDeferredWithoutAny = 20;

    // Restart state: inserted masses, count and the random generator.
    std::string state() const;
    void setState(const std::string& text);

private:
    std::string name_;
    InsertionRegion region_;
    std::vector<SizeClass> classes_;
    std::vector<double> classParticleMass_;
    double massFlowRate_;
    double startTime_;
    double endTime_;
    Vec3 velocity_;
    double interval_;
    double lastInsertion_;
    std::mt19937_64 random_;
    std::vector<double> classMass_;
    long insertedCount_ = 0;
    long nDeferred_ = 0;

    int nextClass(double target) const;
    double particleMass(const System& system, int c) const;
    bool fits
    (
        const System& system,
        const std::vector<Obstacle>& obstacles,
        double largestRadius,
        const Vec3& x,
        double r
    ) const;
};

} // namespace dem
