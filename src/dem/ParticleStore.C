#include "ParticleStore.H"

#include <cassert>

namespace dem
{

void ParticleStore::addLocal
(
    Label particleId,
    const Vec3& x,
    const Vec3& v,
    const Vec3& omega,
    double r,
    double density,
    int materialIndex,
    int sizeClassIndex
)
{
    assert(nGhost() == 0);
    const double m = density*4.0/3.0*pi*r*r*r;
    position.push_back(x);
    velocity.push_back(v);
    angularVelocity.push_back(omega);
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    rollingTorque.push_back(Vec3::Zero());
    rollingLimit.push_back(0);
    radius.push_back(r);
    mass.push_back(m);
    inertia.push_back(0.4*m*r*r);
    material.push_back(materialIndex);
    sizeClass.push_back(sizeClassIndex);
    id.push_back(particleId);
    asleep.push_back(0);
    image.push_back(ImageShift::Zero());
    wallHistory.emplace_back();
    quietSteps.push_back(0);
    ++nLocal;
}

void ParticleStore::removeLocal(std::size_t i)
{
    assert(nGhost() == 0 && i < nLocal);
    const std::size_t last = nLocal - 1;
    position[i] = position[last];
    velocity[i] = velocity[last];
    angularVelocity[i] = angularVelocity[last];
    force[i] = force[last];
    torque[i] = torque[last];
    rollingTorque[i] = rollingTorque[last];
    rollingLimit[i] = rollingLimit[last];
    radius[i] = radius[last];
    mass[i] = mass[last];
    inertia[i] = inertia[last];
    material[i] = material[last];
    sizeClass[i] = sizeClass[last];
    id[i] = id[last];
    asleep[i] = asleep[last];
    image[i] = image[last];
    wallHistory[i] = wallHistory[last];
    quietSteps[i] = quietSteps[last];

    position.pop_back();
    velocity.pop_back();
    angularVelocity.pop_back();
    force.pop_back();
    torque.pop_back();
    rollingTorque.pop_back();
    rollingLimit.pop_back();
    radius.pop_back();
    mass.pop_back();
    inertia.pop_back();
    material.pop_back();
    sizeClass.pop_back();
    id.pop_back();
    asleep.pop_back();
    image.pop_back();
    wallHistory.pop_back();
    quietSteps.pop_back();
    --nLocal;
}

namespace
{

template<class T>
void permute(std::vector<T>& values, const std::vector<int>& order)
{
    std::vector<T> sorted(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        sorted[k] = values[order[k]];
    }
    values.swap(sorted);
}

} // namespace

void ParticleStore::permuteLocal(const std::vector<int>& order)
{
    assert(nGhost() == 0 && order.size() == nLocal);
    permute(position, order);
    permute(velocity, order);
    permute(angularVelocity, order);
    permute(force, order);
    permute(torque, order);
    permute(rollingTorque, order);
    permute(rollingLimit, order);
    permute(radius, order);
    permute(mass, order);
    permute(inertia, order);
    permute(material, order);
    permute(sizeClass, order);
    permute(id, order);
    permute(asleep, order);
    permute(image, order);
    permute(wallHistory, order);
    permute(quietSteps, order);
}

void ParticleStore::clearGhosts()
{
    position.resize(nLocal);
    velocity.resize(nLocal);
    angularVelocity.resize(nLocal);
    force.resize(nLocal);
    torque.resize(nLocal);
    rollingTorque.resize(nLocal);
    rollingLimit.resize(nLocal);
    radius.resize(nLocal);
    mass.resize(nLocal);
    inertia.resize(nLocal);
    material.resize(nLocal);
    sizeClass.resize(nLocal);
    id.resize(nLocal);
    asleep.resize(nLocal);
    ghostOwner.clear();
    ghostTransform.clear();
}

void ParticleStore::addGhost
(
    std::size_t owner,
    int transform,
    const Vec3& x,
    const Vec3& v,
    const Vec3& omega
)
{
    position.push_back(x);
    velocity.push_back(v);
    angularVelocity.push_back(omega);
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    rollingTorque.push_back(Vec3::Zero());
    rollingLimit.push_back(0);
    rollingTorque.push_back(Vec3::Zero());
    rollingLimit.push_back(0);
    radius.push_back(radius[owner]);
    mass.push_back(mass[owner]);
    inertia.push_back(inertia[owner]);
    material.push_back(material[owner]);
    sizeClass.push_back(sizeClass[owner]);
    id.push_back(id[owner]);
    asleep.push_back(asleep[owner]);
    ghostOwner.push_back(int(owner));
    ghostTransform.push_back(transform);
}

double ParticleStore::totalMass() const
{
    double sum = 0;
    for (std::size_t i = 0; i < nLocal; ++i)
    {
        sum += mass[i];
    }
    return sum;
}

double ParticleStore::kineticEnergy() const
{
    double sum = 0;
    for (std::size_t i = 0; i < nLocal; ++i)
    {
        sum += 0.5*mass[i]*velocity[i].squaredNorm()
             + 0.5*inertia[i]*angularVelocity[i].squaredNorm();
    }
    return sum;
}

} // namespace dem
