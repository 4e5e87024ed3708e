#include "demCloud.H"

#include "passiveParticleCloud.H"
#include "IOField.H"

namespace Foam
{


demCloud::demCloud(const polyMesh& mesh, const word& cloudName)
:
    mesh_(mesh),
    cloudName_(cloudName),
    search_(mesh),
    cells_(search_)
{}


label demCloud::write
(
    const dem::ParticleStore& p,
    const dem::PeriodicBoundary& periodic
) const
{
    const std::size_t n = p.nLocal;

    passiveParticleCloud cloud(mesh_, cloudName_, IDLList<passiveParticle>());
    DynamicList<scalar> d(n);
    DynamicList<vector> U(n), omega(n);
    DynamicList<label> sizeClass(n), material(n);

    label outside = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (p.isHalo(i))
        {
            continue;       // its owner writes it
        }
        Eigen::Matrix3d rotation;
        const dem::Vec3 x = periodic.wrappedPoint(p.position[i], rotation);
        const label celli = cells_.find(p.id[i], x);
        if (celli < 0)
        {
            ++outside;
            continue;
        }

        passiveParticle* particle =
            new passiveParticle(mesh_, toVector(x), celli);
        particle->origProc() = Pstream::myProcNo();
        particle->origId() = label(p.id[i]);
        cloud.addParticle(particle);

        d.append(2*p.radius[i]);
        U.append(toVector(rotation*p.velocity[i]));
        omega.append(toVector(rotation*p.angularVelocity[i]));
        sizeClass.append(p.sizeClass[i]);
        material.append(p.material[i]);
    }
    cells_.endPass();

    cloud.write();
    const auto writeField = [&cloud](const word& name, const auto& values)
    {
        using Type = typename std::decay_t<decltype(values)>::value_type;
        IOField<Type> field(cloud.fieldIOobject(name, IOobject::NO_READ), values);
        field.write();
    };
    writeField("d", d);
    writeField("U", U);
    writeField("omega", omega);
    writeField("sizeClass", sizeClass);
    writeField("material", material);
    return outside;
}

} // End namespace Foam
