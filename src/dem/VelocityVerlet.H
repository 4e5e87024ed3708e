// Velocity-Verlet integration of the moving particles (doc/theory.md §2).
//
// One step of length dt is a half kick, a drift, the new loads, a half
// kick (System::step):
//   v += dt/2 (F + Fe)/m,  w += dt/2 T/I   (halfKick)
//   x += dt v                               (drift)
// with Fe the external force (ParticleStore::externalForce, the gas in
// coupled runs) as it is at the kick, so a force set between two steps
// acts, constant, over the whole of the next one (both its half kicks).
//
// Rolling friction acts per particle after the other torques in each half
// kick: if the sum of its contacts' limits mu_r |Fn| Rr can stop the spin
// within the half step, the spin is set to zero (static rolling friction,
// with a torque below the limit); otherwise the sum of the contacts'
// directional torques Tr acts, bringing the spin component along -Tr to
// zero at most, never past it. So the torque never exceeds its limit, never
// reverses the rolling, and a resting heap comes to rest instead of
// jittering.
#pragma once

#include "ParticleStore.H"

#include <vector>

namespace dem
{

void halfKick(ParticleStore& p, const std::vector<int>& moving, double halfStep);

void drift(ParticleStore& p, const std::vector<int>& moving, double dt);

} // namespace dem
