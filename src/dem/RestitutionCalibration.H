// Damping coefficient beta that gives a set coefficient of restitution for a
// Hertz contact with the 2 sqrt(5/6) beta sqrt(Sn m*) damping of doc/theory.md §2.
//
// With Sn = 2 E* sqrt(R* delta) and Fn = 4/3 E* sqrt(R*) delta^(3/2), scaling
// delta by L and time by sqrt(m*/(kn sqrt(L))) (kn = 4/3 E* sqrt(R*)) turns
// the normal equation of motion into the parameter-free form
//
//     x'' = -max(0, x^(3/2) + c x^(1/4) x'),    c = -sqrt(5) beta,
//
// with x(0) = 0, x'(0) = 1; so the restitution depends on beta only, not on
// impact speed, sizes or stiffness. The max(0, .) is the clamp that forbids
// an attractive normal force at the end of the contact: physically sound,
// but with the textbook beta = ln e / sqrt(ln^2 e + pi^2) it rebounds too
// fast (e = 0.5 gives about 0.55). We therefore solve this equation once per
// material pair and pick the beta whose clamped rebound equals the set e.
#pragma once

namespace dem
{

// Textbook value ln e / sqrt(ln^2 e + pi^2) (negative for e < 1).
double textbookDampingBeta(double restitution);

// Rebound speed over impact speed of the dimensionless contact above.
double hertzRestitution(double beta, bool clampAttraction);

// beta (<= 0) such that hertzRestitution(beta, true) == restitution
// (to the integrator's accuracy, about 1e-6).
double clampedDampingBeta(double restitution);

// The damping of a perfectly plastic contact (e = 0): so large that its
// relaxation over a kick (HertzMindlin.H) is in the limit exp(-X) = 0 for
// any stiffness, mass and step a case can have (X above 1e80).
constexpr double plasticDampingBeta = -1e100;

} // namespace dem
