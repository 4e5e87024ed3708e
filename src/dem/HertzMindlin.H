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
//                Integrated over the step (doc/theory.md §2, "the contact
//                over a step"): velocity Verlet applies the force sampled
//                at the positions for the whole kick around them, so the
//                damping of a contact that starts inside a kick, and a
//                damping that changes the velocity within it, give a
//                restitution that depends on where in the step the contact
//                starts (e 0.5: -4% to +4% at 9 steps a contact, e 0.1 -38%
//                to -1%). Two corrections of the damping make it nearly
//                independent of that phase (every e from 0.01 to 1 within
//                1% at the default step of TimeStep.H, 8 steps a contact
//                for e >= 0.3):
//                - a window mean: dn^(1/4) (in Sn) is replaced by its mean
//                  over the kick, dn(s) = dn + u s for |s| < dt/2 with
//                  u = -vc.n the approach speed, dn clipped at 0 (pairs
//                  whose window reaches contact are damped before they
//                  overlap);
//                - relaxation: over a kick of length dt with the elastic
//                  force F and damping c held, the approach speed relaxes
//                  as u' = -F/m* - (c/m*) u, whose exact impulse is that of
//                  phi(X) (F + c u), phi(X) = (1 - exp(-X))/X,
//                  X = c dt/m*. The explicit force F + c u is its X -> 0
//                  limit; with phi the scheme is stable for any damping
//                  (w dt < 2).
//                A perfectly plastic contact (e = 0, infinite damping) takes
//                F + m* u/dt instead: the relaxed damping's limit, which
//                stops the approach within the kick, with the elastic
//                force left whole so that it carries a steady load (the
//                relaxed F would vanish with X -> infinity).
//                The elastic force is the sampled one, so that an undamped
//                contact keeps velocity Verlet's conservation of energy.
//                The price of the relaxation: it assumes the contact's
//                force is the pair's only one, so a contact that carries a
//                steady load (a resting bed) transmits phi(X) of its Hertz
//                force and settles at an overlap larger by phi^(-2/3); at
//                the default step phi is 0.97 for a resting DRI heap
//                (e 0.5) and about 0.9 for e 0.01-0.1 (TimeStep.H), and it
//                tends to 1 as dt -> 0. Relaxing the damping term alone
//                instead is first-order biased (+37% at e 0.1 and 7 steps
//                a contact); relaxing the unbalanced part alone would need
//                the pair's net force of the last step.
//                Both corrections vanish as dt -> 0.
//   tangential   Ft = -St dt - ct vt,  St = 8 G* sqrt(R* dn),
//                ct = -2 sqrt(5/6) beta sqrt(St m*), relaxed as the normal
//                damping is (ct phi(ct dt/mt), mt = 2/7 m* the tangential
//                mass of rolling spheres: stable for wt dt < sqrt 2 at any
//                damping),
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

// The mean over the kick |s| < dt/2 of max(0, dn + u s)^(1/4), written so
// that no difference of nearly equal numbers is taken: with a = hi^(1/4),
// b = lo^(1/4) (hi, lo the clipped overlaps at the window's ends)
// hi^(5/4) - lo^(5/4) = (hi - lo)(a^4 + a^3 b + a^2 b^2 + a b^3 + b^4)
// /((a + b)(a^2 + b^2)), and hi - lo is the window's length in contact.
// For u = 0 it is dn^(1/4).
inline __attribute__((always_inline)) double meanQuarterPowerOfOverlap
(
    double overlap, double approachSpeed, double dt
)
{
    const double reach = 0.5*dt*std::abs(approachSpeed);
    const double hi = std::max(overlap + reach, 0.0);
    const double lo = std::max(overlap - reach, 0.0);
    const bool inside = overlap >= reach;
    const bool partly = reach > 0 && overlap > -reach;
    const double inContact = select
    (
        inside, 1.0,
        select(partly, (overlap + reach)/select(partly, 2*reach, 1.0), 0.0)
    );
    const double a2 = std::sqrt(hi), b2 = std::sqrt(lo);
    const double a = std::sqrt(a2), b = std::sqrt(b2);
    const bool any = a > 0;
    const double sumOfFourth =
        a2*a2 + a2*a*b + a2*b2 + a*b2*b + b2*b2;
    return select
    (
        any,
        inContact*sumOfFourth/(1.25*select(any, (a + b)*(a2 + b2), 1.0)),
        0.0
    );
}

// phi(X) = (1 - exp(-X))/X, X >= 0: the share of its explicit impulse that
// a damped kick keeps (see the normal force above). exp(X) is taken as
// P4(X/8)^8 (P4 its Taylor polynomial of degree 4: relative error below
// 1e-6 for X < 1, and exp(-X) itself below 4e-4 beyond), because the
// contact loop runs in SIMD lanes and the C library's exp has no SIMD form
// there; X is capped at 700 inside it (exp(-700) is 0 to double precision).
inline __attribute__((always_inline)) double relaxation(double x)
{
    const double y = std::min(x, 700.0)*0.125;
    const double p = 1 + y*(1 + y*(0.5 + y*(1.0/6 + y*(1.0/24))));
    const double p2 = p*p, p4 = p2*p2, expX = p4*p4;
    const bool small = x < 1e-3;
    return select
    (
        small, 1 - x*(0.5 - x*(1.0/6)), (1 - 1/expX)/select(small, 1.0, x)
    );
}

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
    const double overlap = std::max(k.overlap, 0.0);
    const double rootR = std::sqrt(k.effectiveRadius);
    const double rootRd = rootR*std::sqrt(overlap);

    // Normal: the damping with the window mean of dn^(1/4) over the kick.
    const double normalSpeed = dot(k.contactVelocity, n);
    const double sn = 2*c.effectiveYoungs*rootRd;
    const double elastic = 2.0/3.0*sn*overlap;    // 4/3 E* sqrt(R*) dn^1.5
    const double dampingFactor = -2*std::sqrt(5.0/6.0)*c.dampingBeta;
    const double cn = dampingFactor*std::sqrt
    (
        2*c.effectiveYoungs*rootR*k.effectiveMass
    )*meanQuarterPowerOfOverlap(k.overlap, -normalSpeed, dt);
    // A plastic contact (e = 0): the damping's relaxed limit, the force
    // that stops the approach within the kick, while the elastic force,
    // unrelaxed, carries a steady load.
    const bool windowInContact = cn > 0;
    const double stopping = select
    (
        windowInContact && dt > 0,
        -k.effectiveMass*normalSpeed/select(dt > 0, dt, 1.0), 0.0
    );
    const double fnMag = select
    (
        c.plastic,
        std::max(elastic + stopping, 0.0),
        relaxation(cn*dt/k.effectiveMass)
       *std::max(elastic - cn*normalSpeed, 0.0)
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
    // (a pair loaded before it overlaps, see above, has no spring yet)
    const Plain3 spring = select
    (
        k.overlap > 0, turned*lengthScale + vt*dt, Plain3::zero()
    );

    const double st = 8*c.effectiveShear*rootRd;
    // sqrt(St/Sn) of the damping at this overlap, relaxed over the kick
    const double ctSample = dampingFactor*c.tangentialDampingRatio
       *std::sqrt(sn*k.effectiveMass);
    const double ct = ctSample
       *relaxation(ctSample*dt/(2.0/7.0*k.effectiveMass));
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
    tangentialOverlap =
        select(sliding, -slidingForce/select(sliding, st, 1), spring);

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
