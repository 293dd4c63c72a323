#pragma once
// The paper's roller experiment: one spread with the counter-rotating roller
// (Drivers/Spreading/RollerTool.h).
#include "Drivers/Spreading/RollerTool.h"
#include "Drivers/Spreading/SpreadingSimulation.h"

namespace dpm {

class RollerSpreading : public SpreadingSimulation {
 public:
  RollerSpreading() : SpreadingSimulation("RollerSpreading") {}

 protected:
  std::unique_ptr<SpreadingTool> makeTool() const override { return std::make_unique<RollerTool>(); }
};

}  // namespace dpm
