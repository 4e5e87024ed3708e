// Time-step limits of the DEM (doc/theory.md §2).
//
//   Rayleigh time  T_R = pi R sqrt(rho/G)/(0.1631 nu + 0.8766)
//   Hertz contact time at impact speed v:
//                  t_c = 2.868 (m*^2/(R* E*^2 v))^(1/5)
//
// Limits of a material pair, at the largest overlap of an impact at the
// case's maxImpactSpeed, d_max = (15 m* v^2/(16 E* sqrt(R*)))^(2/5)
// (Hertz; Johnson, Contact Mechanics, 1985):
// - stability of the springs: w dt < 2 for the normal spring,
//   Sn = 2 E* sqrt(R* d_max) on m*, and w dt < sqrt 2 for the tangential
//   one, St = 8 G* sqrt(R* d_max) on the tangential mass of spheres that
//   roll, 2/7 m*. Velocity Verlet with the relaxed damping of
//   HertzMindlin.H is stable within these at any damping (the normal
//   relaxation keeps the undamped w dt < 2, the tangential one, which
//   relaxes the damping but not the spring, at worst sqrt 2);
// - restitution: at least stepsForRestitution(e) steps per Hertz contact
//   time t_c, so that the rebound is within 1% of the set e from any
//   start phase of the contact within a step (measured over 20 phases,
//   sphere on wall and sphere on sphere; test
//   StepRule.reboundsWithinOnePercentAtTheDefaultStepFromAnyPhase).
//
// The default step is the least of 20% of T_R of the smallest particle,
// t_c/stepsForRestitution(e) of every pair and 75% of the spring limit. A
// given step above 40% of T_R, above t_c/5 or above the spring limit
// itself is refused.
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
    double normalLimit;         // normal spring, s
    double tangentialLimit;     // tangential spring, s
    double restitutionLimit;    // t_c/stepsForRestitution(e), s

    double springLimit() const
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

// Steps per Hertz contact time the integrator needs to rebound within 1%
// of e from any start phase (a plastic contact, e = 0: with no rebound at
// all, from 24 steps). Measured 2026-12-24 at 6-64 steps per contact; the
// value for a range of e is the worst of its measured points.
int stepsForRestitution(double restitution);

// The step rule of a case: the limits over every pair of materials that
// can touch (the smallest particle of each particle material against the
// smallest of every other and against each wall material) at the largest
// impact speed, the stable limit a given step must keep below, and the
// default step (see above), T_R of the smallest particle.
struct StepRule
{
    double rayleighTime;        // of the smallest particle
    double contactTime;         // the shortest Hertz contact
    double springLimit;         // the tightest spring stability limit
    std::string springPair;     // whose it is ("DRI-steel")
    double restitutionLimit;    // the tightest t_c/stepsForRestitution(e)
    std::string restitutionPair;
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
constexpr double springStepFraction = 0.75;
constexpr double maxRayleighFraction = 0.4;
constexpr double minStepsPerContact = 5;
// A given step below this fraction of the limit is refused as a typo (a
// second would take over 1e10 steps).
constexpr double minStepFraction = 1e-6;

} // namespace dem
