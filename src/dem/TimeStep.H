// Time-step limits of the DEM (doc/theory.md §2).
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
//
// Damped contact limit. Velocity Verlet evaluates the damping force with
// the half-step velocity; for a linear oscillator of frequency w and
// damping ratio z that is stable for w dt < 2 (sqrt(1 + z^2) - z), and it
// keeps the damping of an over-damped contact (z > 1: e below about 0.1
// with the clamped calibration) from reversing the velocity within one
// step for w dt < 1/(2 z); without it such a contact leaves at several
// times its set restitution. The limit of a material pair takes both for the normal
// spring, Sn = 2 E* sqrt(R* d_max) on m* with z = sqrt(5/6) |beta|, and for
// the tangential one, St = 8 G* sqrt(R* d_max) on the tangential mass of
// spheres that roll, 2/7 m*, with z_t = sqrt(7/2) z (the tangential
// damping is sqrt(St/Sn) times the normal one), at the largest overlap of
// an impact at the given speed, d_max = (15 m* v^2/(16 E* sqrt(R*)))^(2/5)
// (Hertz; Johnson, Contact Mechanics, 1985). The default step keeps
// within dampedStepFraction of it; a given step above the limit itself is
// refused.
#pragma once

#include "Material.H"
#include "SizeClass.H"

#include <string>
#include <vector>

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

// The step limits of a contact of one material pair at an impact speed.
struct ContactStepLimit
{
    double contactTime;         // Hertz t_c
    double normalLimit;         // damped normal spring, s
    double tangentialLimit;     // damped tangential spring, s

    double dampedLimit() const
    {
        return normalLimit < tangentialLimit ? normalLimit : tangentialLimit;
    }
};

ContactStepLimit contactStepLimit
(
    const PairCoefficients& pair,
    double effectiveMass,
    double effectiveRadius,
    double impactSpeed
);

// The step rule of a case: the limits over every pair of materials that
// can touch (the smallest particle of each particle material against the
// smallest of every other and against each wall material) at the largest
// impact speed, the stable limit a given step must keep below, and the
// default step: min(20% T_R, t_c/5, dampedStepFraction x the damped limit),
// T_R of the smallest particle.
struct StepRule
{
    double rayleighTime;        // of the smallest particle
    double contactTime;         // the shortest Hertz contact
    double dampedLimit;         // the tightest damped contact limit
    std::string dampedPair;     // whose it is ("DRI-steel")
    double stableLimit;         // a given step above it is refused
    double defaultStep;
};

StepRule stepRule
(
    const MaterialTable& materials,
    const std::vector<SizeClass>& sizeClasses,
    double maxImpactSpeed
);

constexpr double defaultRayleighFraction = 0.2;
constexpr double dampedStepFraction = 0.75;
constexpr double maxRayleighFraction = 0.4;
constexpr double minStepsPerContact = 5;
// A given step below this fraction of the limit is refused as a typo (a
// second would take over 1e10 steps).
constexpr double minStepFraction = 1e-6;

} // namespace dem
