// burdenFoam DEM core: basic types shared by every unit.
// Plain C++17 + Eigen; no OpenFOAM dependency.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace dem
{

using Vec3 = Eigen::Vector3d;
using Label = std::int64_t;   // particle ids are unique over a whole run

constexpr double pi = 3.14159265358979323846;

} // namespace dem
