// Periodic boundaries: rotational (a sector of 360/N degrees about an axis,
// the cyclic patches of the sector mesh) or translational (box axes).
//
// A particle that leaves the fundamental domain re-enters transformed:
// position, velocity and angular velocity rotated by one sector (or its
// position shifted by a box length). Contacts across the boundaries are
// found against ghost images: copies of the particles near the boundaries
// mapped by each transform T_k. Transforms are labelled by an integer shift
// s (rotational: s.x() sectors, mod N; translational: s box lengths per
// axis) so that composing transforms adds shifts; a particle's `image`
// counter is the shift that takes its stored position to its unwrapped one.
#pragma once

#include "ParticleStore.H"
#include "Types.H"

#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace dem
{

class PeriodicBoundary
{
public:
    enum class Kind { none, rotational, translational };

    // No periodicity.
    PeriodicBoundary() = default;

    // Sector 0 <= phi < 2 pi/nSectors about the line origin + s axis,
    // phi measured from `zeroDirection` (normal to the axis) towards
    // axis x zeroDirection.
    static PeriodicBoundary rotational
    (
        const Vec3& origin,
        const Vec3& axis,
        const Vec3& zeroDirection,
        int nSectors
    );

    // Box lower..upper, periodic along the flagged axes.
    static PeriodicBoundary translational
    (
        const Vec3& lower,
        const Vec3& upper,
        const std::array<bool, 3>& periodic
    );

    Kind kind() const { return kind_; }
    int nSectors() const { return nSectors_; }
    const Vec3& axisOrigin() const { return origin_; }
    const Vec3& axis() const { return axis_; }
    double sectorAngle() const { return sectorAngle_; }

    // Number of non-identity transforms (ghost candidates); k in
    // [0, nTransforms()).
    int nTransforms() const { return int(shifts_.size()); }
    const ImageShift& shift(int k) const { return shifts_[k]; }
    const Eigen::Matrix3d& rotation(int k) const { return rotations_[k]; }

    Vec3 transformPoint(int k, const Vec3& x) const
    {
        return rotations_[k]*x + translations_[k];
    }
    Vec3 transformVector(int k, const Vec3& v) const
    {
        return rotations_[k]*v;
    }
    // Maps a vector of a ghost made by T_k back to its owner's frame.
    Vec3 inverseTransformVector(int k, const Vec3& v) const
    {
        return rotations_[k].transpose()*v;
    }

    // The rotation matrix of an arbitrary shift (vectors only).
    Eigen::Matrix3d rotationOfShift(const ImageShift& s) const;

    // Composes and normalises shifts (mod N for the rotational kind).
    ImageShift normalised(const ImageShift& s) const;

    // Moves local particle i into the fundamental domain, turning its
    // velocity and spin with it and updating its image counter; returns the
    // shift applied to the stored position (zero if it was inside).
    ImageShift wrap(ParticleStore& p, std::size_t i) const;

    // The image of point x in the fundamental domain (x itself inside);
    // `rotation` turns vectors at x into vectors at the image (identity
    // for the translational kind). For callers that locate particles
    // between neighbour-list builds, when a particle may have left the
    // domain by up to its reach without being wrapped yet.
    Vec3 wrappedPoint(const Vec3& x, Eigen::Matrix3d& rotation) const;

    // Rotational: the azimuth of x about the axis from the zero
    // direction, in [0, 2 pi) (the sector is [0, sectorAngle())).
    double azimuth(const Vec3& x) const;

    // Distance from x to the fundamental domain (0 inside).
    double distanceToDomain(const Vec3& x) const;

    // Distance from a point inside the domain to its periodic boundary.
    double distanceToBoundary(const Vec3& x) const;

    // Adds ghost images of every local particle i whose image lies within
    // margin[i] of the fundamental domain. Drops old ghosts first.
    void makeGhosts(ParticleStore& p, const std::vector<double>& margin) const;

    // Copies owners' state onto their ghosts (after a step, without
    // rebuilding the ghost set). With skipSleeping, a ghost that already
    // holds its sleeping owner's state (asleep, so at rest where it fell
    // asleep) is left as it is.
    void updateGhosts(ParticleStore& p, bool skipSleeping = false) const;

    // Adds the force and torque accumulated on ghosts to their owners;
    // with skipSleeping not to a sleeping owner, which takes no load.
    void foldGhostLoads(ParticleStore& p, bool skipSleeping = false) const;

private:
    Kind kind_ = Kind::none;

    // rotational
    Vec3 origin_ = Vec3::Zero();
    Vec3 axis_ = Vec3::UnitZ();
    Vec3 e1_ = Vec3::UnitX();       // zero direction
    Vec3 e2_ = Vec3::UnitY();       // axis x e1
    int nSectors_ = 1;
    double sectorAngle_ = 2*pi;
    double sectorCos_ = 1, sectorSin_ = 0;

    // translational
    Vec3 lower_ = Vec3::Zero();
    Vec3 upper_ = Vec3::Zero();
    std::array<bool, 3> periodic_ = {{false, false, false}};

    std::vector<ImageShift> shifts_;
    std::vector<Eigen::Matrix3d> rotations_;
    std::vector<Vec3> translations_;
};

} // namespace dem
