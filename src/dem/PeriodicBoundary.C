#include "PeriodicBoundary.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem
{

PeriodicBoundary PeriodicBoundary::rotational
(
    const Vec3& origin,
    const Vec3& axis,
    const Vec3& zeroDirection,
    int nSectors
)
{
    PeriodicBoundary b;
    b.kind_ = Kind::rotational;
    b.origin_ = origin;
    b.axis_ = axis.normalized();
    b.e1_ = (zeroDirection - zeroDirection.dot(b.axis_)*b.axis_).normalized();
    b.e2_ = b.axis_.cross(b.e1_);
    b.nSectors_ = nSectors;
    b.sectorAngle_ = 2*pi/nSectors;
    b.sectorCos_ = std::cos(b.sectorAngle_);
    b.sectorSin_ = std::sin(b.sectorAngle_);
    for (int k = 1; k < nSectors; ++k)
    {
        const Eigen::Matrix3d r =
            Eigen::AngleAxisd(k*b.sectorAngle_, b.axis_).toRotationMatrix();
        b.shifts_.push_back(ImageShift(k, 0, 0));
        b.rotations_.push_back(r);
        b.translations_.push_back(origin - r*origin);
    }
    return b;
}

PeriodicBoundary PeriodicBoundary::translational
(
    const Vec3& lower,
    const Vec3& upper,
    const std::array<bool, 3>& periodic
)
{
    PeriodicBoundary b;
    b.kind_ = Kind::translational;
    b.lower_ = lower;
    b.upper_ = upper;
    b.periodic_ = periodic;
    const Vec3 length = upper - lower;
    const int range[3] =
        {periodic[0] ? 1 : 0, periodic[1] ? 1 : 0, periodic[2] ? 1 : 0};
    for (int i = -range[0]; i <= range[0]; ++i)
    {
        for (int j = -range[1]; j <= range[1]; ++j)
        {
            for (int k = -range[2]; k <= range[2]; ++k)
            {
                if (i == 0 && j == 0 && k == 0)
                {
                    continue;
                }
                b.shifts_.push_back(ImageShift(i, j, k));
                b.rotations_.push_back(Eigen::Matrix3d::Identity());
                b.translations_.push_back
                (
                    Vec3(i*length.x(), j*length.y(), k*length.z())
                );
            }
        }
    }
    return b;
}

double PeriodicBoundary::azimuth(const Vec3& x) const
{
    const Vec3 d = x - origin_;
    double phi = std::atan2(d.dot(e2_), d.dot(e1_));
    if (phi < 0)
    {
        phi += 2*pi;
    }
    return phi;
}

Eigen::Matrix3d PeriodicBoundary::rotationOfShift(const ImageShift& s) const
{
    if (kind_ != Kind::rotational)
    {
        return Eigen::Matrix3d::Identity();
    }
    // The transforms' rotations, computed once: this is called per contact
    // at every neighbour-list build.
    const int k = normalised(s).x();
    return k == 0 ? Eigen::Matrix3d::Identity() : rotations_[k - 1];
}

ImageShift PeriodicBoundary::normalised(const ImageShift& s) const
{
    if (kind_ == Kind::rotational)
    {
        const int k = ((s.x() % nSectors_) + nSectors_) % nSectors_;
        return ImageShift(k, 0, 0);
    }
    return s;
}

ImageShift PeriodicBoundary::wrap(ParticleStore& p, std::size_t i) const
{
    ImageShift applied = ImageShift::Zero();
    if (kind_ == Kind::rotational)
    {
        // Most particles are well inside the sector (0 < phi < theta < pi):
        // known without the atan2 of azimuth().
        const Vec3 d = p.position[i] - origin_;
        const double a = d.dot(e1_), b = d.dot(e2_);
        const double margin = 1e-9*(std::abs(a) + std::abs(b));
        if (nSectors_ >= 3 && b > margin && a*sectorSin_ - b*sectorCos_ > margin)
        {
            return applied;
        }
        const int k = std::min
        (
            int(std::floor(azimuth(p.position[i])/sectorAngle_)),
            nSectors_ - 1
        );
        if (k != 0)
        {
            const Eigen::Matrix3d back = rotationOfShift(ImageShift(-k, 0, 0));
            p.position[i] = origin_ + back*(p.position[i] - origin_);
            p.velocity[i] = back*p.velocity[i];
            p.angularVelocity[i] = back*p.angularVelocity[i];
            p.image[i] = normalised(p.image[i] + ImageShift(k, 0, 0));
            applied = ImageShift(-k, 0, 0);
        }
    }
    else if (kind_ == Kind::translational)
    {
        for (int d = 0; d < 3; ++d)
        {
            if (!periodic_[d])
            {
                continue;
            }
            const double length = upper_[d] - lower_[d];
            const int k =
                int(std::floor((p.position[i][d] - lower_[d])/length));
            if (k != 0)
            {
                p.position[i][d] -= k*length;
                p.image[i][d] += k;
                applied[d] = -k;
            }
        }
    }
    return applied;
}

Vec3 PeriodicBoundary::wrappedPoint
(
    const Vec3& x,
    Eigen::Matrix3d& rotation
) const
{
    rotation.setIdentity();
    Vec3 image = x;
    if (kind_ == Kind::rotational)
    {
        const int k = std::min
        (
            int(std::floor(azimuth(x)/sectorAngle_)),
            nSectors_ - 1
        );
        if (k != 0)
        {
            rotation = rotationOfShift(ImageShift(-k, 0, 0));
            image = origin_ + rotation*(x - origin_);
        }
    }
    else if (kind_ == Kind::translational)
    {
        for (int d = 0; d < 3; ++d)
        {
            if (periodic_[d])
            {
                const double length = upper_[d] - lower_[d];
                image[d] -= std::floor((x[d] - lower_[d])/length)*length;
            }
        }
    }
    return image;
}

double PeriodicBoundary::distanceToDomain(const Vec3& x) const
{
    if (kind_ == Kind::rotational)
    {
        if (azimuth(x) <= sectorAngle_)
        {
            return 0;
        }
        return distanceToBoundary(x);
    }
    if (kind_ == Kind::translational)
    {
        double sum = 0;
        for (int d = 0; d < 3; ++d)
        {
            if (periodic_[d])
            {
                const double excess = std::max
                (
                    {lower_[d] - x[d], x[d] - upper_[d], 0.0}
                );
                sum += excess*excess;
            }
        }
        return std::sqrt(sum);
    }
    return 0;
}

double PeriodicBoundary::distanceToBoundary(const Vec3& x) const
{
    if (kind_ == Kind::rotational)
    {
        // Distance to each bounding half-plane {t u + s axis, t >= 0}: to
        // its face if x projects onto it, else to its edge, the axis.
        const Vec3 d = x - origin_;
        // (rho only when needed: this runs for every particle at a build)
        const double a = d.dot(e1_), b = d.dot(e2_);
        const double c = sectorCos_, s = sectorSin_;
        const double alongHigh = a*c + b*s;
        if (a >= 0 && alongHigh >= 0)
        {
            return std::min(std::abs(b), std::abs(-a*s + b*c));
        }
        const double rho = std::sqrt(a*a + b*b);
        const double toLow = a >= 0 ? std::abs(b) : rho;
        const double toHigh = alongHigh >= 0 ? std::abs(-a*s + b*c) : rho;
        return std::min(toLow, toHigh);
    }
    if (kind_ == Kind::translational)
    {
        double distance = std::numeric_limits<double>::max();
        for (int d = 0; d < 3; ++d)
        {
            if (periodic_[d])
            {
                distance = std::min
                (
                    {distance, x[d] - lower_[d], upper_[d] - x[d]}
                );
            }
        }
        return distance;
    }
    return std::numeric_limits<double>::max();
}

void PeriodicBoundary::makeGhosts
(
    ParticleStore& p,
    const std::vector<double>& margin
) const
{
    p.clearGhosts();
    if (kind_ == Kind::none)
    {
        return;
    }
    const std::size_t nLocal = p.nLocal;
    for (std::size_t i = 0; i < nLocal; ++i)
    {
        // An image of a particle deeper than its margin inside the domain
        // lies in another copy of the domain, farther than that away.
        if (distanceToBoundary(p.position[i]) >= margin[i])
        {
            continue;
        }
        for (int k = 0; k < nTransforms(); ++k)
        {
            const Vec3 x = transformPoint(k, p.position[i]);
            if (distanceToDomain(x) < margin[i])
            {
                p.addGhost
                (
                    i, k, x,
                    transformVector(k, p.velocity[i]),
                    transformVector(k, p.angularVelocity[i])
                );
            }
        }
    }
}

void PeriodicBoundary::updateGhosts(ParticleStore& p, bool skipSleeping) const
{
    for (std::size_t g = 0; g < p.nGhost(); ++g)
    {
        const std::size_t i = p.nLocal + g;
        const int owner = p.ghostOwner[g];
        if (skipSleeping && p.asleep[owner] && p.asleep[i])
        {
            continue;
        }
        const int k = p.ghostTransform[g];
        p.position[i] = transformPoint(k, p.position[owner]);
        p.velocity[i] = transformVector(k, p.velocity[owner]);
        p.angularVelocity[i] = transformVector(k, p.angularVelocity[owner]);
        p.asleep[i] = p.asleep[owner];
    }
}

void PeriodicBoundary::foldGhostLoads(ParticleStore& p, bool skipSleeping) const
{
    for (std::size_t g = 0; g < p.nGhost(); ++g)
    {
        const std::size_t i = p.nLocal + g;
        const int owner = p.ghostOwner[g];
        if (skipSleeping && p.asleep[owner])
        {
            continue;
        }
        const int k = p.ghostTransform[g];
        p.force[owner] += inverseTransformVector(k, p.force[i]);
        p.torque[owner] += inverseTransformVector(k, p.torque[i]);
        p.rollingTorque[owner] += inverseTransformVector(k, p.rollingTorque[i]);
        p.rollingLimit[owner] += p.rollingLimit[i];
    }
}

} // namespace dem
