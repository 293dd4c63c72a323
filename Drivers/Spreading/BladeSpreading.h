#pragma once
// The paper's blade experiment: one spread with the blade (Drivers/Spreading/BladeTool.h).
#include "Drivers/Spreading/BladeTool.h"
#include "Drivers/Spreading/SpreadingSimulation.h"

namespace dpm {

class BladeSpreading : public SpreadingSimulation {
 public:
  BladeSpreading() : SpreadingSimulation("BladeSpreading") {}

 protected:
  std::unique_ptr<SpreadingTool> makeTool() const override { return std::make_unique<BladeTool>(); }
};

}  // namespace dpm
