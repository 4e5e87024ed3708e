// Touching particle pairs gathered into arrays and put through the contact
// law a block at a time.
//
// Why: one contact's forces are a long chain of dependent square roots and
// divisions (distance, normal, sqrt(R* dn), sqrt(Sn m*), the spring's turn,
// the Coulomb and rolling limits). Evaluated pair by pair straight from the
// particle arrays, the core waits on that chain most of the time. Here
// System::pairForces gathers what the law needs of up to `capacity` touching
// pairs (one array per quantity), evaluate() runs the branch-free
// hertzMindlin over them in a loop of independent iterations, which the
// compiler puts into SIMD lanes, and System::pairForces scatters the loads
// back in the pairs' order, so the sums are those of the pair-by-pair loop,
// bit for bit.
#pragma once

#include "Material.H"
#include "Types.H"

namespace dem
{

struct PairContactBlock
{
    // 64 contacts of about 40 quantities stay in the L1 cache.
    static constexpr int capacity = 64;
    int size = 0;

    // Gathered: the pair, its centre distance, the particles' radii and
    // masses, vi - vj, Ri wi + Rj wj, wi - wj, the spring, and the
    // materials' coefficients.
    int pair[capacity];
    double dx[capacity], dy[capacity], dz[capacity], distance2[capacity];
    double radiusI[capacity], radiusJ[capacity];
    double massI[capacity], massJ[capacity];
    double vx[capacity], vy[capacity], vz[capacity];
    double armSpinX[capacity], armSpinY[capacity], armSpinZ[capacity];
    double spinX[capacity], spinY[capacity], spinZ[capacity];
    double springX[capacity], springY[capacity], springZ[capacity];
    double effectiveYoungs[capacity], effectiveShear[capacity];
    double dampingBeta[capacity];
    double tangentialDampingRatio[capacity];
    double slidingFriction[capacity], rollingFriction[capacity];

    // Evaluated: the loads, the new spring (in spring*), and |vc|^2 for
    // the sleeping rules.
    double fx[capacity], fy[capacity], fz[capacity];
    double tix[capacity], tiy[capacity], tiz[capacity];
    double tjx[capacity], tjy[capacity], tjz[capacity];
    double rx[capacity], ry[capacity], rz[capacity];
    double rollingLimit[capacity];
    double contactSpeed2[capacity];

    void setCoefficients(int c, const PairCoefficients& pc)
    {
        effectiveYoungs[c] = pc.effectiveYoungs;
        effectiveShear[c] = pc.effectiveShear;
        dampingBeta[c] = pc.dampingBeta;
        tangentialDampingRatio[c] = pc.tangentialDampingRatio;
        slidingFriction[c] = pc.slidingFriction;
        rollingFriction[c] = pc.rollingFriction;
    }

    Vec3 springOf(int c) const
    {
        return Vec3(springX[c], springY[c], springZ[c]);
    }
    Vec3 forceOf(int c) const { return Vec3(fx[c], fy[c], fz[c]); }
    Vec3 torqueOnIOf(int c) const { return Vec3(tix[c], tiy[c], tiz[c]); }
    Vec3 torqueOnJOf(int c) const { return Vec3(tjx[c], tjy[c], tjz[c]); }
    Vec3 rollingTorqueOf(int c) const { return Vec3(rx[c], ry[c], rz[c]); }

    // The contact law for every gathered contact, as the pair-by-pair loop
    // wrote it: normal n = d/|d|, overlap Ri + Rj - |d|, R* = RiRj/(Ri+Rj),
    // m* = mimj/(mi+mj), rolling arm 2R*, vc = vi - vj - (Ri wi + Rj wj) x n.
    void evaluate(double dt);
};

} // namespace dem
