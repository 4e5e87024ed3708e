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
//                tangent plane keeping its length); if |Ft| > mu_s |Fn| the
//                force is put on the Coulomb cone, Ft = mu_s |Fn| t, and the
//                spring is reset to dt = -Ft/St (the sliding force is then
//                the spring's alone, so spring plus damping never exceeds
//                mu_s |Fn|).
//   torque       Ti = -Ri n x Ft on i and Tj = -Rj n x Ft on j (the force on
//                j is -Ft, applied at +Rj n).
//   rolling      Tr,i = -mu_r |Fn| Ri w_rel/|w_rel|, Tr,j = +mu_r |Fn| Rj
//                w_rel/|w_rel|, w_rel = wi - wj; scaled down when one step
//                of it alone would reverse w_rel, so a heap comes to rest.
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
    Vec3 contactVelocity;   // vc, see above
    Vec3 relativeSpin;      // wi - wj
    double rollingCompliance;   // Ri/Ii + Rj/Ij (Rj/Ij = 0 for a wall)
};

// Forces and torques of one contact.
struct ContactLoad
{
    Vec3 forceOnI;          // the force on j is -forceOnI
    Vec3 torqueOnI;
    Vec3 torqueOnJ;
    double normalForce;     // |Fn| after the clamp
};

inline void hertzMindlin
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
    const double ct = dampingFactor*std::sqrt(st*k.effectiveMass);
    Vec3 ft = -st*tangentialOverlap - ct*vt;
    const double ftLimit = c.slidingFriction*fnMag;
    const double ftMag2 = ft.squaredNorm();
    if (ftMag2 > ftLimit*ftLimit)
    {
        ft *= ftLimit/std::sqrt(ftMag2);
        tangentialOverlap = -ft/st;
    }

    load.forceOnI = fnMag*n + ft;
    const Vec3 nCrossFt = n.cross(ft);
    load.torqueOnI = -k.armI*nCrossFt;
    load.torqueOnJ = -k.armJ*nCrossFt;
    load.normalForce = fnMag;

    // Rolling friction
    const double spin = k.relativeSpin.norm();
    if (spin > 0 && c.rollingFriction > 0)
    {
        double rollingForce = c.rollingFriction*fnMag;
        // One step of this torque alone changes |w_rel| by
        // dt rollingForce (Ri/Ii + Rj/Ij): never more than |w_rel|.
        const double spinChange = dt*rollingForce*k.rollingCompliance;
        if (spinChange > spin)
        {
            rollingForce *= spin/spinChange;
        }
        const Vec3 spinDirection = k.relativeSpin/spin;
        load.torqueOnI -= rollingForce*k.armI*spinDirection;
        load.torqueOnJ += rollingForce*k.armJ*spinDirection;
    }
}

} // namespace dem
