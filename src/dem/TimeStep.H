// Time-step limits of the DEM (SPEC §2).
//
//   Rayleigh time  T_R = pi R sqrt(rho/G)/(0.1631 nu + 0.8766)
//   Hertz contact time at impact speed v:
//                  t_c = 2.868 (m*^2/(R* E*^2 v))^(1/5)
//
// The default step is 20% of T_R of the smallest particle (or less, if that
// would resolve the shortest Hertz contact at the largest expected impact
// speed with fewer than 5 steps). A given step above 40% of T_R or above a
// fifth of that contact time is refused: velocity Verlet integrates a Hertz
// contact stably only with several steps per contact, and the restitution
// it achieves drifts from the set value below about 5.
#pragma once

#include "Material.H"

namespace dem
{

double rayleighTime(const Material& m, double radius);

double hertzContactTime
(
    double effectiveMass,
    double effectiveRadius,
    double effectiveYoungs,
    double impactSpeed
);

constexpr double defaultRayleighFraction = 0.2;
constexpr double maxRayleighFraction = 0.4;
constexpr double minStepsPerContact = 5;
// A given step below this fraction of the limit is refused as a typo (a
// second would take over 1e10 steps).
constexpr double minStepFraction = 1e-6;

} // namespace dem
