// The spreading experiment's state in restart files: its phase and when each began, and what
// was inserted; a resumed run sets its tool in motion again from the recorded start.
#include "Drivers/Spreading/SpreadingSimulation.h"
#include "IO/RestartFile.h"

namespace dpm {

void SpreadingSimulation::writeState(RestartWriter& w) const {
  w.put(std::uint64_t(phase_));
  for (double v : {fallTime_, spreadStart_, spreadEnd_, relaxEnd_, insertedMass_, insertedVolume_, insertionHeight_})
    w.put(v);
  w.put(std::uint64_t(inserted_));
  w.put(insertedDiameters_);
}

void SpreadingSimulation::readState(RestartReader& r) {
  phase_ = Phase(r.getUint());
  for (double* v : {&fallTime_, &spreadStart_, &spreadEnd_, &relaxEnd_, &insertedMass_, &insertedVolume_,
                    &insertionHeight_})
    *v = r.getDouble();
  inserted_ = r.getUint();
  r.get(insertedDiameters_);
  restoreTool();
}

void SpreadingSimulation::restoreTool() {
  if (phase_ != Phase::Settle) tool_->start(spreadStart_);
  if (phase_ == Phase::Relax || phase_ == Phase::Done) tool_->stop();
}

}  // namespace dpm
