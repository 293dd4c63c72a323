#pragma once
// Three-component vector used throughout the engine (Eigen's fixed-size vector).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dpm {
using Vec3 = Eigen::Vector3d;
}  // namespace dpm
