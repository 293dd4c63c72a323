// Apparent and tapped density of the paper's powder (docs/calibration.md): a cup (a floor and two
// side walls, periodic in y) is filled by pouring until it overflows, struck off level with a blade
// moving across its rim (what it pushes past the side walls is removed), and weighed: the apparent
// density. Then the cup is tapped --taps times (Drivers/Calibration/TapMotion.h: by default a tap
// tester's lift by --tap-amplitude and free drop onto its stop; or a sinusoidal vibration), the
// powder settling after each tap; the tapped density is the mass over the volume up to the settled
// surface (the cup's volume less the surface's drop since the strike), and the Hausner ratio is
// tapped over apparent density.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include "Analysis/Calibration/PackingDensity.h"
#include "Analysis/Spreading/SlabSolidFraction.h"
#include "Boundaries/InsertionBoundary.h"
#include "Drivers/Calibration/RestCriterion.h"
#include "Drivers/Calibration/TapMotion.h"
#include "Drivers/Spreading/PowderParameters.h"
#include "IO/Hdf5Writer.h"
#include "Kernel/Simulation.h"
#include "Walls/ConvexPolyhedronWall.h"
#include "Walls/PlaneWall.h"

using namespace dpm;

namespace {
constexpr int checkEvery = 100;  // steps between checks of the phase criteria
enum class Phase : std::uint64_t { Pour, Fill, Strike, Struck, Tap, TapSettle, Done };
const char* phaseNames[] = {"pour", "fill", "strike", "struck", "tap", "tap-settle", "done"};
std::string shortText(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}
}  // namespace

class ApparentDensity : public Simulation {
 public:
  ApparentDensity() : Simulation("ApparentDensity") {
    setTimeStepRatio(0.05);  // as the spreading drivers
    setSkinRatio(0.3);
    setOutputIntervals(0.01, 5e-4);
    setRestartInterval(0.02);
    setTimeMax(2.0);  // a cap only: the phases end the run
    setAdhesionRangeSprings(PowderParameters::adhesionRangeSprings);
  }

 protected:
  void addOptions(Options& o) override {
    powder_.addOptions(o);  // the spreading drivers' powder: --mu-s, --mu-r, --bond-number, the PSD, ...
    o.add("cup-length", cupLength_, "m", "inner length of the cup in x (between its side walls)", Range::above(0.0));
    o.add("cup-height", cupHeight_, "m", "inner height of the cup (its rim, where the blade strikes)", Range::above(0.0));
    o.add("width", width_, "m", "periodic width of the cup in y", Range::above(0.0));
    o.add("powder-volume", powderVolume_, "m^3", "particle volume poured (enough to overflow the cup)",
          Range::above(0.0));
    o.add("pour-rate", pourRate_, "m^3/s", "particle volume poured per second", Range::above(0.0));
    o.add("pour-gap", pourGap_, "m", "height of the pouring area above the rim", Range::above(0.0));
    o.add("batch-interval", batchInterval_, "s", "time between two poured batches", Range::above(0.0));
    o.add("blade-speed", bladeSpeed_, "m/s", "speed of the striking blade across the rim", {0.0, 10.0, true, false});
    o.add("taps", taps_, "number of taps after the strike (0: apparent density only)", Range::between(0, 100000));
    o.add("tap-mode", tapMode_, "drop: the cup is lifted by the amplitude in the first half of the period and "
          "falls freely onto its stop (a tap tester, ASTM B527 / ISO 3953); sine: z = A sin^2(pi f t) over one period "
          "(a vibration)", {"drop", "sine"});
    o.add("tap-amplitude", tapAmplitude_, "m", "drop height (drop) or lift (sine) of the cup in one tap",
          Range::above(0.0));
    o.add("tap-frequency", tapFrequency_, "Hz", "taps per second: one tap lasts 1 / frequency (drop: at most "
          "1 / (pi sqrt(2 A / g)), so that the lift does not throw the powder)", Range::above(0.0));
    o.add("rest-energy-ratio", restRatio_, "-", "at rest once the kinetic energy is below this times M g D50",
          Range::above(0.0));
    o.add("settle-time-max", settleTimeMax_, "s", "longest settling after the pour and after the strike",
          Range::above(0.0));
    o.add("tap-settle-time-max", tapSettleTimeMax_, "s", "longest settling after each tap", Range::above(0.0));
  }

  void setupInitialConditions() override {
    powder_.finalise(options());
    powder_.normalModel = normalModel();
    tap_ = {TapMotion::parseMode(tapMode_), tapAmplitude_, tapFrequency_, -gravity().z()};
    checkOptions();
    species().add(powder_.species());  // the cup and the blade have the powder's constants and friction
    setRadiiForTimeStep(0.5 * powder_.dMin, 0.5 * powder_.d50, 0.5 * powder_.dMax);
    periodicBox().setPeriodic(1, 0.0, width_);
    const double t = wallThickness();
    // the cup: the floor z = 0 and two side walls x in [-t, 0] and [L, L + t], z in [0, H]; what
    // leaves the cup over a side wall is removed
    cup_ = {&addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero()),
            &addWall<ConvexPolyhedronWall>(ConvexPolyhedronWall::blade(0.0, 0.0, t, cupHeight_)),
            &addWall<ConvexPolyhedronWall>(ConvexPolyhedronWall::blade(cupLength_ + t, 0.0, t, cupHeight_))};
    addDeletionBoundary(Vec3(-1, 0, 0), Vec3(-t, 0, 0));
    addDeletionBoundary(Vec3(1, 0, 0), Vec3(cupLength_ + t, 0, 0));
    // the blade: a wedge with its bottom on the rim, its lower front edge just left of the cup and
    // its front face leaning back at 45 deg, so that what stands above the rim is lifted over the
    // far wall rather than pinched against its edge; as tall as the pouring area
    ConvexPolyhedronWall wedge;
    wedge.addFace(Vec3(0, 0, -1), Vec3(-t, 0, cupHeight_));
    wedge.addFace(Vec3(1, 0, 1).normalized(), Vec3(-t, 0, cupHeight_));
    wedge.addFace(Vec3(-1, 0, 0), Vec3(-t - bladeRise() - t, 0, cupHeight_));
    wedge.addFace(Vec3(0, 0, 1), Vec3(-t, 0, cupHeight_ + bladeRise()));
    blade_ = &addWall<ConvexPolyhedronWall>(wedge);

    InsertionSettings pour;
    pour.lo = Vec3(0.0, 0.0, cupHeight_ + pourGap_);
    pour.hi = Vec3(cupLength_, width_, cupHeight_ + pourGap_ + 2.0 * powder_.dMax);
    pour.volumeRate = pourRate_;
    pour.totalVolume = powderVolume_;
    pour.interval = batchInterval_;
    pour.density = powder_.density;
    pour_ = &addInsertionBoundary(powder_.sizeDistribution(), pour);
    fallTime_ = std::sqrt(2.0 * pour.hi.z() / -gravity().z());
    setImpactSpeed(std::max(bladeSpeed_, -gravity().z() * fallTime_));  // the Hertz time step's speed
  }

  void actionsAfterTimeStep() override {
    if (phase_ == Phase::Pour && pour_->done()) enter(Phase::Fill);
    if (steps() % checkEvery != 0) return;
    const double t = time(), since = t - phaseStart_;
    switch (phase_) {
      case Phase::Fill:
        if ((since >= fallTime_ && atRest()) || since >= settleTimeMax_) startStrike();
        break;
      case Phase::Strike:
        if (since >= bladeTravel() / bladeSpeed_) enter(Phase::Struck);
        break;
      case Phase::Struck:
        if (atRest() || since >= settleTimeMax_) {
          measureApparent();
          if (taps_ > 0) startTap();
          else enter(Phase::Done);
        }
        break;
      case Phase::Tap:
        if (since >= tap_.period()) enter(Phase::TapSettle);
        break;
      case Phase::TapSettle:
        if (atRest() || since >= tapSettleTimeMax_) {
          ++tapsDone_;
          restAfterLastTap_ = atRest();
          if (!restAfterLastTap_) ++tapsNotAtRest_;
          if (tapsDone_ < std::uint64_t(taps_)) startTap();
          else enter(Phase::Done);
        }
        break;
      default:
        break;
    }
  }

  bool continueSolve() override { return phase_ != Phase::Done; }

  void actionsAfterSolve() override {
    JsonObject& s = summary();
    const Vec3 lo(0.0, 0.0, -powder_.dMax), hi(cupLength_, width_, 10.0 * cupHeight_);
    const Packing inCup = Packing::inBox(particles(), lo, hi);
    const double area = cupLength_ * width_;
    const double surface = currentSurface();
    const bool tapped = tapsDone_ > 0;
    // the tapped volume: the cup's, less the drop of the surface since the strike, both surface
    // heights measured the same way (so the method's offset from the rim cancels)
    const double tappedVolume = area * (cupHeight_ - (struckSurface_ - surface));
    const double tappedDensity = tapped ? inCup.mass / tappedVolume : 0.0;
    const double tappedFraction = tapped ? inCup.solidVolume / tappedVolume : 0.0;
    s.set("phases_completed", phase_ == Phase::Done);
    s.set("particles_poured", pour_->count());
    s.set("mass_poured", pour_->mass());
    s.set("cup_volume", area * cupHeight_);
    s.set("struck_mass", apparent_.mass);
    s.set("struck_particles", apparent_.particles);
    s.set("apparent_density", apparent_.density());
    s.set("apparent_solid_fraction", apparent_.solidFraction());
    s.set("struck_surface_height", struckSurface_);
    s.set("taps_done", tapsDone_);
    s.set("at_rest_after_last_tap", restAfterLastTap_);
    s.set("tap_peak_acceleration", tap_.peakAcceleration());
    s.set("tap_impact_speed", tap_.impactSpeed());
    s.set("taps_not_at_rest", tapsNotAtRest_);
    s.set("tapped_mass", inCup.mass);
    s.set("tapped_surface_height", surface);
    s.set("tapped_volume", tapped ? tappedVolume : 0.0);
    s.set("tapped_density", tappedDensity);
    s.set("tapped_solid_fraction", tappedFraction);
    s.set("hausner_ratio", tapped ? hausnerRatio(tappedDensity, apparent_.density()) : 0.0);
    const double tappedBulk = bulkSolidFraction();
    s.set("bulk_solid_fraction_struck", struckBulk_);
    s.set("bulk_solid_fraction_tapped", tapped ? tappedBulk : 0.0);
    s.set("bulk_compaction_ratio", tapped && struckBulk_ > 0.0 ? tappedBulk / struckBulk_ : 0.0);
    if (Hdf5Writer* h5 = output()) {
      h5->setAttribute("/density", "apparent_density", apparent_.density());
      h5->setAttribute("/density", "apparent_solid_fraction", apparent_.solidFraction());
      h5->setAttribute("/density", "tapped_density", tappedDensity);
      h5->setAttribute("/density", "tapped_solid_fraction", tappedFraction);
      h5->setAttribute("/density", "taps", (long long)tapsDone_);
      h5->writeArray("/density/surface_height_after_tap", surfaceAfterTap_, {hsize_t(surfaceAfterTap_.size())});
      h5->writeArray("/density/bulk_solid_fraction_after_tap", bulkAfterTap_, {hsize_t(bulkAfterTap_.size())});
    }
    if (quiet()) return;
    std::cout << "ApparentDensity: apparent density " << apparent_.density() << " kg/m^3 (solid fraction "
              << apparent_.solidFraction() << ", " << apparent_.particles << " particles in the struck cup)\n";
    if (tapped)
      std::cout << "ApparentDensity: after " << tapsDone_ << " taps: tapped density " << tappedDensity
                << " kg/m^3 (solid fraction " << tappedFraction << ", the surface "
                << (struckSurface_ - surface) * 1e6 << " um lower than after the strike), Hausner ratio "
                << hausnerRatio(tappedDensity, apparent_.density()) << "; bulk solid fraction " << struckBulk_ << " -> "
                << tappedBulk << "\n";
    if (tapped && !restAfterLastTap_)
      std::cout << "ApparentDensity: the powder was not at rest by --tap-settle-time-max after the last tap\n";
    if (phase_ != Phase::Done) std::cout << "ApparentDensity: --time-max ended the run in phase " << phase() << "\n";
  }

  void writeState(RestartWriter& w) const override {
    w.put(std::uint64_t(phase_));
    w.put(phaseStart_);
    w.put(strikeStart_);
    w.put(tapsDone_);
    w.put(std::uint64_t(restAfterLastTap_));
    w.put(apparent_.mass);
    w.put(apparent_.solidVolume);
    w.put(std::uint64_t(apparent_.particles));
    w.put(struckSurface_);
    w.put(struckBulk_);
    w.put(surfaceAfterTap_);
    w.put(bulkAfterTap_);
    w.put(tapsNotAtRest_);
  }
  void readState(RestartReader& r) override {
    phase_ = Phase(r.getUint());
    phaseStart_ = r.getDouble();
    strikeStart_ = r.getDouble();
    tapsDone_ = r.getUint();
    restAfterLastTap_ = r.getUint() != 0;
    apparent_.mass = r.getDouble();
    apparent_.solidVolume = r.getDouble();
    apparent_.particles = r.getUint();
    apparent_.volume = cupLength_ * width_ * cupHeight_;
    struckSurface_ = r.getDouble();
    struckBulk_ = r.getDouble();
    r.get(surfaceAfterTap_);
    r.get(bulkAfterTap_);
    tapsNotAtRest_ = r.getUint();
    if (phase_ >= Phase::Strike) moveBlade();
    if (phase_ == Phase::Tap) moveCup(phaseStart_);
  }

  std::string phase() const override { return phaseNames[std::size_t(phase_)]; }
  double expectedEndTime() const override {
    const double tap = tap_.period() + 0.5 * tapSettleTimeMax_;
    const double rest = double(std::uint64_t(taps_) - std::min<std::uint64_t>(tapsDone_, taps_)) * tap;
    if (phase_ >= Phase::Tap) return phaseStart_ + rest;
    const double strike = bladeTravel() / bladeSpeed_ + 0.5 * settleTimeMax_ + rest;
    if (phase_ >= Phase::Strike) return strikeStart_ + strike;
    return pour_->endTime() + fallTime_ + strike;
  }

 private:
  double wallThickness() const { return 2.0 * powder_.dMax; }
  // the blade's height above the rim, to the top of the pouring area
  double bladeRise() const { return pourGap_ + 4.0 * powder_.dMax; }
  // until its back (at x = -2t - rise) has passed the right wall
  double bladeTravel() const { return cupLength_ + 3.0 * wallThickness() + bladeRise() + powder_.dMax; }
  bool atRest() const { return kineticEnergyRatio(particles(), -gravity().z(), powder_.d50) < restRatio_; }

  void enter(Phase p) {
    phase_ = p;
    phaseStart_ = time();
  }
  void startStrike() {
    enter(Phase::Strike);
    strikeStart_ = time();
    moveBlade();
  }
  void startTap() {
    if (phase_ == Phase::TapSettle) {
      surfaceAfterTap_.push_back(currentSurface());
      bulkAfterTap_.push_back(bulkSolidFraction());
    }
    enter(Phase::Tap);
    moveCup(time());
  }
  // the blade moves at --blade-speed from strikeStart_ for its travel, then stays (a function of
  // time alone, so a restart can set it again)
  void moveBlade() {
    const double v = bladeSpeed_, t0 = strikeStart_, t1 = t0 + bladeTravel() / bladeSpeed_;
    blade_->setMotion([=](double t) { return Vec3(v * (std::clamp(t, t0, t1) - t0), 0.0, 0.0); },
                      [=](double t) { return t >= t0 && t < t1 ? Vec3(v, 0.0, 0.0) : Vec3::Zero(); });
  }
  // one tap from t0 (TapMotion), at rest before and after
  void moveCup(double t0) {
    const TapMotion tap = tap_;
    for (Wall* w : cup_)
      w->setMotion([=](double t) { return Vec3(0.0, 0.0, tap.height(t - t0)); },
                   [=](double t) { return Vec3(0.0, 0.0, tap.velocity(t - t0)); });
  }
  // the level of the powder: its solid fraction profile (slices of D50 / 8 over the cup) at half
  // the bulk's, the same measure after the strike and after each tap
  double currentSurface() const {
    const Vec3 lo(0.0, 0.0, -powder_.dMax), hi(cupLength_, width_, 10.0 * cupHeight_);
    const double bulk = bulkSolidFraction();
    return bulk > 0.0 ? halfBulkSurfaceHeight(particles(), lo, hi, 0.125 * powder_.d50, bulk, 0.0) : 0.0;
  }
  // the solid fraction inside the cup away from its walls and its surface (3 D50 from the side
  // walls and the floor, 4 D50 below the rim): the bulk's compaction, whatever the surface does
  double bulkSolidFraction() const {
    const double m = 3.0 * powder_.d50;
    LayerVolume slab{m, cupLength_ - m, width_, cupHeight_ - 4.0 * powder_.d50 - m};
    slab.zBottom = m;
    return SlabSolidFraction::measure(particles(), slab).solidFraction;
  }
  void measureApparent() {
    // the particles whose centres are in the struck cup (none is left above the rim's plane)
    apparent_ = Packing::inBox(particles(), Vec3(0.0, 0.0, -powder_.dMax), Vec3(cupLength_, width_, 10.0 * cupHeight_));
    apparent_.volume = cupLength_ * width_ * cupHeight_;
    struckSurface_ = currentSurface();
    struckBulk_ = bulkSolidFraction();
  }
  void checkOptions() const {
    if (!(width_ >= 2.0 * (powder_.dMax + 0.3 * powder_.dMin)))
      throw OptionError("option --width: the periodic width must be at least twice the largest diameter plus the "
                        "neighbour skin, i.e. >= " + std::to_string(2.0 * (powder_.dMax + 0.3 * powder_.dMin)) + " m");
    if (!(cupLength_ >= 4.0 * powder_.dMax)) throw OptionError("option --cup-length: must be at least 4 --d-max, i.e. >= " + std::to_string(4.0 * powder_.dMax) + " m");
    if (!(cupHeight_ >= 4.0 * powder_.dMax)) throw OptionError("option --cup-height: must be at least 4 --d-max, i.e. >= " + std::to_string(4.0 * powder_.dMax) + " m");
    if (!(tapAmplitude_ < cupHeight_)) throw OptionError("option --tap-amplitude: must be below --cup-height");
    if (tap_.mode == TapMotion::Mode::Drop && !(tap_.period() >= tap_.shortestDropPeriod()))
      throw OptionError("option --tap-frequency: " + shortText(tapFrequency_) + " Hz lifts the cup so fast that the "
                        "lift throws the powder; allowed with --tap-mode drop and --tap-amplitude " +
                        shortText(tapAmplitude_) + " m: 0 < tap-frequency <= " +
                        shortText(1.0 / tap_.shortestDropPeriod()) + " Hz");
  }

  PowderParameters powder_;
  double cupLength_ = 0.6e-3, cupHeight_ = 0.5e-3, width_ = 0.25e-3;
  double powderVolume_ = 0.055e-9, pourRate_ = 2e-9, pourGap_ = 0.2e-3, batchInterval_ = 1e-3;
  double bladeSpeed_ = 0.05, tapAmplitude_ = 0.1e-3, tapFrequency_ = 60.0;
  int taps_ = 10;
  double restRatio_ = 1e-3, settleTimeMax_ = 0.03, tapSettleTimeMax_ = 0.01;
  std::vector<Wall*> cup_;
  ConvexPolyhedronWall* blade_ = nullptr;
  InsertionBoundary* pour_ = nullptr;
  double fallTime_ = 0.0;
  Phase phase_ = Phase::Pour;
  double phaseStart_ = 0.0, strikeStart_ = 0.0, struckSurface_ = 0.0, struckBulk_ = 0.0;
  std::string tapMode_ = "drop";
  TapMotion tap_;
  std::uint64_t tapsDone_ = 0, tapsNotAtRest_ = 0;
  bool restAfterLastTap_ = false;  // else the surface was measured with the powder still moving
  Packing apparent_;
  std::vector<double> surfaceAfterTap_, bulkAfterTap_;
};

int main(int argc, char** argv) { return runDriver<ApparentDensity>(argc, argv); }
