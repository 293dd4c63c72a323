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

  std::unique_ptr<ParticleSizeDistribution> psd_;
  Phase phase_ = Phase::Settle;
  double fallTime_ = 0.0, spreadStart_ = -1.0, spreadEnd_ = -1.0, relaxEnd_ = -1.0;
  std::size_t inserted_ = 0;
  double insertedMass_ = 0.0, insertedVolume_ = 0.0, insertionHeight_ = 0.0;
  std::vector<double> insertedDiameters_;
  DeletionBoundary* deletion_ = nullptr;
};

}  // namespace dpm
