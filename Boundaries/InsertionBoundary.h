#pragma once
// Inserts particles during the run: every `interval` seconds one batch, drawn from a size
// distribution and placed at random without overlap in a box above the scene (RandomFill), with a
// given velocity, at a given volume rate, until a total volume is in. The Kernel calls insert()
// after each step (Simulation::addInsertionBoundary) and books the batch's energy as "inserted".
#include <cstddef>
#include <cstdint>
#include <random>

#include "Base/ParticleStore.h"
#include "Base/Vec3.h"
#include "Boundaries/ParticleSizeDistribution.h"
#include "Boundaries/PeriodicBox.h"
#include "IO/RestartFile.h"

namespace dpm {

struct InsertionSettings {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // the box the centres are drawn in (grown upward when full)
  double volumeRate = 0.0;                    // particle volume per second (m^3/s), > 0
  double totalVolume = 0.0;                   // stop once this volume is in (m^3), > 0
  double interval = 1e-3;                     // time between batches (s), > 0
  double start = 0.0;                         // time of the first batch (s)
  double density = 0.0;                       // of the particles (kg/m^3), > 0
  std::uint32_t species = 0;
  Vec3 velocity = Vec3::Zero();               // of every inserted particle
};

class InsertionBoundary {
 public:
  // Throws std::invalid_argument naming the setting that is out of range.
  InsertionBoundary(const ParticleSizeDistribution& psd, const InsertionSettings& settings);

  // Inserts the batches due by `time` (at the end of p); returns the number of particles added.
  std::size_t insert(ParticleStore& p, const PeriodicBox& box, double time, std::mt19937_64& rng);

  bool done() const { return volume_ >= settings_.totalVolume || batches_ >= batchCount(); }
  std::size_t batchCount() const;   // batches the whole volume takes
  std::size_t batches() const { return batches_; }
  std::size_t count() const { return count_; }
  double volume() const { return volume_; }
  double mass() const { return mass_; }
  double endTime() const { return settings_.start + double(batchCount() - 1) * settings_.interval; }
  const InsertionSettings& settings() const { return settings_; }

  void writeState(RestartWriter& w) const;
  void readState(RestartReader& r);

 private:
  ParticleSizeDistribution psd_;
  InsertionSettings settings_;
  std::size_t batches_ = 0, count_ = 0;
  double volume_ = 0.0, mass_ = 0.0;
};

}  // namespace dpm
