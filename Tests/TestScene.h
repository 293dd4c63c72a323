#pragma once
// A Simulation whose hooks are lambdas, so that a test builds a small scene in place and runs it
// in-process through configure() and solve(), then reads the particles and the energy budget.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "Kernel/Simulation.h"
#include "Species/SpeciesParameters.h"
#include "Walls/PlaneWall.h"

namespace dpm::test {

inline std::string number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

class Scene : public Simulation {
 public:
  Scene() : Simulation("KernelTest") {}
  std::function<void(Scene&)> setup, before, after, external;
  std::function<bool(Scene&)> proceed;

  // Runs until timeMax (or until proceed() says stop) with the Kernel options in `extra`. The
  // output goes to dpm-tests/<pid>/<name> (below the working directory) and is deleted afterwards unless the environment
  // variable DPM_KEEP_TEST_OUTPUT is set.
  void run(const std::string& name, double timeMax, const std::vector<std::string>& extra = {}) {
    const std::string folder = "dpm-tests/" + std::to_string(::getpid());
    std::vector<std::string> args{"test", "--out", folder + "/" + name, "--quiet", "--overwrite", "--time-max",
                                  number(timeMax)};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    if (!configure(int(argv.size()), argv.data())) throw std::runtime_error("configure() refused the options");
    solve();
    std::error_code ignored;
    if (!std::getenv("DPM_KEEP_TEST_OUTPUT")) std::filesystem::remove_all(folder, ignored);
  }

 protected:
  void setupInitialConditions() override {
    if (setup) setup(*this);
  }
  void actionsBeforeTimeStep() override {
    if (before) before(*this);
  }
  void actionsAfterTimeStep() override {
    if (after) after(*this);
  }
  bool continueSolve() override { return proceed ? proceed(*this) : true; }
  void addExternalForces() override {
    if (external) external(*this);
  }
};

constexpr double density = 4430.0;
constexpr double gravity = standardGravity;

// Species with collision time tc and restitution e for a pair of effective mass mEff.
inline SpeciesParameters makeSpecies(double tc, double e, double mEff, double muS = 0.0, double muR = 0.0,
                                     double gamma = 0.0) {
  SpeciesParameters s;
  s.density = density;
  s.setCollisionTimeAndRestitution(tc, e, mEff);
  s.slidingFriction = muS;
  s.rollingFriction = muR;
  s.surfaceEnergy = gamma;
  return s;
}

inline double mass(double r) { return sphereMass(r, density); }

// Records when the overlap becomes positive and when it returns to zero (linear interpolation
// between the steps).
struct ContactWatch {
  double start = NAN, end = NAN;
  void observe(double t, double overlap) {
    if (havePrevious_ && std::isnan(start) && overlap > 0.0) start = crossing(t, overlap);
    else if (havePrevious_ && !std::isnan(start) && std::isnan(end) && overlap <= 0.0) end = crossing(t, overlap);
    previousTime_ = t;
    previousOverlap_ = overlap;
    havePrevious_ = true;
  }
  bool over() const { return !std::isnan(end); }
  double duration() const { return end - start; }

 private:
  double crossing(double t, double overlap) const {
    return previousTime_ + (t - previousTime_) * previousOverlap_ / (previousOverlap_ - overlap);
  }
  bool havePrevious_ = false;
  double previousTime_ = 0.0, previousOverlap_ = 0.0;
};

// Time at which a sampled quantity first drops to zero or below, and the value then of a companion
// quantity sampled with it (both interpolated linearly between the steps).
struct ZeroCrossing {
  double time = NAN, companion = NAN;
  void observe(double t, double value, double companionValue = 0.0) {
    if (std::isnan(time) && havePrevious_ && value <= 0.0 && previous_ > 0.0) {
      const double s = previous_ / (previous_ - value);
      time = previousTime_ + s * (t - previousTime_);
      companion = previousCompanion_ + s * (companionValue - previousCompanion_);
    }
    previous_ = value;
    previousTime_ = t;
    previousCompanion_ = companionValue;
    havePrevious_ = true;
  }
  bool found() const { return !std::isnan(time); }

 private:
  bool havePrevious_ = false;
  double previous_ = 0.0, previousTime_ = 0.0, previousCompanion_ = 0.0;
};

}  // namespace dpm::test
