#pragma once
// What the blade and the roller experiments share: the scene (substrate, periodic bed, deletion
// plane, heap inserted from the PSD), the phases (settle, spread, relax) and the layer analysis.
// A tool is added by the derived driver.
#include <memory>
#include <string>

#include "Analysis/Spreading/LayerMetrics.h"
#include "Analysis/Spreading/LayerUniformity.h"
#include "Drivers/Spreading/SpreadingParameters.h"
#include "Boundaries/ParticleSizeDistribution.h"
#include "Kernel/Simulation.h"

namespace dpm {

class SpreadingSimulation : public Simulation {
 public:
  enum class Phase { Settle, Spread, Relax, Done };
  explicit SpreadingSimulation(const std::string& name);
  Phase currentPhase() const { return phase_; }
  const SpreadingParameters& scene() const { return scene_; }

 protected:
  // The tool: created behind the heap (its front at heap-x-min) at rest, and started at time t.
  virtual void addTool() = 0;
  virtual void startTool(double t) = 0;
  // Called once the tool has travelled toolTravel() (its translation stops by itself).
  virtual void stopTool() {}
  // Distance the tool travels: it stops once it has swept the bed up to the deletion plane.
  virtual double toolTravel() const = 0;
  virtual std::string toolName() const = 0;
  // The tool's shape and where it is now, as attributes of `group` in run.h5 (for figures).
  virtual void writeTool(Hdf5Writer& /*h5*/, const std::string& /*group*/) const {}

  void addOptions(Options& o) override;
  void setupInitialConditions() override;
  void actionsAfterTimeStep() override;
  bool continueSolve() override { return phase_ != Phase::Done; }
  void actionsAfterSolve() override;
  std::string phase() const override;
  void writeState(RestartWriter& w) const override;
  void readState(RestartReader& r) override;
  double expectedEndTime() const override;

  SpreadingParameters scene_;
  CgSettings cg_;  // coarse-graining of the layer (--cg-width, --cg-cutoff, --cg-grid, --cg-bins)

 private:
  double rmsSpeed() const;
  // The rms speed seen at the phase checks of a phase that waits for it to decay (settle, relax),
  // for the progress line only: not part of the state, so a resumed run starts it afresh.
  void noteSpeed(double t, double v);
  // When that speed, decaying exponentially as over the latest stretch, falls below `target`;
  // `cap` without a decay seen yet.
  double decayEnd(double target, double cap) const;
  struct SpeedSample {
    double t = -1.0, v = 0.0;
  };
  SpeedSample first_, anchor_, middle_, latest_;

  std::unique_ptr<ParticleSizeDistribution> psd_;
  Phase phase_ = Phase::Settle;
  double fallTime_ = 0.0, spreadStart_ = -1.0, spreadEnd_ = -1.0, relaxEnd_ = -1.0;
  std::size_t inserted_ = 0;
  double insertedMass_ = 0.0, insertedVolume_ = 0.0, insertionHeight_ = 0.0;
  std::vector<double> insertedDiameters_;
  DeletionBoundary* deletion_ = nullptr;
};

}  // namespace dpm
