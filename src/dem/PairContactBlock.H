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

#include "HertzMindlin.H"

namespace dem
{

struct PairContactBlock
{
    // 64 contacts of about 40 quantities stay in the L1 cache.
    static constexpr int capacity = 64;

    // A 3-vector per contact, one array per component.
    struct Lanes3
    {
        double x[capacity], y[capacity], z[capacity];

        void set(int c, const Plain3& v)
        {
            x[c] = v.x;
            y[c] = v.y;
            z[c] = v.z;
        }
        void set(int c, const Vec3& v) { set(c, Plain3(v)); }
        Plain3 operator[](int c) const { return Plain3(x[c], y[c], z[c]); }
    };

    int size = 0;

    // Gathered: the pair, d = xi - xj and |d|^2, the particles' radii and
    // masses, vi - vj, Ri wi + Rj wj, wi - wj, the spring, and the
    // materials' coefficients.
    int pair[capacity];
    Lanes3 separation;
    double distance2[capacity];
    double radiusI[capacity], radiusJ[capacity];
    double massI[capacity], massJ[capacity];
    Lanes3 velocity, armSpin, spin;
    Lanes3 spring;
    double effectiveYoungs[capacity], effectiveShear[capacity];
    double dampingBeta[capacity];
    bool plastic[capacity];
    double tangentialDampingRatio[capacity];
    double slidingFriction[capacity], rollingFriction[capacity];

    // Evaluated: the loads, the new spring (in spring), and |vc|^2 for the
    // sleeping rules.
    Lanes3 force, torqueOnI, torqueOnJ, rollingTorque;
    double rollingLimit[capacity];
    double contactSpeed2[capacity];

    void setCoefficients(int c, const PairCoefficients& pc)
    {
        effectiveYoungs[c] = pc.effectiveYoungs;
        effectiveShear[c] = pc.effectiveShear;
        dampingBeta[c] = pc.dampingBeta;
        plastic[c] = pc.plastic;
        tangentialDampingRatio[c] = pc.tangentialDampingRatio;
        slidingFriction[c] = pc.slidingFriction;
        rollingFriction[c] = pc.rollingFriction;
    }

    PairCoefficients coefficientsOf(int c) const
    {
        PairCoefficients pc;
        pc.effectiveYoungs = effectiveYoungs[c];
        pc.effectiveShear = effectiveShear[c];
        pc.dampingBeta = dampingBeta[c];
        pc.plastic = plastic[c];
        pc.tangentialDampingRatio = tangentialDampingRatio[c];
        pc.slidingFriction = slidingFriction[c];
        pc.rollingFriction = rollingFriction[c];
        return pc;
    }

    // What the contact law needs of contact c, as the pair-by-pair loop
    // wrote it: normal n = d/|d|, overlap Ri + Rj - |d|, R* = RiRj/(Ri+Rj),
    // m* = mimj/(mi+mj), rolling arm 2R*, vc = vi - vj - (Ri wi + Rj wj) x n.
    ContactKinematics kinematicsOf(int c) const
    {
        const double distance = std::sqrt(distance2[c]);
        const double ri = radiusI[c], rj = radiusJ[c];
        const double radiusSum = ri + rj;
        ContactKinematics k;
        k.normal = separation[c]*(1/distance);
        k.overlap = radiusSum - distance;
        k.effectiveRadius = ri*rj/radiusSum;
        k.effectiveMass = massI[c]*massJ[c]/(massI[c] + massJ[c]);
        k.armI = ri;
        k.armJ = rj;
        k.rollingArm = 2*k.effectiveRadius;
        k.contactVelocity = velocity[c] - cross(armSpin[c], k.normal);
        k.relativeSpin = spin[c];
        return k;
    }

    // The contact law for every gathered contact.
    void evaluate(double dt);
};

} // namespace dem
