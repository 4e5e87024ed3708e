#include "VelocityVerlet.H"

#include <algorithm>

namespace dem
{

void halfKick(ParticleStore& p, const std::vector<int>& moving, double halfStep)
{
    for (const int i : moving)
    {
        p.velocity[i] += halfStep/p.mass[i]*(p.force[i] + p.externalForce[i]);
        Vec3& w = p.angularVelocity[i];
        const double perInertia = halfStep/p.inertia[i];
        w += perInertia*p.torque[i];
        const double stop = perInertia*p.rollingLimit[i];
        if (w.squaredNorm() <= stop*stop)
        {
            w.setZero();    // static rolling friction holds it
            continue;
        }
        const Vec3& rolling = p.rollingTorque[i];
        const double rollingMagnitude = rolling.norm();
        if (rollingMagnitude > 0)
        {
            const double change = perInertia*rollingMagnitude;
            const Vec3 direction = rolling/rollingMagnitude;
            const double opposed = -w.dot(direction);
            w += (opposed > 0 ? std::min(change, opposed) : change)*direction;
        }
    }
}

void drift(ParticleStore& p, const std::vector<int>& moving, double dt)
{
    for (const int i : moving)
    {
        p.position[i] += dt*p.velocity[i];
    }
}

} // namespace dem
