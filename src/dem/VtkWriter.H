// Particle output that ParaView opens: VTK XML PolyData (.vtp) per written
// time, one vertex per particle with id, diameter, velocity, angular
// velocity, size class, material and whether it sleeps, in single
// precision, binary and zlib-compressed; and a ParaView collection (.pvd)
// listing the times, so the series plays as an animation.
#pragma once

#include "ParticleStore.H"

#include <string>
#include <utility>
#include <vector>

namespace dem
{

// Both write beside the file and rename it into place, so a file under its
// own name is always whole; a failed write throws std::runtime_error.
void writeParticlesVtp(const std::string& fileName, const ParticleStore& p);

// Whether a VTK XML file ends as a whole one does (a file cut short by a
// full disk or a stop does not).
bool completeVtkFile(const std::string& fileName);

// (time, file relative to the .pvd) pairs, in time order.
void writePvd
(
    const std::string& fileName,
    const std::vector<std::pair<double, std::string>>& entries
);

} // namespace dem
