#include "Drivers/Spreading/MultiLayerSpreading.h"

#include <algorithm>
#include <cmath>

#include "Drivers/Spreading/BladeTool.h"
#include "Drivers/Spreading/RollerTool.h"

namespace dpm {

namespace {
constexpr int checkEvery = 100;  // steps between checks of the return, as of the spreading phases
}

std::unique_ptr<SpreadingTool> MultiLayerSpreading::makeTool() const {
  if (options_.tool == "roller") return std::make_unique<RollerTool>();
  return std::make_unique<BladeTool>();
}

void MultiLayerSpreading::addOptions(Options& o) {
  SpreadingSimulation::addOptions(o);
  options_.addOptions(o);
}

void MultiLayerSpreading::setupInitialConditions() {
  SpreadingSimulation::setupInitialConditions();  // the paper's scene: substrate, first heap, tool
  options_.finalise(scene_);
  dose_ = LayerRecord();
  dose_.dosedParticles = double(particles().size());
  for (double m : particles().mass) dose_.dosedMass += m;
}

void MultiLayerSpreading::actionsAfterTimeStep() {
  if (!returning_) {
    SpreadingSimulation::actionsAfterTimeStep();  // settle, spread, relax; layerAtRest at the end
    return;
  }
  if (steps() % checkEvery != 0) return;
  std::vector<WallContactCandidate> touching;
  tool().wall().findContacts(particles(), 0.0, touching);
  if (!touching.empty()) returnTouchChecks_ += 1.0;
  if (time() >= returnPath_.endTime()) {
    returning_ = false;
    ++layer_;
    doseHeap(time());
  }
}

void MultiLayerSpreading::layerAtRest(double t) {
  LayerUniformity map, bedMap;
  const LayerRecord record = measureLayer(layer_, true, map, bedMap);
  records_.push_back(record);
  writeLayer(record, map, bedMap);
  printLayer(record);
  if (layer_ < options_.layers) startReturn(t);
}

void MultiLayerSpreading::startReturn(double t) {
  returnPath_ = ToolReturnPath::plan(tool().wall().displacement(), t, scene_.gap, options_.liftHeight,
                                     toolRaise(layer_ + 1), options_.returnSpeed, returnVerticalAcceleration());
  returnPath_.apply(tool().wall());
  returning_ = true;
  returnTouchChecks_ = 0.0;
}

void MultiLayerSpreading::doseHeap(double t) {
  // Like the first heap (SpreadingSimulation::setupInitialConditions), on top of the bed: the
  // insertion box starts above the new layer's bottom and above every particle under it.
  const SpreadingParameters& s = scene_;
  double bottom = toolRaise(layer_);
  const ParticleStore& p = particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.position[i].x() > s.heapXMin - s.dMax && p.position[i].x() < s.heapXMax + s.dMax)
      bottom = std::max(bottom, p.position[i].z() + p.radius[i]);
  const double height = options_.doseVolume / ((s.heapXMax - s.heapXMin) * s.width * s.insertionPacking);
  const std::size_t first = p.size();
  const FillResult r = RandomFill::fill(particles(), periodicBox(), sizeDistribution(), Vec3(s.heapXMin, 0, bottom),
                                        Vec3(s.heapXMax, s.width, bottom + height), options_.doseVolume, s.density,
                                        powderSpecies(), random());
  particlesAdded();
  noteInserted(r, first);
  dose_ = LayerRecord();
  dose_.dosedParticles = double(r.inserted);
  dose_.dosedMass = r.mass;
  dose_.doseBottom = bottom;
  dose_.returnTouchChecks = returnTouchChecks_;
  beginNextSpread(t, std::sqrt(2.0 * (r.hi.z() - bottom) / -gravity().z()));
}

void MultiLayerSpreading::restoreTool() {
  // the tool where the straight run had it: one layer up per layer spread, at its start, then in
  // the spread's motion (from the recorded start) or on its way back
  Wall& wall = tool().wall();
  const Vec3 raised(0, 0, toolRaise(layer_));
  wall.setMotion([raised](double) { return raised; }, [](double) { return Vec3(Vec3::Zero()); });
  SpreadingSimulation::restoreTool();
  if (returning_) returnPath_.apply(wall);
}

std::string MultiLayerSpreading::phase() const {
  const std::string which = "layer " + std::to_string(layer_) + "/" + std::to_string(options_.layers) + " ";
  return which + (returning_ ? "return" : SpreadingSimulation::phase());
}

double MultiLayerSpreading::expectedEndTime() const {
  // the current layer's end, then each layer still to come with its return, as long as the first
  const int after = options_.layers - layer_;
  const double returnTime = ToolReturnPath::plan(Vec3(scene_.length, 0, 0), 0.0, scene_.gap, options_.liftHeight,
                                                 scene_.gap, options_.returnSpeed, returnVerticalAcceleration())
                                .endTime();
  if (returning_) {
    const double perLayer = records_.front().relaxEndTime;
    return returnPath_.endTime() + double(after) * perLayer + double(after - 1) * returnTime;
  }
  const double now = SpreadingSimulation::expectedEndTime();
  const double perLayer = records_.empty() ? now : records_.front().relaxEndTime;
  return now + double(after) * (returnTime + perLayer);
}

}  // namespace dpm
