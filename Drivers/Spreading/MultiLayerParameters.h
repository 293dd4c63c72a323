#pragma once
// The options of multi-layer spreading on top of the spreading scene's: which tool, how many
// layers, how much powder each later layer gets, and how the tool returns to its start.
#include <string>

#include "Drivers/Spreading/SpreadingParameters.h"
#include "Kernel/Options.h"

namespace dpm {

struct MultiLayerParameters {
  std::string tool = "blade";
  int layers = 3;
  double doseVolume = 0.0;   // solid volume of each later dose; 0: that of the first heap (--powder-volume)
  double returnSpeed = 0.5;  // m/s, of the tool's lift, way back and lowering
  double liftHeight = 0.2e-3;  // m, the tool's clearance above its next spreading height on the way back

  void addOptions(Options& o);
  // Sets the dose (the first heap's volume unless given) and checks what the layers ask of memory.
  void finalise(const SpreadingParameters& scene);
};

}  // namespace dpm
