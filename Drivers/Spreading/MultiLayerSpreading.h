#pragma once
// Layer on layer, as a printer spreads: the paper's scene and spread (blade or roller, --tool),
// then, --layers times over, the build platform is lowered by --gap with everything on it, the
// tool returns to its start above the bed, fresh powder (--dose-volume) is dosed in front of it
// like the first heap, and it spreads again. Each layer is measured when it has come to rest
// (LayerRecord.h), the whole bed at the end.
//
// Lowering the platform: the platform moves slowly compared with the powder's dynamics (its
// acceleration is far below g), so the bed rides on it without any relative motion: a rigid
// translation, which changes no contact force. The run is therefore done in the platform's frame:
// the substrate and the bed stay where they are and the tool's path (and the next dose) is raised
// by one gap instead. That is exactly the rigid lowering, with no particle moved by hand, no
// contact history touched, and particles that stick to the tool going with the tool.
#include <memory>
#include <vector>

#include "Drivers/Spreading/LayerRecord.h"
#include "Drivers/Spreading/MultiLayerParameters.h"
#include "Drivers/Spreading/SpreadingSimulation.h"
#include "Drivers/Spreading/ToolReturnPath.h"

namespace dpm {

class LayerUniformity;

class MultiLayerSpreading : public SpreadingSimulation {
 public:
  MultiLayerSpreading() : SpreadingSimulation("MultiLayerSpreading") {}
  const std::vector<LayerRecord>& layerRecords() const { return records_; }

 protected:
  std::unique_ptr<SpreadingTool> makeTool() const override;
  void addOptions(Options& o) override;
  void setupInitialConditions() override;
  void actionsAfterTimeStep() override;
  bool continueSolve() override { return returning_ || currentPhase() != Phase::Done; }
  void layerAtRest(double t) override;
  void actionsAfterSolve() override;
  std::string phase() const override;
  double expectedEndTime() const override;
  void writeState(RestartWriter& w) const override;
  void readState(RestartReader& r) override;
  void restoreTool() override;

 private:
  // The tool's height above its first spreading height while it spreads layer k.
  double toolRaise(int k) const { return double(k - 1) * scene_.gap; }
  // half of gravity: a grain lying on the tool stays on it while the tool lifts and lowers
  double returnVerticalAcceleration() const { return 0.5 * gravity().norm(); }
  void startReturn(double t);
  void doseHeap(double t);
  // Layer k as the particles are now, its phi_bar map and that of the bed up to its top.
  LayerRecord measureLayer(int k, bool completed, LayerUniformity& map, LayerUniformity& bedMap);
  void writeLayer(const LayerRecord& record, const LayerUniformity& map, const LayerUniformity& bedMap);
  void printLayer(const LayerRecord& record) const;

  MultiLayerParameters options_;
  int layer_ = 1;  // the layer being spread (from 1)
  bool returning_ = false;
  ToolReturnPath returnPath_;
  double returnTouchChecks_ = 0.0;  // of the current return
  LayerRecord dose_;  // the current layer's dose (dosedParticles, dosedMass, doseBottom, returnTouchChecks)
  std::vector<LayerRecord> records_;  // the layers at rest so far
};

}  // namespace dpm
