#include "Material.H"
#include "InputError.H"
#include "RestitutionCalibration.H"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace dem
{

namespace
{

std::string valueText(double value)
{
    std::ostringstream os;
    os << value;
    return os.str();
}

void requireRange
(
    bool ok,
    const std::string& file,
    const std::string& entry,
    double value,
    const std::string& range
)
{
    if (!ok)
    {
        throw InputError
        (
            file, entry, "value " + valueText(value) + " is outside " + range
        );
    }
}

// The value of an unlike-pair property: the override if set, else the wall's
// value for a particle-wall pair, else the mean.
double pairValue
(
    double overrideValue,
    const Material& ma, double a,
    const Material& mb, double b
)
{
    if (overrideValue >= 0)
    {
        return overrideValue;
    }
    if (ma.wall != mb.wall)
    {
        return ma.wall ? a : b;
    }
    return 0.5*(a + b);
}

// A material's share of 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j and of
// 1/G* = 2(2-nu_i)(1+nu_i)/E_i + ...: none for a rigid wall.
double youngsCompliance(const Material& m)
{
    return m.rigid ? 0
      : (1 - m.poissonRatio*m.poissonRatio)/m.youngsModulus();
}

double shearModulusCompliance(const Material& m)
{
    return m.rigid ? 0
      : 2*(2 - m.poissonRatio)*(1 + m.poissonRatio)/m.youngsModulus();
}

// The calibration integrates an ODE; materials repeat the same few values.
double cachedDampingBeta(double restitution)
{
    static std::map<double, double> cache;
    const auto found = cache.find(restitution);
    if (found != cache.end())
    {
        return found->second;
    }
    const double beta = clampedDampingBeta(restitution);
    cache.emplace(restitution, beta);
    return beta;
}

} // namespace

void Material::validate(const std::string& file) const
{
    const std::string prefix = "materials." + name + ".";
    auto require = [&](double value, const char* entry)
    {
        if (std::isnan(value))
        {
            throw InputError
            (
                file, prefix + entry,
                "missing: every material must give it (there is no default)"
            );
        }
    };
    if (rigid && !wall)
    {
        throw InputError
        (
            file, prefix + "rigid", "only a wall material can be rigid"
        );
    }
    // The density within that of solids (a density of 1e-30 would give a
    // step of 1e-22 s); a wall's is not used.
    if (!wall || !std::isnan(density))
    {
        require(density, "density");
        requireRange
        (
            density >= 1 && density <= 1e5, file, prefix + "density",
            density, "[1, 1e5] kg/m3"
        );
    }
    if (!rigid)
    {
        require(shearModulus, "shearModulus");
        require(poissonRatio, "poissonRatio");
        requireRange
        (
            shearModulus > 0 && std::isfinite(shearModulus), file,
            prefix + "shearModulus", shearModulus, "(0, inf) Pa"
        );
        requireRange
        (
            poissonRatio >= 0 && poissonRatio < 0.5, file,
            prefix + "poissonRatio", poissonRatio, "[0, 0.5)"
        );
    }
    require(restitution, "restitution");
    require(slidingFriction, "slidingFriction");
    require(rollingFriction, "rollingFriction");
    requireRange
    (
        restitution >= 0 && restitution <= 1, file, prefix + "restitution",
        restitution, "[0, 1]"
    );
    requireRange
    (
        slidingFriction >= 0 && std::isfinite(slidingFriction), file,
        prefix + "slidingFriction", slidingFriction, "[0, inf)"
    );
    requireRange
    (
        rollingFriction >= 0 && std::isfinite(rollingFriction), file,
        prefix + "rollingFriction", rollingFriction, "[0, inf)"
    );
}

MaterialTable::MaterialTable
(
    std::vector<Material> materials,
    const std::vector<InteractionOverride>& overrides,
    const std::string& file
)
:
    materials_(std::move(materials))
{
    if (materials_.empty())
    {
        throw InputError(file, "materials", "at least one material is needed");
    }
    for (const Material& m : materials_)
    {
        m.validate(file);
    }

    const std::size_t n = materials_.size();
    std::vector<InteractionOverride> pairOverride(n*n);
    for (const InteractionOverride& o : overrides)
    {
        const int a = index(o.materialA);
        const int b = index(o.materialB);
        const std::string entry =
            "interactions." + o.materialA + "_" + o.materialB;
        if (a < 0 || b < 0)
        {
            throw InputError
            (
                file, entry, "names a material that is not defined"
            );
        }
        if (o.restitution >= 0)
        {
            requireRange
            (
                o.restitution >= 0 && o.restitution <= 1, file,
                entry + ".restitution", o.restitution, "[0, 1]"
            );
        }
        pairOverride[a*n + b] = o;
        pairOverride[b*n + a] = o;
    }

    pairs_.resize(n*n);
    for (std::size_t a = 0; a < n; ++a)
    {
        for (std::size_t b = 0; b < n; ++b)
        {
            const Material& ma = materials_[a];
            const Material& mb = materials_[b];
            const InteractionOverride& o = pairOverride[a*n + b];
            PairCoefficients& p = pairs_[a*n + b];
            // (a rigid wall adds no compliance; two rigid walls never touch)
            const double compliance =
                youngsCompliance(ma) + youngsCompliance(mb);
            const double shearCompliance =
                shearModulusCompliance(ma) + shearModulusCompliance(mb);
            const double stiffest = std::numeric_limits<double>::max();
            p.effectiveYoungs = compliance > 0 ? 1/compliance : stiffest;
            p.effectiveShear =
                shearCompliance > 0 ? 1/shearCompliance : stiffest;
            p.restitution = pairValue
            (
                o.restitution, ma, ma.restitution, mb, mb.restitution
            );
            p.slidingFriction = pairValue
            (
                o.slidingFriction, ma, ma.slidingFriction,
                mb, mb.slidingFriction
            );
            p.rollingFriction = pairValue
            (
                o.rollingFriction, ma, ma.rollingFriction,
                mb, mb.rollingFriction
            );
            p.plastic = p.restitution == 0;
            p.dampingBeta = p.plastic
              ? plasticDampingBeta : cachedDampingBeta(p.restitution);
            p.tangentialDampingRatio =
                std::sqrt(4*p.effectiveShear/p.effectiveYoungs);
        }
    }
}

int MaterialTable::index(const std::string& name) const
{
    for (std::size_t i = 0; i < materials_.size(); ++i)
    {
        if (materials_[i].name == name)
        {
            return int(i);
        }
    }
    return -1;
}

} // namespace dem
