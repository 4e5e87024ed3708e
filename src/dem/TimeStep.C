#include "TimeStep.H"

#include <algorithm>
#include <cmath>
#include <iterator>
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

int stepsForRestitution(double e)
{
    // (e, steps): the rebound within 1% of e at every measured step count
    // from `steps` up, for every e in [e, the row above)
    static const struct { double restitution; int steps; } table[] =
    {
        {0.3, 8}, {0.2, 10}, {0.1, 14}, {0.05, 20}, {0.02, 32}, {0, 48}
    };
    for (const auto& row : table)
    {
        if (e >= row.restitution)
        {
            return row.steps;
        }
    }
    return table[std::size(table) - 1].steps;
}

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
    ContactStepLimit limit;
    limit.contactTime = hertzContactTime(m, R, E, impactSpeed);
    limit.normalLimit = 2/std::sqrt(normalStiffness/m);
    limit.tangentialLimit =
        std::sqrt(2.0)/std::sqrt(tangentialStiffness/(2.0/7.0*m));
    limit.restitutionLimit =
        limit.contactTime/stepsForRestitution(pair.restitution);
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
    rule.springLimit = none;
    rule.restitutionLimit = none;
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
            const std::string pairName =
                table.material(a).name + "-" + table.material(b).name;
            if (limit.springLimit() < rule.springLimit)
            {
                rule.springLimit = limit.springLimit();
                rule.springPair = pairName;
            }
            if (limit.restitutionLimit < rule.restitutionLimit)
            {
                rule.restitutionLimit = limit.restitutionLimit;
                rule.restitutionPair = pairName;
            }
        }
    }
    rule.stableLimit = std::min
    ({
        maxRayleighFraction*rule.rayleighTime,
        rule.contactTime/minStepsPerContact,
        rule.springLimit
    });
    rule.defaultStep = std::min
    ({
        defaultRayleighFraction*rule.rayleighTime,
        rule.restitutionLimit,
        springStepFraction*rule.springLimit
    });
    return rule;
}

} // namespace dem
