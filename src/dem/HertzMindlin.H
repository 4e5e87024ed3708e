// Hertz-Mindlin contact with constant directional torque rolling friction:
// the contact law of the paper's Table 1 (doc/theory.md §2), as EDEM uses it.
//
// For a contact between body i and body j (j may be a wall: infinite radius
// and mass), with unit normal n pointing from j to i, overlap dn > 0,
// effective radius R* and mass m* (1/R* = 1/Ri + 1/Rj, 1/m* = 1/mi + 1/mj),
// relative velocity of the contact point vc = vi - vj - (Ri wi + Rj wj) x n
// split into vn = (vc.n) n and vt = vc - vn:
//
//   normal       Fn = [4/3 E* sqrt(R*) dn^(3/2) - cn (vc.n)] n,
//                cn = -2 sqrt(5/6) beta sqrt(Sn m*),  Sn = 2 E* sqrt(R* dn),
//                clamped so that the normal force is never attractive; beta
//                is calibrated so this clamped contact rebounds with the set
//                e (RestitutionCalibration.H).
//   tangential   Ft = -St dt - ct vt,  St = 8 G* sqrt(R* dn),
//                ct = -2 sqrt(5/6) beta sqrt(St m*),
//                dt the tangential overlap accumulated over the contact's
//                life (dt += vt dt each step, turned into the current
//                tangent plane keeping its length); if the spring force
//                St |dt| exceeds mu_s |Fn| the contact slides: the spring is
//                reset onto the Coulomb cone, St |dt| = mu_s |Fn|, and the
//                force is the spring's alone; else spring plus damping,
//                capped at mu_s |Fn|. Either way |Ft| <= mu_s |Fn|.
//   torque       Ti = -Ri n x Ft on i and Tj = -Rj n x Ft on j (the force on
//                j is -Ft, applied at +Rj n).
//   rolling      Tr,i = -mu_r |Fn| Rr w_rel/|w_rel| = -Tr,j, w_rel = wi - wj,
//                with the rolling arm Rr = Ri for a wall (the paper's
//                -mu_r |Fn| Ri w_rel/|w_rel|) and Rr = 2 R* for two
//                particles: that equals Ri for equal spheres, and unlike
//                Ri on i with Rj on j it keeps the torque pair dissipative,
//                Tr,i.wi + Tr,j.wj = -mu_r |Fn| Rr |w_rel| <= 0 (with Ri
//                and Rj, two co-rotating unequal spheres gain energy and a
//                heap of a size mix creeps). Returned apart from the
//                other torques, because the integrator limits the sum of a
//                particle's rolling torques so that one step of it never
//                reverses the particle's spin (VelocityVerlet.H): a contact-by-
//                contact limit lets several contacts together overshoot,
//                and a resting heap then jitters.
#pragma once

#include "Material.H"
#include "Plain3.H"

#include <cmath>

namespace dem
{

// What the caller knows of a touching pair.
struct ContactKinematics
{
    Plain3 normal;          // unit, from j to i
    double overlap;         // > 0
    double effectiveRadius; // R*
    double effectiveMass;   // m*
    double armI;            // Ri, lever of the contact point on i
    double armJ;            // Rj, 0 for a wall
    double rollingArm;      // Rr: 2 R* for two particles, Ri for a wall
    Plain3 contactVelocity; // vc, see above
    Plain3 relativeSpin;    // wi - wj
};

// Forces and torques of one contact.
struct ContactLoad
{
    Plain3 forceOnI;        // the force on j is -forceOnI
    Plain3 torqueOnI;
    Plain3 torqueOnJ;
    Plain3 rollingTorqueOnI;
    Plain3 rollingTorqueOnJ;
    double rollingLimit;    // mu_r |Fn| Rr, also when nothing rolls
    double normalForce;     // |Fn| after the clamp
};

// Inlined into the contact loops: a call per contact costs more than the
// force itself. Free of branches, so that a loop over many contacts
// (PairContactBlock.C) runs several of them at once in SIMD lanes: both
// sides of each choice are computed and one is selected, with the
// operands of the side not taken made harmless (no 0/0) for callers
// compiled with trapping floating-point exceptions. The results are those
// of the branching form, bit for bit.
inline __attribute__((always_inline)) void hertzMindlin
(
    const PairCoefficients& c,
    const ContactKinematics& k,
    double dt,
    Plain3& tangentialOverlap,
    ContactLoad& load
)
{
    const Plain3& n = k.normal;
    const double rootRd = std::sqrt(k.effectiveRadius*k.overlap);

    // Normal
    const double sn = 2*c.effectiveYoungs*rootRd;
    const double normalSpeed = dot(k.contactVelocity, n);
    const double dampingFactor = -2*std::sqrt(5.0/6.0)*c.dampingBeta;
    const double cn = dampingFactor*std::sqrt(sn*k.effectiveMass);
    const double fnMag = std::max
    (
        2.0/3.0*sn*k.overlap - cn*normalSpeed,   // 4/3 E* sqrt(R*) dn^1.5
        0.0
    );

    // Tangential: turn the spring into the current tangent plane, keeping
    // its length, then add this step's tangential displacement.
    const Plain3 vt = k.contactVelocity - normalSpeed*n;
    const Plain3& oldSpring = tangentialOverlap;
    const double oldLength2 = squaredNorm(oldSpring);
    const Plain3 turned = oldSpring - dot(oldSpring, n)*n;
    const double newLength2 = squaredNorm(turned);
    const bool keepLength = oldLength2 > 0 && newLength2 > 0;
    const double lengthScale = select
    (
        keepLength, std::sqrt(oldLength2/select(keepLength, newLength2, 1)), 1
    );
    const Plain3 spring = turned*lengthScale + vt*dt;

    const double st = 8*c.effectiveShear*rootRd;
    const double ct = cn*c.tangentialDampingRatio;  // sqrt(St/Sn) cn
    const double ftLimit = c.slidingFriction*fnMag;
    const double ftLimit2 = ftLimit*ftLimit;
    const Plain3 springForce = -st*spring;
    const double springMag2 = squaredNorm(springForce);

    // Sliding: the spring is put back on the Coulomb cone.
    const bool sliding = springMag2 > ftLimit2;
    const Plain3 slidingForce =
        springForce*(ftLimit/std::sqrt(select(sliding, springMag2, 1)));

    // Sticking: spring plus damping, capped at the Coulomb limit without
    // storing the damping part in the spring (that would turn dissipated
    // work into elastic energy and let a resting heap creep).
    const Plain3 stickingForce = springForce - ct*vt;
    const double stickingMag2 = squaredNorm(stickingForce);
    const bool capped = stickingMag2 > ftLimit2;
    const double capScale = select
    (
        capped, ftLimit/std::sqrt(select(capped, stickingMag2, 1)), 1
    );

    const Plain3 ft = select(sliding, slidingForce, stickingForce*capScale);
    tangentialOverlap = select(sliding, -slidingForce/st, spring);

    load.forceOnI = fnMag*n + ft;
    const Plain3 nCrossFt = cross(n, ft);
    load.torqueOnI = -k.armI*nCrossFt;
    load.torqueOnJ = -k.armJ*nCrossFt;
    load.normalForce = fnMag;

    // Rolling friction
    load.rollingLimit = c.rollingFriction*fnMag*k.rollingArm;
    const double spin = norm(k.relativeSpin);
    const bool rolls = spin > 0 && load.rollingLimit > 0;
    const double torquePerSpin = -load.rollingLimit/select(rolls, spin, 1);
    load.rollingTorqueOnI =
        select(rolls, torquePerSpin*k.relativeSpin, Plain3::zero());
    load.rollingTorqueOnJ = -load.rollingTorqueOnI;
}

} // namespace dem
