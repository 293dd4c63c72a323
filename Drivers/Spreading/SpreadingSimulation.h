#pragma once
// What the blade and the roller experiments share: the scene (substrate, periodic bed, deletion
// plane, heap inserted from the PSD), the phases (settle, spread, relax) and the layer analysis.
// The tool (Drivers/Spreading/SpreadingTool.h) is made by the derived driver.
#include <memory>
#include <string>

#include "Analysis/Spreading/LayerMetrics.h"
#include "Analysis/Spreading/LayerUniformity.h"
#include "Boundaries/ParticleSizeDistribution.h"
#include "Boundaries/RandomFill.h"
#include "Drivers/Spreading/SpreadingParameters.h"
#include "Drivers/Spreading/SpreadingTool.h"
#include "Kernel/Simulation.h"

namespace dpm {

class SpreadingSimulation : public Simulation {
 public:
  enum class Phase { Settle, Spread, Relax, Done };
  explicit SpreadingSimulation(const std::string& name);
  Phase currentPhase() const { return phase_; }
  const SpreadingParameters& scene() const { return scene_; }

 protected:
  // The driver's tool (blade or roller), made once the options are known.
  virtual std::unique_ptr<SpreadingTool> makeTool() const = 0;
  // Called at the step at which the layer has come to rest (the phase is then Done).
  virtual void layerAtRest(double /*t*/) {}
  // Sets the tool's motion again after a restart file was read (the state is complete then).
  virtual void restoreTool();

  void addOptions(Options& o) override;
  void setupInitialConditions() override;
  void actionsAfterTimeStep() override;
  bool continueSolve() override { return phase_ != Phase::Done; }
  void actionsAfterSolve() override;
  std::string phase() const override;
  void writeState(RestartWriter& w) const override;
  void readState(RestartReader& r) override;
  double expectedEndTime() const override;

  // For drivers that spread again: begins a new settle phase at time t for powder that needs
  // fallDuration to fall (the settle cap --settle-time-max counts from t), the tool at rest.
  void beginNextSpread(double t, double fallDuration);
  // Counts particles inserted after the first heap (slots [first, end) of the store).
  void noteInserted(const FillResult& r, std::size_t first);
  // The keys every spreading run reports: tool, cohesion, what was inserted and deleted, the
  // layer region (written first into summary.json).
  void writeSceneSummary(JsonObject& j) const;
  // The phase boundaries of the current spread: tool start (-1 before), stop, layer at rest.
  double spreadStartTime() const { return spreadStart_; }
  double spreadEndTime() const { return spreadEnd_; }
  double relaxEndTime() const { return relaxEnd_; }
  // When the current settle phase began (0 for the first heap; not in the base's restart state,
  // whose format stays that of the single-spread drivers: a driver that spreads again keeps it).
  double settleStartTime() const { return settleStart_; }
  void restoreSettleStart(double t) { settleStart_ = t; }
  std::size_t particlesDeleted() const { return deletion_->count(); }
  const ParticleSizeDistribution& sizeDistribution() const { return *psd_; }
  const std::vector<double>& insertedDiameters() const { return insertedDiameters_; }
  std::uint32_t powderSpecies() const { return 0; }
  SpreadingTool& tool() { return *tool_; }
  const SpreadingTool& tool() const { return *tool_; }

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
  std::unique_ptr<SpreadingTool> tool_;
  Phase phase_ = Phase::Settle;
  // settleStart_: when the current settle phase began (0 for the first heap); fallTime_: the time
  // at which its powder has fallen
  double settleStart_ = 0.0, fallTime_ = 0.0, spreadStart_ = -1.0, spreadEnd_ = -1.0, relaxEnd_ = -1.0;
  std::size_t inserted_ = 0;
  double insertedMass_ = 0.0, insertedVolume_ = 0.0, insertionHeight_ = 0.0;
  std::vector<double> insertedDiameters_;
  DeletionBoundary* deletion_ = nullptr;
};

}  // namespace dpm
