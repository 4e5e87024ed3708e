#include "TimeStep.H"

#include <cmath>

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

} // namespace dem
