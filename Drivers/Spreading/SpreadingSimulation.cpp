#include "Drivers/Spreading/SpreadingSimulation.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "Analysis/Spreading/LayerUniformity.h"
#include "IO/Hdf5Writer.h"
#include "Boundaries/RandomFill.h"
#include "Walls/PlaneWall.h"

namespace dpm {

namespace {
constexpr int checkEvery = 100;  // steps between checks of the phase criteria
}

SpreadingSimulation::SpreadingSimulation(const std::string& name) : Simulation(name) {
  setTimeStepRatio(0.05);
  setSkinRatio(0.3);
  setOutputIntervals(5e-3, 5e-4);
  setRestartInterval(0.02);
  setTimeMax(10.0);  // a cap only: the phases end the run
  setAdhesionRangeSprings(PowderParameters::adhesionRangeSprings);
}

void SpreadingSimulation::addOptions(Options& o) {
  scene_.addOptions(o);
  cg_.addOptions(o);
}

void SpreadingSimulation::setupInitialConditions() {
  scene_.finalise(options());
  scene_.normalModel = normalModel();
  const SpreadingParameters& s = scene_;
  psd_ = std::make_unique<ParticleSizeDistribution>(s.d10, s.d50, s.d90, s.dMin, s.dMax);
  // Species 0 is the powder; the tool's and the substrate's walls have species of their own, and
  // the pairs (powder, tool) and (powder, substrate) are set explicitly: the powder's constants
  // with the --tool-mu-* and --substrate-mu-* friction (by default the powder's own, so these
  // pairs then hold exactly the powder's constants). No particle has species 1 or 2.
  const std::uint32_t powder = std::uint32_t(species().add(s.species()));
  const std::uint32_t tool = std::uint32_t(species().add(s.toolSpecies()));
  const std::uint32_t substrate = std::uint32_t(species().add(s.substrateSpecies()));
  species().set(powder, tool, s.toolSpecies());
  species().set(powder, substrate, s.substrateSpecies());
  setRadiiForTimeStep(0.5 * s.dMin, 0.5 * s.d50, 0.5 * s.dMax);
  periodicBox().setPeriodic(1, 0.0, s.width);
  addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero()).species = substrate;
  deletion_ = &addDeletionBoundary(Vec3(1, 0, 0), Vec3(s.length, 0, 0));
  const double height = s.powderVolume / ((s.heapXMax - s.heapXMin) * s.width * s.insertionPacking);
  const FillResult r = RandomFill::fill(particles(), periodicBox(), *psd_, Vec3(s.heapXMin, 0, 0),
                                                    Vec3(s.heapXMax, s.width, height), s.powderVolume, s.density,
                                                    powder, random());
  inserted_ = r.inserted;
  insertedMass_ = r.mass;
  insertedVolume_ = r.volume;
  insertionHeight_ = r.hi.z();
  insertedDiameters_.reserve(particles().size());
  for (double radius : particles().radius) insertedDiameters_.push_back(2.0 * radius);
  fallTime_ = std::sqrt(2.0 * insertionHeight_ / -gravity().z());
  setImpactSpeed(std::max(s.toolSpeed, -gravity().z() * fallTime_));  // the Hertz time step's speed
  const std::size_t firstToolWall = walls().size();
  tool_ = makeTool();
  tool_->add(*this, s);
  for (std::size_t w = firstToolWall; w < walls().size(); ++w) walls()[w]->species = tool;  // every wall of the tool
}

double SpreadingSimulation::rmsSpeed() const { return particles().rmsSpeed(); }

void SpreadingSimulation::actionsAfterTimeStep() {
  if (steps() % checkEvery != 0) return;
  const double t = time();
  switch (phase_) {
    case Phase::Settle: {
      const bool fallen = t >= fallTime_;
      const double v = fallen ? rmsSpeed() : 0.0;
      if (fallen) noteSpeed(t, v);
      if ((fallen && v < scene_.settleSpeed) || t - settleStart_ >= scene_.settleTimeMax) {
        spreadStart_ = t;
        tool_->start(t);
        phase_ = Phase::Spread;
        first_ = anchor_ = middle_ = latest_ = SpeedSample();
      }
      break;
    }
    case Phase::Spread:
      if (t >= spreadStart_ + tool_->travel() / scene_.toolSpeed) {
        spreadEnd_ = t;
        tool_->stop();
        phase_ = Phase::Relax;
      }
      break;
    case Phase::Relax: {
      const double v = rmsSpeed();
      noteSpeed(t, v);
      if (v < scene_.staticSpeed || t >= spreadEnd_ + scene_.relaxTimeMax) {
        relaxEnd_ = t;
        phase_ = Phase::Done;
        layerAtRest(t);
      }
      break;
    }
    case Phase::Done:
      break;
  }
}

std::string SpreadingSimulation::phase() const {
  switch (phase_) {
    case Phase::Settle: return "settle";
    case Phase::Spread: return "spread";
    case Phase::Relax: return "relax";
    default: return "done";
  }
}

void SpreadingSimulation::noteSpeed(double t, double v) {
  // anchor_ lies between a quarter and a half of the way from the first sample to the latest: the
  // estimate follows the decay as it is now, not as it was when the phase began
  if (first_.t < 0.0) first_ = anchor_ = middle_ = {t, v};
  if (0.5 * (first_.t + t) >= middle_.t) {
    anchor_ = middle_;
    middle_ = {t, v};
  }
  latest_ = {t, v};
}

double SpreadingSimulation::decayEnd(double target, double cap) const {
  const SpeedSample &a = anchor_, &b = latest_;
  if (a.t < 0.0) return cap;
  if (b.v < target) return b.t;
  if (!(b.t > a.t && b.v < a.v && b.v > 0.0)) return cap;
  const double decayTime = (b.t - a.t) / std::log(a.v / b.v);
  return std::min(cap, b.t + decayTime * std::log(b.v / target));
}

double SpreadingSimulation::expectedEndTime() const {
  // each phase's end: settle when the rms speed has decayed (not before the heap has fallen, at
  // most its cap), spread after the tool's travel, relax when the speed has decayed (at most its
  // cap, which is also the estimate until the relax phase begins)
  const SpreadingParameters& s = scene_;
  const double travel = tool_->travel() / s.toolSpeed, settleCap = settleStart_ + s.settleTimeMax;
  switch (phase_) {
    case Phase::Settle: {
      const double settled = anchor_.t < 0.0 ? std::max(time(), fallTime_) : decayEnd(s.settleSpeed, settleCap);
      return std::max(time(), std::min(settled, settleCap)) + travel + s.relaxTimeMax;
    }
    case Phase::Spread: return spreadStart_ + travel + s.relaxTimeMax;
    case Phase::Relax: return std::max(time(), decayEnd(s.staticSpeed, spreadEnd_ + s.relaxTimeMax));
    default: return time();
  }
}

void SpreadingSimulation::beginNextSpread(double t, double fallDuration) {
  phase_ = Phase::Settle;
  settleStart_ = t;
  fallTime_ = t + fallDuration;
  spreadStart_ = spreadEnd_ = relaxEnd_ = -1.0;
  first_ = anchor_ = middle_ = latest_ = SpeedSample();
}

void SpreadingSimulation::noteInserted(const FillResult& r, std::size_t first) {
  inserted_ += r.inserted;
  insertedMass_ += r.mass;
  insertedVolume_ += r.volume;
  for (std::size_t i = first; i < particles().size(); ++i) insertedDiameters_.push_back(2.0 * particles().radius[i]);
}

void SpreadingSimulation::writeSceneSummary(JsonObject& j) const {
  const SpreadingParameters& s = scene_;
  const LayerVolume layer{s.layerXMin, s.layerXMax, s.width, s.gap};
  j.set("tool", tool_->name());
  j.set("surface_energy", s.surfaceEnergy);
  j.set("bond_number", 9.0 * s.surfaceEnergy / (4.0 * s.density * s.d50 * s.d50 * -gravity().z()));
  j.set("particles_inserted", inserted_);
  j.set("mass_inserted", insertedMass_);
  j.set("volume_inserted", insertedVolume_);
  j.set("insertion_height", insertionHeight_);
  j.set("particles_deleted", deletion_->count());
  j.set("mass_deleted", deletion_->mass());
  j.set("layer_x_min", s.layerXMin);
  j.set("layer_x_max", s.layerXMax);
  j.set("layer_volume", layer.volume());
}

void SpreadingSimulation::actionsAfterSolve() {
  const SpreadingParameters& s = scene_;
  const LayerVolume layer{s.layerXMin, s.layerXMax, s.width, s.gap};
  const LayerMetrics m = LayerMetrics::measure(particles(), layer, s.density, psd_->classEdges(s.sizeClasses),
                                               insertedDiameters_);
  JsonObject& j = summary();
  writeSceneSummary(j);
  j.set("settle_end_time", spreadStart_);
  j.set("spread_end_time", spreadEnd_);
  j.set("relax_end_time", relaxEnd_);
  j.set("phases_completed", phase_ == Phase::Done);  // false: stopped by --time-max first
  m.write(j);
  // Layer uniformity (section 2.5.2): phi_bar over z in [0, gap] on the layer region, and its cv;
  // with it the mass-conserving phi_bar_xy and cv_xy.
  // The CG settings come from the --cg-* options (defaults: the paper's w = 40 um, c = 3, 100 x 100).
  const CgSettings& cg = cg_;
  const LayerUniformity u = LayerUniformity::measure(particles(), periodicBox(), layer, cg);
  u.write(j);
  if (Hdf5Writer* h5 = output()) {
    u.write(*h5);
    addXdmfImage(u.xdmfImage());
    auto write = [&](const std::string& name, const std::vector<double>& v) {
      h5->writeArray("/layer/" + name, v, {hsize_t(v.size())});
    };
    write("size_class_edges", m.classEdges);
    // a class with no inserted particle has no fraction: 0 here, inserted_by_class = 0 says so
    auto defined = [](std::vector<double> v) {
      for (double& f : v) f = std::isfinite(f) ? f : 0.0;
      return v;
    };
    write("retained_fraction_by_class", defined(m.retainedFractionByClass));
    write("layer_fraction_by_class", defined(m.layerFractionByClass));
    write("inserted_by_class", {m.insertedByClass.begin(), m.insertedByClass.end()});
    write("retained_by_class", {m.retainedByClass.begin(), m.retainedByClass.end()});
    write("deleted_diameters", deletion_->diameters());
    h5->setAttribute("/layer", "mass_fraction", m.massFraction);
    h5->setAttribute("/layer", "layer_x_min", s.layerXMin);
    h5->setAttribute("/layer", "layer_x_max", s.layerXMax);
    // The tool at the end of the run and its motion (at rest before start_time and after
    // stop_time, along +x at speed between them; -1: it never started), for figures.
    h5->setAttribute("/tool", "name", tool_->name());
    h5->setAttribute("/tool", "time", time());
    h5->setAttribute("/tool", "speed", s.toolSpeed);
    h5->setAttribute("/tool", "start_time", spreadStart_);
    h5->setAttribute("/tool", "stop_time", spreadStart_ >= 0.0 ? spreadStart_ + tool_->travel() / s.toolSpeed : -1.0);
    tool_->write(*h5, "/tool");
  }
  std::printf("%s: MF = %.2f %% (layer x in [%.3g, %.3g] m, z < %.3g m), %zu inserted, %zu retained, %zu deleted\n",
              driverName().c_str(), 100.0 * m.massFraction, s.layerXMin, s.layerXMax, s.gap, inserted_,
              m.retainedParticles, deletion_->count());
  std::printf("%s: cv = %.3f, phi_bar mean %.3f, std %.3f (CG w = %.3g m, c = %.3g, %d x %d)\n", driverName().c_str(),
              u.statistics.cv, u.statistics.mean, u.statistics.std, cg.width, cg.cutoff, cg.grid, cg.grid);
  std::printf("%s: cv_xy = %.3f, phi_bar_xy mean %.3f (mass-conserving depth average, as MercuryDPM's CG<XY>)\n",
              driverName().c_str(), u.statisticsXY.cv, u.statisticsXY.mean);
  std::printf("retained fraction by diameter class (um):");
  for (std::size_t k = 0; k < m.retainedFractionByClass.size(); ++k)
    std::printf(" [%.0f,%.0f) %.2f", 1e6 * m.classEdges[k], 1e6 * m.classEdges[k + 1], m.retainedFractionByClass[k]);
  std::printf("\n");
}

}  // namespace dpm
