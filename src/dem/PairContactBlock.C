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
        const ContactKinematics k = kinematicsOf(c);
        Plain3 newSpring = spring[c];
        ContactLoad load;
        hertzMindlin(coefficientsOf(c), k, dt, newSpring, load);

        spring.set(c, newSpring);
        force.set(c, load.forceOnI);
        torqueOnI.set(c, load.torqueOnI);
        torqueOnJ.set(c, load.torqueOnJ);
        rollingTorque.set(c, load.rollingTorqueOnI);
        rollingLimit[c] = load.rollingLimit;
        contactSpeed2[c] = squaredNorm(k.contactVelocity);
    }
}

} // namespace dem
