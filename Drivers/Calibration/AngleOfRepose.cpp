// The angle of repose of the paper's powder (docs/calibration.md): the powder is poured at a
// controlled rate from a narrow area above the middle of a rough plate of fixed width (the
// fixed-base method: powder reaching the plate's edge falls off and is removed), in a slice
// periodic in y. Once the heap is at rest, its surface profile is measured along x, a straight
// line is fitted to each flank, and the angles, the heap's height and its base are reported.
#include <algorithm>
#include <cmath>
#include <iostream>

#include "Analysis/Calibration/HeapProfile.h"
#include "Boundaries/InsertionBoundary.h"
#include "Drivers/Calibration/RestCriterion.h"
#include "Drivers/Spreading/PowderParameters.h"
#include "IO/Hdf5Writer.h"
#include "Kernel/Simulation.h"
#include "Walls/PlaneWall.h"

using namespace dpm;

namespace {
constexpr int checkEvery = 100;  // steps between checks of the rest criterion
}

class AngleOfRepose : public Simulation {
 public:
  AngleOfRepose() : Simulation("AngleOfRepose") {
    setTimeStepRatio(0.05);  // as the spreading drivers: t_c / 20 of the smallest pair
    setSkinRatio(0.3);
    setOutputIntervals(0.01, 5e-4);
    setRestartInterval(0.02);
    setTimeMax(1.0);  // a cap only: the rest criterion ends the run
    setAdhesionRangeSprings(PowderParameters::adhesionRangeSprings);
  }

 protected:
  void addOptions(Options& o) override {
    powder_.addOptions(o);  // the spreading drivers' powder: --mu-s, --mu-r, --bond-number, the PSD, ...
    o.add("base-width", baseWidth_, "m", "width in x of the plate the heap stands on (powder past its edges "
          "falls off and is removed)", Range::above(0.0));
    o.add("width", width_, "m", "periodic thickness of the slice in y", Range::above(0.0));
    o.add("base-mu-s", baseMuS_, "-", "sliding friction coefficient of the powder against the plate (rough base)",
          Range::between(0.0, 10.0));
    o.add("base-mu-r", baseMuR_, "-", "rolling friction coefficient of the powder against the plate",
          Range::between(0.0, 10.0));
    o.add("powder-volume", powderVolume_, "m^3", "particle volume poured in all", Range::above(0.0));
    o.add("pour-rate", pourRate_, "m^3/s", "particle volume poured per second", Range::above(0.0));
    o.add("pour-width", pourWidth_, "m", "width in x of the pouring area, centred over the plate", Range::above(0.0));
    o.add("pour-height", pourHeight_, "m", "height of the pouring area's bottom above the plate", Range::above(0.0));
    o.add("batch-interval", batchInterval_, "s", "time between two poured batches", Range::above(0.0));
    o.add("rest-energy-ratio", restRatio_, "-", "at rest once the kinetic energy is below this times M g D50",
          Range::above(0.0));
    o.add("settle-time-max", settleTimeMax_, "s", "longest settling after the pour has ended", Range::above(0.0));
    o.add("profile-bin", profileBin_, "m", "bin width of the surface profile along x (0: D50 / 2)",
          Range::atLeast(0.0));
    o.add("fit-low", fitLow_, "-", "each flank is fitted above this fraction of the heap height (leaves out the toe)",
          Range::between(0.0, 1.0));
    o.add("fit-high", fitHigh_, "-", "... and below this fraction (leaves out the rounded top)",
          Range::between(0.0, 1.0));
  }

  void setupInitialConditions() override {
    powder_.finalise(options());
    powder_.normalModel = normalModel();
    checkOptions();
    const ParticleSizeDistribution psd = powder_.sizeDistribution();
    // species 0 the powder, species 1 the plate (the powder's constants, the base's friction)
    const std::uint32_t powder = std::uint32_t(species().add(powder_.species()));
    const std::uint32_t base = std::uint32_t(species().add(powder_.speciesWithFriction(baseMuS_, baseMuR_)));
    species().set(powder, base, powder_.speciesWithFriction(baseMuS_, baseMuR_));
    setRadiiForTimeStep(0.5 * powder_.dMin, 0.5 * powder_.d50, 0.5 * powder_.dMax);
    periodicBox().setPeriodic(1, 0.0, width_);
    addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero()).species = base;
    // the plate spans x in [0, base-width]: a particle whose centre passes an edge falls off
    addDeletionBoundary(Vec3(-1, 0, 0), Vec3::Zero());
    addDeletionBoundary(Vec3(1, 0, 0), Vec3(baseWidth_, 0, 0));

    InsertionSettings pour;
    pour.lo = Vec3(0.5 * (baseWidth_ - pourWidth_), 0.0, pourHeight_);
    pour.hi = Vec3(0.5 * (baseWidth_ + pourWidth_), width_, pourHeight_ + 2.0 * powder_.dMax);
    pour.volumeRate = pourRate_;
    pour.totalVolume = powderVolume_;
    pour.interval = batchInterval_;
    pour.density = powder_.density;
    pour.species = powder;
    pour_ = &addInsertionBoundary(psd, pour);
    fallTime_ = std::sqrt(2.0 * pour.hi.z() / -gravity().z());
    setImpactSpeed(-gravity().z() * fallTime_);  // the Hertz time step's speed: the fall's
  }

  void actionsAfterTimeStep() override {
    if (!pourFinished_ && pour_->done()) {
      pourFinished_ = true;
      pourEndTime_ = time();
    }
    if (!pourFinished_ || atRest_ || steps() % checkEvery != 0) return;
    if (time() < pourEndTime_ + fallTime_) return;  // the last batch is still falling
    lastRatio_ = kineticEnergyRatio(particles(), -gravity().z(), powder_.d50);
    if (lastRatio_ < restRatio_) atRest_ = true;
  }

  bool continueSolve() override { return !atRest_ && !(pourFinished_ && time() >= pourEndTime_ + settleTimeMax_); }

  void actionsAfterSolve() override {
    const double bin = profileBin_ > 0.0 ? profileBin_ : 0.5 * powder_.d50;
    const SurfaceProfile profile = SurfaceProfile::measure(particles(), 0.0, baseWidth_, bin);
    const HeapFit heap = HeapFit::fit(profile, fitLow_, fitHigh_);
    JsonObject& s = summary();
    s.set("at_rest", atRest_);
    s.set("kinetic_energy_ratio", kineticEnergyRatio(particles(), -gravity().z(), powder_.d50));
    s.set("pour_end_time", pourEndTime_);
    s.set("particles_poured", pour_->count());
    s.set("mass_poured", pour_->mass());
    s.set("particles_in_heap", particles().size());
    s.set("angle_of_repose_deg", heap.angleDeg);
    s.set("angle_left_deg", heap.angleLeftDeg);
    s.set("angle_right_deg", heap.angleRightDeg);
    s.set("heap_height", heap.height);
    s.set("heap_height_d50", heap.height / powder_.d50);
    s.set("heap_base", heap.base());
    s.set("heap_peak_x", heap.peakX);
    s.set("fit_valid", heap.valid());
    s.set("fit_points_left", heap.left.points);
    s.set("fit_points_right", heap.right.points);
    s.set("fit_rms_residual_left", heap.left.rmsResidual);
    s.set("fit_rms_residual_right", heap.right.rmsResidual);
    s.set("heap_reaches_pour_area", heap.height > pourHeight_ - powder_.dMax);
    if (Hdf5Writer* h5 = output()) {
      h5->writeArray("/heap/profile_x", profile.x, {hsize_t(profile.x.size())});
      h5->writeArray("/heap/profile_height", profile.height, {hsize_t(profile.height.size())});
      for (const auto& [name, line] : {std::pair{"left", heap.left}, std::pair{"right", heap.right}}) {
        const std::string g = std::string("/heap/fit_") + name;
        h5->writeArray(g + "/line", {line.slope, line.intercept}, {2});
        h5->setAttribute(g, "points", (long long)line.points);
        h5->setAttribute(g, "rms_residual", line.rmsResidual);
      }
      h5->setAttribute("/heap", "angle_of_repose_deg", heap.angleDeg);
      h5->setAttribute("/heap", "height", heap.height);
      h5->setAttribute("/heap", "peak_x", heap.peakX);
      h5->setAttribute("/heap", "toe_left", heap.toeLeft);
      h5->setAttribute("/heap", "toe_right", heap.toeRight);
      h5->setAttribute("/heap", "fit_low", fitLow_);
      h5->setAttribute("/heap", "fit_high", fitHigh_);
    }
    if (quiet()) return;
    std::cout << "AngleOfRepose: angle of repose " << heap.angleDeg << " deg (left " << heap.angleLeftDeg
              << ", right " << heap.angleRightDeg << "); heap height " << heap.height * 1e6 << " um ("
              << heap.height / powder_.d50 << " D50), base " << heap.base() * 1e6 << " um; "
              << particles().size() << " of " << pour_->count() << " poured particles on the plate"
              << (atRest_ ? "" : " (not at rest by --settle-time-max)") << (heap.valid() ? "" : " (a flank has fewer than 3 points: no fit)")
              << "\n";
  }

  void writeState(RestartWriter& w) const override {
    w.put(std::uint64_t(pourFinished_));
    w.put(std::uint64_t(atRest_));
    w.put(pourEndTime_);
    w.put(lastRatio_);
  }
  void readState(RestartReader& r) override {
    pourFinished_ = r.getUint() != 0;
    atRest_ = r.getUint() != 0;
    pourEndTime_ = r.getDouble();
    lastRatio_ = r.getDouble();
  }

  std::string phase() const override { return pourFinished_ ? "settle" : "pour"; }
  double expectedEndTime() const override {
    return (pourFinished_ ? pourEndTime_ : pour_->endTime()) + std::max(fallTime_, 0.5 * settleTimeMax_);
  }

 private:
  void checkOptions() const {
    if (!(fitLow_ < fitHigh_)) throw OptionError("options --fit-low, --fit-high: need fit-low < fit-high");
    if (!(width_ >= 2.0 * (powder_.dMax + 0.3 * powder_.dMin)))
      throw OptionError("option --width: the periodic width must be at least twice the largest diameter plus the "
                        "neighbour skin, i.e. >= " + std::to_string(2.0 * (powder_.dMax + 0.3 * powder_.dMin)) + " m");
    if (!(pourWidth_ <= baseWidth_)) throw OptionError("option --pour-width: must be at most --base-width");
    if (!(pourWidth_ >= powder_.dMax)) throw OptionError("option --pour-width: must be at least --d-max");
    if (!(baseWidth_ >= 10.0 * powder_.d50)) throw OptionError("option --base-width: must be at least 10 D50");
  }

  PowderParameters powder_;
  double baseWidth_ = 1.5e-3, width_ = 0.2e-3, baseMuS_ = 1.0, baseMuR_ = 0.5;
  double powderVolume_ = 0.08e-9, pourRate_ = 2e-9, pourWidth_ = 0.2e-3, pourHeight_ = 1.2e-3;
  double batchInterval_ = 1e-3, restRatio_ = 1e-3, settleTimeMax_ = 0.1;
  double profileBin_ = 0.0, fitLow_ = 0.2, fitHigh_ = 0.8;
  InsertionBoundary* pour_ = nullptr;
  double fallTime_ = 0.0, pourEndTime_ = 0.0, lastRatio_ = 0.0;
  bool pourFinished_ = false, atRest_ = false;
};

int main(int argc, char** argv) { return runDriver<AngleOfRepose>(argc, argv); }
