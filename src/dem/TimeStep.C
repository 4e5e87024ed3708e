#include "TimeStep.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem
{

double rayleighTime(const Material& m, double radius)
{
    return M_PI*radius*std::sqrt(m.density/m.shearModulus)
          /(0.1631*m.poissonRatio + 0.8766);
}

double hertzContactTime
(
    double effectiveMass,
    double effectiveRadius,
    double effectiveYoungs,
    double impactSpeed
)
{
    return 2.868*std::pow
    (
        effectiveMass*effectiveMass
       /(effectiveRadius*effectiveYoungs*effectiveYoungs*impactSpeed),
        0.2
    );
}

namespace
{

// The largest w dt of a damped oscillator (see TimeStep.H) over w.
double dampedOscillatorLimit(double frequency, double dampingRatio)
{
    const double z = dampingRatio;
    const double stable = 2*(std::sqrt(1 + z*z) - z);
    // (below z = 1 the contact itself oscillates: no reversal to avoid)
    const double noReversal = z > 1 ? 0.5/z : stable;
    return std::min(stable, noReversal)/frequency;
}

} // namespace

ContactStepLimit contactStepLimit
(
    const PairCoefficients& pair,
    double effectiveMass,
    double effectiveRadius,
    double impactSpeed
)
{
    const double m = effectiveMass, R = effectiveRadius;
    const double E = pair.effectiveYoungs;
    const double maxOverlap = std::pow
    (
        15*m*impactSpeed*impactSpeed/(16*E*std::sqrt(R)), 0.4
    );
    const double rootRd = std::sqrt(R*maxOverlap);
    const double normalStiffness = 2*E*rootRd;
    const double tangentialStiffness = 8*pair.effectiveShear*rootRd;
    const double z = std::sqrt(5.0/6.0)*std::abs(pair.dampingBeta);
    ContactStepLimit limit;
    limit.contactTime = hertzContactTime(m, R, E, impactSpeed);
    limit.normalLimit = dampedOscillatorLimit
    (
        std::sqrt(normalStiffness/m), z
    );
    limit.tangentialLimit = dampedOscillatorLimit
    (
        std::sqrt(tangentialStiffness/(2.0/7.0*m)), std::sqrt(3.5)*z
    );
    return limit;
}

StepRule stepRule
(
    const MaterialTable& table,
    const std::vector<SizeClass>& sizeClasses,
    double maxImpactSpeed
)
{
    const double none = std::numeric_limits<double>::max();
    std::vector<double> smallestOf(table.size(), none);
    const SizeClass* smallest = &sizeClasses.at(0);
    for (const SizeClass& c : sizeClasses)
    {
        smallestOf[c.material] = std::min(smallestOf[c.material], c.diameter);
        smallest = c.diameter < smallest->diameter ? &c : smallest;
    }
    StepRule rule;
    rule.rayleighTime =
        rayleighTime(table.material(smallest->material), 0.5*smallest->diameter);
    rule.contactTime = none;
    rule.dampedLimit = none;
    for (int a = 0; a < table.size(); ++a)
    {
        for (int b = 0; b < table.size() && smallestOf[a] < none; ++b)
        {
            const bool wall = table.material(b).wall;
            if (!wall && smallestOf[b] == none)
            {
                continue;
            }
            const double ra = 0.5*smallestOf[a];
            const double ma = table.material(a).density*M_PI/6*std::pow(2*ra, 3);
            // (a wall: infinite radius and mass)
            double effectiveMass = ma, effectiveRadius = ra;
            if (!wall)
            {
                const double rb = 0.5*smallestOf[b];
                const double mb =
                    table.material(b).density*M_PI/6*std::pow(2*rb, 3);
                effectiveMass = ma*mb/(ma + mb);
                effectiveRadius = ra*rb/(ra + rb);
            }
            const ContactStepLimit limit = contactStepLimit
            (
                table.pair(a, b), effectiveMass, effectiveRadius,
                maxImpactSpeed
            );
            rule.contactTime = std::min(rule.contactTime, limit.contactTime);
            if (limit.dampedLimit() < rule.dampedLimit)
            {
                rule.dampedLimit = limit.dampedLimit();
                rule.dampedPair =
                    table.material(a).name + "-" + table.material(b).name;
            }
        }
    }
    rule.stableLimit = std::min
    ({
        maxRayleighFraction*rule.rayleighTime,
        rule.contactTime/minStepsPerContact,
        rule.dampedLimit
    });
    rule.defaultStep = std::min
    ({
        defaultRayleighFraction*rule.rayleighTime,
        rule.contactTime/minStepsPerContact,
        dampedStepFraction*rule.dampedLimit
    });
    return rule;
}

} // namespace dem
