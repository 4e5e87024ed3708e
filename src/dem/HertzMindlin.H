// Hertz-Mindlin contact with constant directional torque rolling friction:
// the contact law of the paper's Table 1 (SPEC section 2), as EDEM uses it.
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
//                reverses the particle's spin (System.H): a contact-by-
//                contact limit lets several contacts together overshoot,
//                and a resting heap then jitters.
#pragma once

#include "Material.H"
#include "Types.H"

#include <cmath>

namespace dem
{

// What the caller knows of a touching pair.
struct ContactKinematics
{
    Vec3 normal;            // unit, from j to i
    double overlap;         // > 0
    double effectiveRadius; // R*
    double effectiveMass;   // m*
    double armI;            // Ri, lever of the contact point on i
    double armJ;            // Rj, 0 for a wall
    double rollingArm;      // Rr: 2 R* for two particles, Ri for a wall
    Vec3 contactVelocity;   // vc, see above
    Vec3 relativeSpin;      // wi - wj
};

// Forces and torques of one contact.
struct ContactLoad
{
    Vec3 forceOnI;          // the force on j is -forceOnI
    Vec3 torqueOnI;
    Vec3 torqueOnJ;
    Vec3 rollingTorqueOnI;
    Vec3 rollingTorqueOnJ;
    double rollingLimit;    // mu_r |Fn| Rr, also when nothing rolls
    double normalForce;     // |Fn| after the clamp
};

// Inlined into the contact loops: a call per contact costs more than the
// force itself.
inline __attribute__((always_inline)) void hertzMindlin
(
    const PairCoefficients& c,
    const ContactKinematics& k,
    double dt,
    Vec3& tangentialOverlap,
    ContactLoad& load
)
{
    const Vec3& n = k.normal;
    const double rootRd = std::sqrt(k.effectiveRadius*k.overlap);

    // Normal
    const double sn = 2*c.effectiveYoungs*rootRd;
    const double normalSpeed = k.contactVelocity.dot(n);
    const double dampingFactor = -2*std::sqrt(5.0/6.0)*c.dampingBeta;
    const double cn = dampingFactor*std::sqrt(sn*k.effectiveMass);
    const double fnMag = std::max
    (
        2.0/3.0*sn*k.overlap - cn*normalSpeed,   // 4/3 E* sqrt(R*) dn^1.5
        0.0
    );

    // Tangential: turn the spring into the current tangent plane, keeping
    // its length, then add this step's tangential displacement.
    const Vec3 vt = k.contactVelocity - normalSpeed*n;
    const double oldLength2 = tangentialOverlap.squaredNorm();
    if (oldLength2 > 0)
    {
        tangentialOverlap -= tangentialOverlap.dot(n)*n;
        const double newLength2 = tangentialOverlap.squaredNorm();
        if (newLength2 > 0)
        {
            tangentialOverlap *= std::sqrt(oldLength2/newLength2);
        }
    }
    tangentialOverlap += vt*dt;

    const double st = 8*c.effectiveShear*rootRd;
    const double ct = cn*c.tangentialDampingRatio;  // sqrt(St/Sn) cn
    const double ftLimit = c.slidingFriction*fnMag;
    Vec3 ft = -st*tangentialOverlap;
    const double springMag2 = ft.squaredNorm();
    if (springMag2 > ftLimit*ftLimit)
    {
        // Sliding: the spring is put back on the Coulomb cone.
        ft *= ftLimit/std::sqrt(springMag2);
        tangentialOverlap = -ft/st;
    }
    else
    {
        // Sticking: spring plus damping, capped at the Coulomb limit
        // without storing the damping part in the spring (that would turn
        // dissipated work into elastic energy and let a resting heap creep).
        ft -= ct*vt;
        const double ftMag2 = ft.squaredNorm();
        if (ftMag2 > ftLimit*ftLimit)
        {
            ft *= ftLimit/std::sqrt(ftMag2);
        }
    }

    load.forceOnI = fnMag*n + ft;
    const Vec3 nCrossFt = n.cross(ft);
    load.torqueOnI = -k.armI*nCrossFt;
    load.torqueOnJ = -k.armJ*nCrossFt;
    load.normalForce = fnMag;

    // Rolling friction
    load.rollingLimit = c.rollingFriction*fnMag*k.rollingArm;
    const double spin = k.relativeSpin.norm();
    if (spin > 0 && load.rollingLimit > 0)
    {
        load.rollingTorqueOnI = -load.rollingLimit/spin*k.relativeSpin;
        load.rollingTorqueOnJ = -load.rollingTorqueOnI;
    }
    else
    {
        load.rollingTorqueOnI.setZero();
        load.rollingTorqueOnJ.setZero();
    }
}

} // namespace dem
