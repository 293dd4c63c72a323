// The second example of docs/writing-a-driver.md: the paper's powder poured onto a plate during the
// run. Batches of particles with the paper's size distribution enter from an area above the plate
// (a square periodic in x and y), fall, and settle; the driver reports the bed's height and solid
// fraction.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "Boundaries/InsertionBoundary.h"
#include "Boundaries/ParticleSizeDistribution.h"
#include "Kernel/Simulation.h"
#include "Kernel/SpeciesOptions.h"
#include "Walls/PlaneWall.h"

using namespace dpm;

class PouringOntoPlate : public Simulation {
 public:
  PouringOntoPlate() : Simulation("PouringOntoPlate") { setTimeMax(0.06); }

 protected:
  void addOptions(Options& o) override {
    species_.add(o);  // --density, --kn, --eta-n (Table 1), --mu-s, --mu-r, --surface-energy, ...
    o.add("width", width_, "m", "side of the square plate (periodic in x and y)", Range::above(0.0));
    o.add("powder-volume", powderVolume_, "m^3", "particle volume poured in all", Range::above(0.0));
    o.add("pour-rate", pourRate_, "m^3/s", "particle volume poured per second", Range::above(0.0));
    o.add("batch-interval", batchInterval_, "s", "time between two batches", Range::above(0.0));
    o.add("pour-height", pourHeight_, "m", "height of the pouring area above the plate", Range::above(0.0));
    o.add("settle-speed", settleSpeed_, "m/s", "settled once every particle is slower than this",
          Range::above(0.0));
  }

  void setupInitialConditions() override {
    const ParticleSizeDistribution psd = ParticleSizeDistribution::paperTi6Al4V();
    // the time step and the reported pair properties follow from the distribution, not from the
    // particles present at the start (there are none yet)
    setRadiiForTimeStep(0.5 * psd.minDiameter(), 0.5 * psd.d50(), 0.5 * psd.maxDiameter());
    const double d50 = psd.d50();
    species().add(species_.make(0.5 * sphereMass(0.5 * d50, species_.density), normalModel()));  // t_c, e: of a D50 pair
    setImpactSpeed(std::sqrt(2.0 * standardGravity * pourHeight_));  // the Hertz time step's speed: the fall's
    if (!(width_ >= 2.0 * psd.maxDiameter()))
      throw OptionError("option --width: must be at least two of the largest diameters, " +
                        std::to_string(2.0 * psd.maxDiameter()) + " m");
    periodicBox().setPeriodic(0, 0.0, width_);
    periodicBox().setPeriodic(1, 0.0, width_);
    addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero());  // the plate z = 0

    InsertionSettings pour;
    pour.lo = Vec3(0.0, 0.0, pourHeight_);
    pour.hi = Vec3(width_, width_, pourHeight_ + 2.0 * psd.maxDiameter());
    pour.volumeRate = pourRate_;
    pour.totalVolume = powderVolume_;
    pour.interval = batchInterval_;
    pour.density = species_.density;
    pour_ = &addInsertionBoundary(psd, pour);
    // the last batch falls the pouring height (gravity from the Kernel), then the bed settles
    fallTime_ = std::sqrt(2.0 * pour.hi.z() / -gravity().z());
  }

  void actionsAfterTimeStep() override {
    if (!pourFinished_ && pour_->done()) {
      pourFinished_ = true;
      pourEndTime_ = time();
    }
  }

  bool continueSolve() override {
    if (!pourFinished_ || time() < pourEndTime_ + fallTime_) return true;
    const ParticleStore& p = particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.velocity[i].norm() >= settleSpeed_) return true;
    settled_ = true;
    return false;
  }

  void actionsAfterSolve() override {
    const ParticleStore& p = particles();
    // the bed's surface: the mean over a grid of columns of the highest particle top in each
    const int columns = std::max(1, int(width_ / (4.0 * ParticleSizeDistribution::paperTi6Al4V().d50())));
    std::vector<double> top(columns * columns, 0.0);
    double volume = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const int cx = std::min(columns - 1, int(p.position[i].x() / width_ * columns));
      const int cy = std::min(columns - 1, int(p.position[i].y() / width_ * columns));
      double& t = top[cy * columns + cx];
      t = std::max(t, p.position[i].z() + p.radius[i]);
      volume += p.volume(i);
    }
    double height = 0.0;
    for (double t : top) height += t / double(top.size());
    summary().set("settled", settled_);
    summary().set("particles_poured", pour_->count());
    summary().set("mass_poured", pour_->mass());
    summary().set("bed_height", height);
    summary().set("solid_fraction", height > 0.0 ? volume / (width_ * width_ * height) : 0.0);
    if (!quiet())
      std::cout << "poured " << pour_->count() << " particles; bed height " << height * 1e6 << " um, solid fraction "
                << volume / (width_ * width_ * height) << (settled_ ? "" : " (not settled by --time-max)") << "\n";
  }

  // The driver's own state for restart files (the Kernel keeps the particles and the boundary's)
  void writeState(RestartWriter& w) const override {
    w.put(std::uint64_t(pourFinished_));
    w.put(pourEndTime_);
  }
  void readState(RestartReader& r) override {
    pourFinished_ = r.getUint() != 0;
    pourEndTime_ = r.getDouble();
  }

  std::string phase() const override { return pourFinished_ ? "settle" : "pour"; }
  double expectedEndTime() const override {
    return pourFinished_ ? pourEndTime_ + fallTime_ : pour_->endTime() + fallTime_;
  }

 private:
  SpeciesOptions species_;
  double width_ = 0.5e-3, powderVolume_ = 0.04e-9, pourRate_ = 4e-9, batchInterval_ = 1e-3;
  double pourHeight_ = 0.4e-3, settleSpeed_ = 5e-3;
  InsertionBoundary* pour_ = nullptr;
  double fallTime_ = 0.0, pourEndTime_ = 0.0;
  bool pourFinished_ = false, settled_ = false;
};

int main(int argc, char** argv) { return runDriver<PouringOntoPlate>(argc, argv); }
