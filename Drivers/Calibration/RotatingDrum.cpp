#include "Drivers/Calibration/RotatingDrum.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "Analysis/Drum/Avalanches.h"
#include "Boundaries/RandomFill.h"
#include "IO/Hdf5Writer.h"
#include "IO/RestartFile.h"

namespace dpm {

namespace {
constexpr int checkEvery = 100;  // steps between two settle checks
// one row per surface sample; angle_deg is 0 where valid is 0 (fewer than 3 points to fit)
const std::vector<std::string> seriesColumns = {"time", "speed_index", "rpm", "valid", "angle_deg", "slope",
                                                "intercept", "x_fit_lo", "x_fit_hi", "fit_points", "phi_bulk",
                                                "bed_rotation"};
std::string text(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}
double mean(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x / double(v.size());
  return m;
}
double standardDeviation(const std::vector<double>& v) {  // of the samples (n - 1)
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size() - 1));
}
}  // namespace

RotatingDrum::RotatingDrum() : Simulation("RotatingDrum") {
  setTimeMax(1e3);  // the phases end the run
  setTimeStepRatio(0.05);  // t_c / 20, as the other calibration and the spreading drivers
  setAdhesionRangeSprings(PowderParameters::adhesionRangeSprings);
  powder_.muS = 0.5;
  powder_.muR = 0.1;
}

std::vector<double> RotatingDrum::parseRpmList(const std::string& list) {
  std::vector<double> out;
  std::stringstream in(list);
  std::string item;
  const std::string allowed = "a comma-separated list of speeds, each 0 < rpm <= " + std::to_string(int(maxRpm));
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || item.find_first_not_of(" \t", used) != std::string::npos || !(v > 0.0 && v <= maxRpm))
      throw OptionError("option --rpm-list: '" + item + "' in '" + list + "' is not a speed; allowed: " + allowed);
    out.push_back(v);
  }
  if (out.empty() || list.back() == ',') throw OptionError("option --rpm-list: '" + list + "'; allowed: " + allowed);
  return out;
}

void RotatingDrum::addOptions(Options& o) {
  powder_.addOptions(o);  // --density ... --mu-r, --bond-number, --surface-energy, --d10 ... --d-max
  o.add("drum-radius", drumRadius_, "m", "inner radius R of the drum (its axis along y)", Range::above(0.0));
  o.add("drum-width", drumWidth_, "m", "periodic length of the slice along the axis (no end walls)",
        Range::above(0.0));
  o.add("fill", fill_, "-", "fraction of the drum's volume the bed fills (its solid volume: fill x drum volume x 0.6)",
        {0.0, 0.55, true, false});
  o.add("wall-mu-s", wallMuS_, "-", "sliding friction of the powder against the drum (a rough drum: 1)",
        Range::between(0.0, 10.0));
  o.add("wall-mu-r", wallMuR_, "-", "rolling friction of the powder against the drum", Range::between(0.0, 10.0));
  o.add("rpm", rpm_, "1/min", "drum speed in revolutions per minute (turns about +y; the bed rises on the -x side)",
        {0.0, maxRpm, true, false});
  o.add("rpm-list", rpmList_, "speeds a,b,c (rpm) run one after another in this run, instead of --rpm");
  o.add("startup-revolutions", startupRevolutions_, "rev", "revolutions at each speed before measuring",
        Range::between(0.0, 100.0));
  o.add("measure-revolutions", measureRevolutions_, "rev", "revolutions at each speed over which the angle is sampled",
        {0.0, 100.0, true, false});
  o.add("startup-time-min", startupTimeMin_, "s", "shortest start-up at each speed (a fast speed needs some flow "
        "times sqrt(R/g) to reach its regime, more than a few of its revolutions)", Range::between(0.0, 100.0));
  o.add("measure-time-min", measureTimeMin_, "s", "shortest measuring time at each speed", Range::between(0.0, 100.0));
  o.add("samples", samples_, "surface samples per speed, evenly spaced over the measuring time", Range::between(1, 100000));
  o.add("settle-speed", settleSpeed_, "m/s", "the bed is settled when the rms particle speed is below this",
        Range::above(0.0));
  o.add("settle-time-max", settleTimeMax_, "s", "longest settling (at the start, and after stopping)", Range::above(0.0));
  o.addSwitch("stop-and-settle", stopAndSettle_, "after the last speed, stop the drum, settle and measure the angle "
              "of the bed at rest (static_angle_deg)");
  o.add("cg-width", cgWidthRatio_, "D50", "width w of the coarse-graining kernel that finds the surface, in D50",
        Range::between(0.1, 10.0));
  o.add("fit-fraction", fitFraction_, "-", "middle part of the surface's extent across the drum fitted by the line",
        {0.0, 1.0, true, false});
  o.add("avalanche-drop", avalancheDrop_, "deg", "a fall of the angle by more than this from its last high is an "
        "avalanche of a slumping bed (the high its avalanche angle, the following low its rest angle)",
        {0.0, 90.0, true, false});
}

void RotatingDrum::setupInitialConditions() {
  powder_.finalise(options());
  powder_.normalModel = normalModel();
  if (options().given("rpm") && options().given("rpm-list"))
    throw OptionError("options --rpm and --rpm-list: give one of them, not both");
  rpms_ = rpmList_.empty() ? std::vector<double>{rpm_} : parseRpmList(rpmList_);
  const double dMax = powder_.dMax, dMin = powder_.dMin;
  if (!(drumWidth_ >= 2.0 * (dMax + 0.1 * dMin)))
    throw OptionError("option --drum-width: the periodic length must be at least twice the largest diameter plus "
                      "the neighbour skin, i.e. >= " + text(2.0 * (dMax + 0.1 * dMin)) + " m");
  if (!(drumRadius_ >= 5.0 * dMax))
    throw OptionError("option --drum-radius: must be at least 5 largest diameters (--d-max), i.e. >= " +
                      text(5.0 * dMax) + " m");
  samplesPerSpeed_.assign(rpms_.size(), {});
  surface_.cgWidth = cgWidthRatio_ * powder_.d50;
  surface_.spacing = 0.5 * surface_.cgWidth;
  surface_.fitFraction = fitFraction_;

  // species 0 the powder, 1 the drum (the powder's constants with the wall's friction)
  const std::uint32_t powder = std::uint32_t(species().add(powder_.species()));
  const std::uint32_t wall = std::uint32_t(species().add(powder_.speciesWithFriction(wallMuS_, wallMuR_)));
  species().set(powder, wall, powder_.speciesWithFriction(wallMuS_, wallMuR_));
  setRadiiForTimeStep(0.5 * dMin, 0.5 * powder_.d50, 0.5 * dMax);
  periodicBox().setPeriodic(1, 0.0, drumWidth_);
  drum_ = &addWall<CylinderWall>(Vec3(0, 0, 0), Vec3(0, 1, 0), drumRadius_, 0.0, CylinderWall::Side::inside);
  drum_->species = wall;
  fill();
  fallTime_ = std::sqrt(2.0 * 2.0 * drumRadius_ / -gravity().z());
  const double wallSpeed = 2.0 * M_PI * *std::max_element(rpms_.begin(), rpms_.end()) / 60.0 * drumRadius_;
  setImpactSpeed(std::max(wallSpeed, -gravity().z() * fallTime_));  // the Hertz time step's speed
}

// Random, non-overlapping placement in the square around the drum's cross-section (the whole
// slice), keeping in the order of placement the particles wholly inside the drum until the solid
// volume is reached; they then fall and settle.
void RotatingDrum::fill() {
  const ParticleSizeDistribution psd = powder_.sizeDistribution();
  const double R = drumRadius_, target = fill_ * M_PI * R * R * drumWidth_ * nominalSolidFraction;
  ParticleStore scratch;
  const double inside = M_PI * (R - 0.5 * powder_.d50) * (R - 0.5 * powder_.d50) / (4.0 * R * R);
  RandomFill::fill(scratch, periodicBox(), psd, Vec3(-R, 0, -R), Vec3(R, drumWidth_, R), 1.05 * target / inside,
                   powder_.density, 0, random());
  double volume = 0.0;
  for (std::size_t i = 0; i < scratch.size() && volume < target; ++i) {
    const Vec3& x = scratch.position[i];
    const double r = scratch.radius[i];
    if (std::hypot(x.x(), x.z()) >= R - r) continue;
    const double v = scratch.volume(i);
    if (volume + v - target > target - volume) break;  // the last one only if it brings us closer
    particles().add(x, Vec3::Zero(), r, powder_.density, 0);
    volume += v;
  }
  filled_ = particles().size();
  solidVolume_ = volume;
  if (volume < target - 4.0 * psd.meanVolume())
    throw OptionError("option --fill: " + text(fill_) + " asks for more powder than a loose random placement fits "
                      "in the drum (placed " + text(volume / target * fill_) + "); lower --fill");
}

double RotatingDrum::rmsSpeed() const { return particles().rmsSpeed(); }

double RotatingDrum::angularVelocity(std::size_t speed) const { return 2.0 * M_PI * rpms_[speed] / 60.0; }

double RotatingDrum::bedRotation() const {
  const ParticleStore& p = particles();
  const Vec3 a = drum_->axisPoint();
  double momentum = 0.0, inertia = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 r = p.position[i] - a;
    momentum += p.mass[i] * (r.z() * p.velocity[i].x() - r.x() * p.velocity[i].z());  // (r x v) . y
    inertia += p.mass[i] * (r.x() * r.x() + r.z() * r.z());
  }
  const double w = drum_->angularVelocity();
  return inertia > 0.0 && w != 0.0 ? momentum / (inertia * w) : 0.0;
}

double RotatingDrum::dynamicAngle(const DrumSurface& s) const { return -s.angleDeg; }

void RotatingDrum::startSpeed(std::size_t speed, double t) {
  speed_ = speed;
  sampleIndex_ = 0;
  phaseStart_ = t;
  phase_ = startupDuration(speed) > 0.0 ? Phase::Startup : Phase::Measure;
  drum_->setAngularVelocity(angularVelocity(speed));
}

void RotatingDrum::startStop(double t) {
  phaseStart_ = t;
  phase_ = Phase::Stop;
  drum_->setAngularVelocity(0.0);
}

DrumSurface RotatingDrum::measure(const std::string& label, bool last) {
  const DrumSurface s = measureDrumSurface(particles(), periodicBox(), drum_->axisPoint().x(), drum_->axisPoint().z(),
                                           drumRadius_, 0.0, drumWidth_, surface_);
  Hdf5Writer* h5 = output();
  if (!h5) return s;
  const bool turning = phase_ == Phase::Measure;
  h5->appendSeries("drum_angle", seriesColumns,
                   {time(), turning ? double(speed_) : -1.0, turning ? rpms_[speed_] : 0.0, s.valid ? 1.0 : 0.0,
                    s.valid ? dynamicAngle(s) : 0.0, s.slope, s.intercept, s.xFitLo, s.xFitHi, double(s.fitPoints),
                    s.bulkVolumeFraction, turning ? bedRotation() : 0.0});
  if (last) {
    const std::string g = "/drum/" + label;
    h5->writeArray(g + "/surface_x", s.x, {s.x.size()});
    h5->writeArray(g + "/surface_z", s.z, {s.z.size()});
    h5->setAttribute(g, "time", time());
    h5->setAttribute(g, "slope", s.slope);
    h5->setAttribute(g, "intercept", s.intercept);
    h5->setAttribute(g, "x_fit_lo", s.xFitLo);
    h5->setAttribute(g, "x_fit_hi", s.xFitHi);
    h5->setAttribute(g, "valid", s.valid);
  }
  return s;
}

void RotatingDrum::actionsAfterTimeStep() {
  const double t = time(), halfStep = 0.5 * timeStep();
  switch (phase_) {
    case Phase::Settle:
      if (steps() % checkEvery != 0) return;
      if ((t >= fallTime_ && rmsSpeed() < settleSpeed_) || t >= settleTimeMax_) {
        settleEnd_ = t;
        settledPhiBulk_ = measure("settled", true).bulkVolumeFraction;
        startSpeed(0, t);
      }
      break;
    case Phase::Startup:
      if (t + halfStep >= phaseStart_ + startupDuration(speed_)) {
        phaseStart_ = t;
        phase_ = Phase::Measure;
      }
      break;
    case Phase::Measure: {
      const double interval = measureDuration(speed_) / double(samples_);
      if (t + halfStep < phaseStart_ + double(sampleIndex_ + 1) * interval) return;
      const bool last = sampleIndex_ + 1 == std::size_t(samples_);
      const DrumSurface s = measure("speed_" + std::to_string(speed_), last);
      samplesPerSpeed_[speed_].push_back({t, s.valid ? dynamicAngle(s) : NAN, bedRotation()});
      ++sampleIndex_;
      if (!last) return;
      if (speed_ + 1 < rpms_.size()) startSpeed(speed_ + 1, t);
      else if (stopAndSettle_) startStop(t);
      else phase_ = Phase::Done;
      break;
    }
    case Phase::Stop:
      if (steps() % checkEvery != 0) return;
      if ((t >= phaseStart_ + fallTime_ && rmsSpeed() < settleSpeed_) || t >= phaseStart_ + settleTimeMax_) {
        stopEnd_ = t;
        const DrumSurface s = measure("static", true);
        staticValid_ = s.valid;
        staticAngle_ = dynamicAngle(s);
        phase_ = Phase::Done;
      }
      break;
    case Phase::Done:
      break;
  }
}

void RotatingDrum::actionsAfterSolve() {
  const double R = drumRadius_, g = -gravity().z();
  JsonObject speeds;
  std::vector<double> rpm, omega, froude, angle, angleStd, count, rotation, start;
  std::vector<double> avalancheAngle, restAngle, avalanches;
  for (std::size_t k = 0; k < rpms_.size(); ++k) {
    std::vector<double> a, b;
    for (const Sample& s : samplesPerSpeed_[k]) {
      if (std::isfinite(s.angleDeg)) a.push_back(s.angleDeg);
      b.push_back(s.bedRotation);
    }
    const Avalanches slumps = findAvalanches(a, avalancheDrop_);
    avalancheAngle.push_back(slumps.meanStartAngle());
    restAngle.push_back(slumps.meanRestAngle());
    avalanches.push_back(double(slumps.startAngles.size()));
    rpm.push_back(rpms_[k]);
    omega.push_back(angularVelocity(k));
    froude.push_back(angularVelocity(k) * angularVelocity(k) * R / g);  // Fr = w^2 R / g
    angle.push_back(a.empty() ? NAN : mean(a));
    angleStd.push_back(a.size() < 2 ? NAN : standardDeviation(a));
    count.push_back(double(a.size()));
    rotation.push_back(b.empty() ? NAN : mean(b));
  }
  speeds.set("rpm", rpm).set("angular_velocity", omega).set("froude", froude);
  speeds.set("dynamic_angle_deg", angle).set("dynamic_angle_std_deg", angleStd).set("samples", count);
  speeds.set("bed_rotation", rotation);
  speeds.set("avalanches", avalanches).set("avalanche_angle_deg", avalancheAngle).set("rest_angle_deg", restAngle);
  JsonObject& j = summary();
  j.set("surface_method", "coarse-grained volume fraction contour at half the bulk value, line over the middle");
  j.set("particles_filled", filled_);
  j.set("solid_volume", solidVolume_);
  j.set("drum_volume_fraction_of_solid", solidVolume_ / (M_PI * R * R * drumWidth_));
  j.set("surface_energy", powder_.surfaceEnergy);
  j.set("settle_end_time", settleEnd_);
  j.set("settled_phi_bulk", settledPhiBulk_);
  const double settledFill = settledPhiBulk_ > 0.0 ? solidVolume_ / (settledPhiBulk_ * M_PI * R * R * drumWidth_) : NAN;
  j.set("settled_fill", settledFill);
  j.set("completed", phase_ == Phase::Done);
  j.set("speeds", speeds);
  j.set("dynamic_angle_deg", angle.front());
  j.set("dynamic_angle_std_deg", angleStd.front());
  j.set("rest_angle_deg", restAngle.front());
  if (stopAndSettle_) {
    j.set("static_angle_deg", staticValid_ && phase_ == Phase::Done ? staticAngle_ : NAN);
    j.set("stop_end_time", stopEnd_);
  }
  if (quiet()) return;
  std::cout << "RotatingDrum: R = " << R * 1e3 << " mm, slice " << drumWidth_ * 1e3 << " mm, " << filled_
            << " particles, settled fill " << text(settledFill)
            << (phase_ == Phase::Done ? "" : " (stopped by --time-max before the end)") << "\n";
  for (std::size_t k = 0; k < rpms_.size(); ++k)
    std::cout << "RotatingDrum: " << text(rpm[k]) << " rpm (Fr = " << text(froude[k]) << "): dynamic angle "
              << text(angle[k]) << " deg, std " << text(angleStd[k]) << " deg over " << count[k]
              << " samples; bed turns at " << text(rotation[k]) << " of the drum"
              << (avalanches[k] > 0 ? "; " + text(avalanches[k]) + " avalanches from " + text(avalancheAngle[k]) +
                                          " deg, at rest at " + text(restAngle[k]) + " deg"
                                    : std::string())
              << "\n";
  if (stopAndSettle_ && phase_ == Phase::Done)
    std::cout << "RotatingDrum: after stopping, static angle " << text(staticAngle_) << " deg\n";
}

void RotatingDrum::writeState(RestartWriter& w) const {
  w.put(std::uint64_t(phase_));
  w.put(std::uint64_t(speed_));
  w.put(std::uint64_t(sampleIndex_));
  for (double v : {phaseStart_, settleEnd_, stopEnd_, settledPhiBulk_, staticAngle_}) w.put(v);
  w.put(std::uint64_t(staticValid_));
  for (const std::vector<Sample>& samples : samplesPerSpeed_) {
    w.put(std::uint64_t(samples.size()));
    for (const Sample& s : samples)
      for (double v : {s.time, s.angleDeg, s.bedRotation}) w.put(v);
  }
}

void RotatingDrum::readState(RestartReader& r) {
  phase_ = Phase(r.getUint());
  speed_ = r.getUint();
  sampleIndex_ = r.getUint();
  for (double* v : {&phaseStart_, &settleEnd_, &stopEnd_, &settledPhiBulk_, &staticAngle_}) *v = r.getDouble();
  staticValid_ = r.getUint() != 0;
  for (std::vector<Sample>& samples : samplesPerSpeed_) {
    samples.resize(r.getUint());
    for (Sample& s : samples) {
      s.time = r.getDouble();
      s.angleDeg = r.getDouble();
      s.bedRotation = r.getDouble();
    }
  }
  const bool turning = phase_ == Phase::Startup || phase_ == Phase::Measure;
  drum_->setAngularVelocity(turning ? angularVelocity(speed_) : 0.0);
}

std::string RotatingDrum::phase() const {
  switch (phase_) {
    case Phase::Settle: return "settle";
    case Phase::Startup: return "start-up " + text(rpms_[speed_]) + " rpm";
    case Phase::Measure: return "measure " + text(rpms_[speed_]) + " rpm";
    case Phase::Stop: return "stopped";
    case Phase::Done: return "done";
  }
  return "";
}

double RotatingDrum::expectedEndTime() const {
  const auto perSpeed = [&](std::size_t k) { return startupDuration(k) + measureDuration(k); };
  double t = phase_ == Phase::Settle ? std::max(time(), std::max(fallTime_, std::min(settleTimeMax_, 2.0 * fallTime_)))
                                     : time();
  if (phase_ == Phase::Done) return t;
  std::size_t next = 0;
  if (phase_ == Phase::Startup || phase_ == Phase::Measure) {
    const double startup = startupDuration(speed_);
    t = (phase_ == Phase::Startup ? phaseStart_ + perSpeed(speed_) : phaseStart_ + perSpeed(speed_) - startup);
    next = speed_ + 1;
  }
  if (phase_ != Phase::Stop)
    for (std::size_t k = next; k < rpms_.size(); ++k) t += perSpeed(k);
  if (stopAndSettle_) t = (phase_ == Phase::Stop ? phaseStart_ : t) + 2.0 * fallTime_;
  return t;
}

}  // namespace dpm

int main(int argc, char** argv) { return dpm::runDriver<dpm::RotatingDrum>(argc, argv); }
