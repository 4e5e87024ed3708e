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
    springRow.push_back(-1);
    dormantContacts.push_back(0);
    haloOwner.push_back(-1);
    externalForce.push_back(Vec3::Zero());
    ++nLocal;
}

std::size_t ParticleStore::nOwned() const
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < nLocal; ++i)
    {
        n += !isHalo(i);
    }
    return n;
}

void ParticleStore::packLocal(std::size_t i, ByteWriter& out)
{
    out.put(id[i]);
    forEachArray(false, [&](auto& values) { out.put(values[i]); });
}

void ParticleStore::unpackLocal
(
    ByteReader& in,
    int owner,
    const IdIndex& copies
)
{
    assert(nGhost() == 0);
    const int copy = copies.find(in.get<Label>());
    if (copy >= 0)
    {
        // The copy's neighbour-list bookkeeping stays: its springs here
        // are keyed to it.
        const std::size_t i = copy;
        const int row = springRow[i], dormant = dormantContacts[i];
        forEachArray
        (
            false,
            [&](auto& values)
            {
                using T = typename std::decay_t<decltype(values)>::value_type;
                values[i] = in.get<T>();
            }
        );
        springRow[i] = row;
        dormantContacts[i] = dormant;
        haloOwner[i] = owner;
        return;
    }
    forEachArray
    (
        false,
        [&](auto& values)
        {
            using T = typename std::decay_t<decltype(values)>::value_type;
            values.push_back(in.get<T>());
        }
    );
    ++nLocal;
    springRow.back() = -1;
    dormantContacts.back() = 0;
    haloOwner.back() = owner;
}

void ParticleStore::removeLocal(std::size_t i)
{
    assert(nGhost() == 0 && i < nLocal);
    const std::size_t last = nLocal - 1;
    forEachArray
    (
        false,
        [&](auto& values)
        {
            values[i] = values[last];
            values.pop_back();
        }
    );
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
    forEachArray(false, [&](auto& values) { permute(values, order); });
}

void ParticleStore::clearGhosts()
{
    forEachArray(true, [&](auto& values) { values.resize(nLocal); });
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
    forEachArray
    (
        true,
        [&](auto& values)
        {
            const auto ownerValue = values[owner];
            values.push_back(ownerValue);
        }
    );
    const std::size_t g = size() - 1;
    position[g] = x;
    velocity[g] = v;
    angularVelocity[g] = omega;
    force[g].setZero();
    torque[g].setZero();
    rollingTorque[g].setZero();
    rollingLimit[g] = 0;
    ghostOwner.push_back(int(owner));
    ghostTransform.push_back(transform);
}

double ParticleStore::totalMass() const
{
    double sum = 0;
    for (std::size_t i = 0; i < nLocal; ++i)
    {
        sum += isHalo(i) ? 0.0 : mass[i];
    }
    return sum;
}

double ParticleStore::kineticEnergy() const
{
    double sum = 0;
    for (std::size_t i = 0; i < nLocal; ++i)
    {
        if (isHalo(i))
        {
            continue;
        }
        sum += 0.5*mass[i]*velocity[i].squaredNorm()
             + 0.5*inertia[i]*angularVelocity[i].squaredNorm();
    }
    return sum;
}

} // namespace dem
