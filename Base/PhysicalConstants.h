#pragma once
// Physical constants shared by the Kernel, the drivers and the analysis.

namespace dpm {

// Standard gravity (m/s^2). The Kernel's default gravity is (0, 0, -standardGravity); a driver
// reads the gravity of its run with Simulation::gravity().
inline constexpr double standardGravity = 9.81;

}  // namespace dpm
