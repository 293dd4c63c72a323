#pragma once
// Which velocity the dashpots see (the Kernel's option --dashpot-velocity). The forces of a step
// are computed after the drift, at x(t + dt), when the velocity array holds v(t + dt/2):
//  - halfStep: the dashpots see v(t + dt/2), as in MercuryDPM and LIGGGHTS; the dissipation lags by
//    half a step, so the restitution is first order in dt;
//  - predicted: they see v(t + dt/2) + dt/2 a(t), the full-step velocity predicted from the last
//    step's forces (second order). The springs' increments keep v(t + dt/2) in both: it is the
//    mean velocity over the step, so dt v(t + dt/2) is the displacement to second order.
#include <string>
#include <vector>

namespace dpm {

enum class DashpotVelocity { halfStep, predicted };

inline std::vector<std::string> dashpotVelocityNames() { return {"half-step", "predicted"}; }
// The choice of this name (one of dashpotVelocityNames(); Options has checked it).
inline DashpotVelocity dashpotVelocityOf(const std::string& name) {
  return name == "predicted" ? DashpotVelocity::predicted : DashpotVelocity::halfStep;
}

}  // namespace dpm
