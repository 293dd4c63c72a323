// The multi-layer run's state in restart files: which layer, whether the tool is on its way back
// (and its path), the current dose and the layers measured so far; then the spreading state of
// the current layer (SpreadingState.cpp), whose reading restores the tool's motion.
#include "Drivers/Spreading/MultiLayerSpreading.h"
#include "IO/RestartFile.h"

namespace dpm {

namespace {
void putRecord(RestartWriter& w, const LayerRecord& r) {
  LayerRecord::visit(r, [&](const char*, double v) { w.put(v); });
}
LayerRecord getRecord(RestartReader& r) {
  LayerRecord record;
  LayerRecord::visit(record, [&](const char*, double& v) { v = r.getDouble(); });
  return record;
}
}  // namespace

void MultiLayerSpreading::writeState(RestartWriter& w) const {
  w.put(std::uint64_t(layer_));
  w.put(std::uint64_t(returning_));
  for (std::size_t i = 0; i < 4; ++i) {
    w.put(returnPath_.times[i]);
    w.put(returnPath_.points[i]);
  }
  w.put(returnTouchChecks_);
  w.put(settleStartTime());
  putRecord(w, dose_);
  w.put(std::uint64_t(records_.size()));
  for (const LayerRecord& r : records_) putRecord(w, r);
  SpreadingSimulation::writeState(w);
}

void MultiLayerSpreading::readState(RestartReader& r) {
  layer_ = int(r.getUint());
  returning_ = r.getUint() != 0;
  for (std::size_t i = 0; i < 4; ++i) {
    returnPath_.times[i] = r.getDouble();
    returnPath_.points[i] = r.getVec3();
  }
  returnTouchChecks_ = r.getDouble();
  restoreSettleStart(r.getDouble());
  dose_ = getRecord(r);
  records_.resize(r.getUint());
  for (LayerRecord& record : records_) record = getRecord(r);
  SpreadingSimulation::readState(r);  // calls restoreTool() last
}

}  // namespace dpm
