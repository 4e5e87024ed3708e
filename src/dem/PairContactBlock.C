// PairContactBlock::evaluate, in a file of its own because of how it is
// compiled (src/dem/CMakeLists.txt):
// - -fno-math-errno -fno-trapping-math: without them GCC keeps the kernel's
//   square roots and divisions behind branches and does not put the loop
//   into SIMD lanes. With them, the lanes compute both sides of every
//   choice in hertzMindlin, and the side not taken may divide 0 by 0 (a
//   spring of zero length, a contact that does not slide). Those values
//   are never used, so the loop holds floating-point traps while it runs
//   (OpenFOAM enables them, FOAM_SIGFPE). Nothing reads errno.
// - -ffp-contract=off: no fused multiply-adds, so every build and every
//   clone below gives the same numbers, bit for bit, as the scalar kernel
//   of the wall contacts.
// On x86-64 the loop is compiled three times, for AVX-512, AVX2 and the
// build's baseline, and the loader picks the widest the processor has
// (GCC's target_clones): 8, 4 or 2 contacts per instruction.
#include "PairContactBlock.H"
#include "HertzMindlin.H"

#if defined(__x86_64__)
#include <xmmintrin.h>
#else
#include <cfenv>
#endif

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define WIDEST_SIMD_CLONES \
    __attribute__((target_clones \
    ("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define WIDEST_SIMD_CLONES
#endif

namespace dem
{

namespace
{

// Floating-point traps held (exceptions masked) for the guard's lifetime;
// the state before, flags included, is restored after.
class HeldTraps
{
public:
#if defined(__x86_64__)
    // The SIMD lanes use only MXCSR: saving and restoring it is cheap.
    HeldTraps() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | maskAll); }
    ~HeldTraps() { _mm_setcsr(saved_); }
private:
    static constexpr unsigned maskAll = 0x1f80;   // the six mask bits
    unsigned saved_;
#else
    HeldTraps() { std::feholdexcept(&saved_); }
    ~HeldTraps() { std::fesetenv(&saved_); }
private:
    std::fenv_t saved_;
#endif
public:
    HeldTraps(const HeldTraps&) = delete;
    HeldTraps& operator=(const HeldTraps&) = delete;
};

} // namespace

WIDEST_SIMD_CLONES void PairContactBlock::evaluate(double dt)
{
    const HeldTraps heldTraps;
    const int n = size;   // a local bound: the stores cannot change it
    for (int c = 0; c < n; ++c)
    {
        const double distance = std::sqrt(distance2[c]);
        const double ri = radiusI[c], rj = radiusJ[c];
        const double radiusSum = ri + rj;

        ContactKinematics k;
        k.normal = Plain3(dx[c], dy[c], dz[c])*(1/distance);
        k.overlap = radiusSum - distance;
        k.effectiveRadius = ri*rj/radiusSum;
        k.effectiveMass = massI[c]*massJ[c]/(massI[c] + massJ[c]);
        k.armI = ri;
        k.armJ = rj;
        k.rollingArm = 2*k.effectiveRadius;
        k.contactVelocity = Plain3(vx[c], vy[c], vz[c])
          - cross(Plain3(armSpinX[c], armSpinY[c], armSpinZ[c]), k.normal);
        k.relativeSpin = Plain3(spinX[c], spinY[c], spinZ[c]);

        PairCoefficients coefficients;
        coefficients.effectiveYoungs = effectiveYoungs[c];
        coefficients.effectiveShear = effectiveShear[c];
        coefficients.dampingBeta = dampingBeta[c];
        coefficients.tangentialDampingRatio = tangentialDampingRatio[c];
        coefficients.slidingFriction = slidingFriction[c];
        coefficients.rollingFriction = rollingFriction[c];

        Plain3 spring(springX[c], springY[c], springZ[c]);
        ContactLoad load;
        hertzMindlin(coefficients, k, dt, spring, load);

        springX[c] = spring.x;
        springY[c] = spring.y;
        springZ[c] = spring.z;
        fx[c] = load.forceOnI.x;
        fy[c] = load.forceOnI.y;
        fz[c] = load.forceOnI.z;
        tix[c] = load.torqueOnI.x;
        tiy[c] = load.torqueOnI.y;
        tiz[c] = load.torqueOnI.z;
        tjx[c] = load.torqueOnJ.x;
        tjy[c] = load.torqueOnJ.y;
        tjz[c] = load.torqueOnJ.z;
        rx[c] = load.rollingTorqueOnI.x;
        ry[c] = load.rollingTorqueOnI.y;
        rz[c] = load.rollingTorqueOnI.z;
        rollingLimit[c] = load.rollingLimit;
        contactSpeed2[c] = squaredNorm(k.contactVelocity);
    }
}

} // namespace dem
