#include "Insertion.H"
#include "InputError.H"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace dem
{

bool InsertionRegion::randomPoint
(
    std::mt19937_64& random, double r, Vec3& point
) const
{
    std::uniform_real_distribution<double> unit(0, 1);
    if (shape == Shape::box)
    {
        const Vec3 lo = lower + Vec3::Constant(r);
        const Vec3 hi = upper - Vec3::Constant(r);
        if ((hi - lo).minCoeff() < 0)
        {
            return false;
        }
        for (int d = 0; d < 3; ++d)
        {
            point[d] = lo[d] + unit(random)*(hi[d] - lo[d]);
        }
        return true;
    }
    const double rhoMax = radius - r;
    if (rhoMax < 0 || length < 2*r)
    {
        return false;
    }
    // Uniform over the disc: rho = rhoMax sqrt(u).
    const double rho = rhoMax*std::sqrt(unit(random));
    const double phi = 2*pi*unit(random);
    const double s = r + unit(random)*(length - 2*r);
    const Vec3 e1 = axis.unitOrthogonal();
    const Vec3 e2 = axis.cross(e1);
    point = base + s*axis + rho*(std::cos(phi)*e1 + std::sin(phi)*e2);
    return true;
}

double InsertionRegion::volume() const
{
    if (shape == Shape::box)
    {
        return (upper - lower).prod();
    }
    return pi*radius*radius*length;
}

void InsertionRegion::bounds(Vec3& lo, Vec3& hi) const
{
    if (shape == Shape::box)
    {
        lo = lower;
        hi = upper;
        return;
    }
    const Vec3 top = base + length*axis.normalized();
    lo = base.cwiseMin(top) - Vec3::Constant(radius);
    hi = base.cwiseMax(top) + Vec3::Constant(radius);
}

Inserter::Inserter
(
    std::string name,
    InsertionRegion region,
    std::vector<SizeClass> classes,
    double massFlowRate,
    double startTime,
    double endTime,
    const Vec3& velocity,
    std::uint64_t seed,
    double interval
)
:
    name_(std::move(name)),
    region_(std::move(region)),
    classes_(std::move(classes)),
    massFlowRate_(massFlowRate),
    startTime_(startTime),
    endTime_(endTime),
    velocity_(velocity),
    interval_(interval),
    lastInsertion_(-std::numeric_limits<double>::max()),
    random_(seed),
    classMass_(classes_.size(), 0)
{
    region_.axis.normalize();
}

double Inserter::insertedMass() const
{
    double sum = 0;
    for (const double m : classMass_)
    {
        sum += m;
    }
    return sum;
}

double Inserter::targetMass(double t) const
{
    const double end = std::min(t, endTime_);
    return end > startTime_ ? massFlowRate_*(end - startTime_) : 0;
}

int Inserter::nextClass(double target) const
{
    int best = 0;
    double bestDeficit = -std::numeric_limits<double>::max();
    for (std::size_t c = 0; c < classes_.size(); ++c)
    {
        const double deficit = classes_[c].massFraction*target - classMass_[c];
        if (deficit > bestDeficit)
        {
            bestDeficit = deficit;
            best = int(c);
        }
    }
    return best;
}

double Inserter::particleMass(const System& system, int c) const
{
    const SizeClass& sc = classes_[c];
    return system.materials().material(sc.material).density*pi/6
          *std::pow(sc.diameter, 3);
}

bool Inserter::fits
(
    const System& system,
    const std::vector<Obstacle>& obstacles,
    double largestRadius,
    const Vec3& x,
    double r
) const
{
    const PeriodicBoundary& periodic = system.periodic();

    // The candidate and, near a periodic boundary, its images.
    Vec3 copies[32];
    int nCopies = 0;
    copies[nCopies++] = x;
    if (periodic.kind() != PeriodicBoundary::Kind::none)
    {
        for (int k = 0; k < periodic.nTransforms() && nCopies < 32; ++k)
        {
            const Vec3 y = periodic.transformPoint(k, x);
            if (periodic.distanceToDomain(y) < r + largestRadius)
            {
                copies[nCopies++] = y;
            }
        }
    }
    // Inside the periodic domain only (a box region may cover more than a
    // sector).
    if (periodic.distanceToDomain(x) > 0)
    {
        return false;
    }
    for (const Obstacle& o : obstacles)
    {
        const double reach = r + o.radius;
        for (int c = 0; c < nCopies; ++c)
        {
            if ((copies[c] - o.position).squaredNorm() < reach*reach)
            {
                return false;
            }
        }
    }
    const WallSet& walls = system.walls();
    for (int w = 0; w < walls.size(); ++w)
    {
        if (walls.overlaps(w, x, r))
        {
            return false;
        }
    }
    return true;
}

int Inserter::insertDue
(
    System& system,
    Label& nextId,
    Decomposition* decomposition
)
{
    if (system.time() < lastInsertion_ + interval_)
    {
        return 0;
    }
    const double target = targetMass(system.time());
    double total = insertedMass();
    if (total + 0.5*particleMass(system, nextClass(target)) > target)
    {
        return 0;
    }

    // fits() tests against every particle that may touch the region or
    // its periodic images (those inserted now included); this runs only
    // when a particle is due.
    const ParticleStore& p = system.particles();
    double largestRadius = 0;
    for (std::size_t i = 0; i < p.nLocal; ++i)
    {
        largestRadius = std::max(largestRadius, p.radius[i]);
    }
    for (const SizeClass& sc : classes_)
    {
        largestRadius = std::max(largestRadius, 0.5*sc.diameter);
    }
    std::vector<Obstacle> obstacles;
    if (decomposition)
    {
        largestRadius = decomposition->communicator().max(largestRadius);
        Vec3 lower, upper;
        region_.bounds(lower, upper);
        const Vec3 margin = Vec3::Constant(2*largestRadius);
        obstacles = decomposition->ownedNear
        (
            system, lower - margin, upper + margin
        );
    }
    else
    {
        for (std::size_t i = 0; i < p.nLocal; ++i)
        {
            obstacles.push_back({p.position[i], p.radius[i]});
        }
    }
    const bool adds = !decomposition || decomposition->rank() == 0;

    lastInsertion_ = system.time();
    const int maxAttempts = 200;
    int nInserted = 0;
    while (true)
    {
        const int c = nextClass(target);
        const SizeClass& sc = classes_[c];
        const double r = 0.5*sc.diameter;
        const double m = particleMass(system, c);
        if (total + 0.5*m > target)
        {
            break;
        }
        bool placed = false;
        for (int attempt = 0; attempt < maxAttempts && !placed; ++attempt)
        {
            Vec3 x;
            if (!region_.randomPoint(random_, r, x))
            {
                throw InputError
                (
                    "insertion", name_,
                    "region too small for class " + sc.name
                );
            }
            if (fits(system, obstacles, largestRadius, x, r))
            {
                if (adds)
                {
                    system.addParticle
                    (
                        nextId, x, velocity_, Vec3::Zero(), r, sc.material, c
                    );
                }
                ++nextId;
                obstacles.push_back({x, r});
                classMass_[c] += m;
                total += m;
                ++insertedCount_;
                ++nInserted;
                placed = true;
            }
        }
        if (!placed)
        {
            ++nDeferred_;
            if (insertedCount_ == 0 && nDeferred_ >= maxDeferredWithoutAny)
            {
                throw std::runtime_error
                (
                    "insertion " + name_ + ": no particle found room in its"
                    " region in " + std::to_string(nDeferred_) + " tries of "
                    + std::to_string(maxAttempts) + " random places each"
                    " (every place overlapped a wall, a particle or a"
                    " periodic image, or lay outside the periodic sector):"
                    " check the region against the walls; a plane wall's"
                    " normal points into the space the particles may fill"
                );
            }
            break;
        }
    }
    return nInserted;
}

std::string Inserter::state() const
{
    std::ostringstream os;
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%a", lastInsertion_);
    os << insertedCount_ << ' ' << nDeferred_ << ' ' << buffer << ' '
       << classMass_.size();
    for (const double m : classMass_)
    {
        std::snprintf(buffer, sizeof(buffer), " %a", m);
        os << buffer;
    }
    os << ' ' << random_;
    return os.str();
}

void Inserter::setState(const std::string& text)
{
    std::istringstream is(text);
    std::size_t nClasses = 0;
    std::string last;
    is >> insertedCount_ >> nDeferred_ >> last >> nClasses;
    lastInsertion_ = std::strtod(last.c_str(), nullptr);
    if (!is || nClasses != classMass_.size())
    {
        throw InputError
        (
            "restart state", name_,
            "inserter state does not match its size classes"
        );
    }
    for (double& m : classMass_)
    {
        std::string token;
        is >> token;
        m = std::strtod(token.c_str(), nullptr);
    }
    is >> random_;
    if (!is)
    {
        throw InputError("restart state", name_, "unreadable inserter state");
    }
}

} // namespace dem
