// Particle output that ParaView opens: VTK XML PolyData (.vtp) per written
// time, one vertex per particle with id, diameter, velocity, angular
// velocity, size class and material; and a ParaView collection (.pvd)
// listing the times, so the series plays as an animation.
#pragma once

#include "ParticleStore.H"

#include <string>
#include <utility>
#include <vector>

namespace dem
{

void writeParticlesVtp(const std::string& fileName, const ParticleStore& p);

// (time, file relative to the .pvd) pairs, in time order.
void writePvd
(
    const std::string& fileName,
    const std::vector<std::pair<double, std::string>>& entries
);

} // namespace dem
