// A settled polydisperse bed of --particles particles (1e3, 1e4, 1e5), with all effects on, timed
// over --steps steps, to show that the cost grows linearly with the number of particles. A cell of
// about 1000 particles (periodic in x and y) is settled once under gravity, then tiled in x and y.
#include <cmath>

#include "Drivers/Benchmarks/BenchmarkReport.h"
#include "Drivers/Spreading/SpreadingParameters.h"
#include "Boundaries/RandomFill.h"
#include "Boundaries/ParticleSizeDistribution.h"
#include "Walls/PlaneWall.h"

using namespace dpm;

namespace {
constexpr double cellWidth = 0.6e-3;  // of the settled cell, in x and y

// Settles the cell that the benchmark tiles.
class BedCell : public Simulation {
 public:
  BedCell(const SpreadingParameters& scene, double settleTime) : Simulation("BedCell"), scene_(scene) {
    setTimeMax(settleTime);
    setTimeStepRatio(0.05);
    setSkinRatio(0.3);
    setRestartInterval(0.0);
  }

 protected:
  void setupInitialConditions() override {
    species().add(scene_.species());
    const ParticleSizeDistribution psd(scene_.d10, scene_.d50, scene_.d90, scene_.dMin, scene_.dMax);
    setRadiiForTimeStep(0.5 * scene_.dMin, 0.5 * scene_.d50, 0.5 * scene_.dMax);
    periodicBox().setPeriodic(0, 0.0, cellWidth);
    periodicBox().setPeriodic(1, 0.0, cellWidth);
    addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero());
    const double volume = 1000.0 * psd.meanVolume();
    RandomFill::fill(particles(), periodicBox(), psd, Vec3(0, 0, 0),
                            Vec3(cellWidth, cellWidth, volume / (cellWidth * cellWidth * 0.35)), volume,
                            scene_.density, 0, random());
  }

 private:
  SpreadingParameters scene_;
};
}  // namespace

class ScalingBenchmark : public Simulation {
 public:
  ScalingBenchmark() : Simulation("ScalingBenchmark") {
    setTimeStepRatio(0.05);
    setSkinRatio(0.3);
    setOutputIntervals(0.0, 1e9);
    setRestartInterval(0.0);
    scene_.bondNumber = 4.0;
  }

 protected:
  void addOptions(Options& o) override {
    o.add("particles", particles_, "particles in the bed (a multiple of the ~1000-particle cell)",
          Range::between(1, 1e7));
    o.add("steps", steps_, "time steps timed", Range::between(1, 1e9));
    o.add("settle-time", settleTime_, "s", "settling time of the cell before tiling", Range::above(0.0));
    o.add("mu-s", scene_.muS, "-", "sliding friction (0: switched off)", Range::between(0.0, 10.0));
    o.add("mu-r", scene_.muR, "-", "rolling friction (0: switched off)", Range::between(0.0, 10.0));
    o.add("bond-number", scene_.bondNumber, "-", "Bo_50 of the adhesion (0: switched off)", Range::between(0.0, 1e4));
  }

  void setupInitialConditions() override {
    scene_.surfaceEnergy = scene_.surfaceEnergyFromBondNumber(scene_.bondNumber);
    BedCell cell(scene_, settleTime_);
    const std::string cellOut = outputDirectory() + "/cell";
    const std::string threadCount = std::to_string(threads());
    const char* argv[] = {"BedCell", "--out", cellOut.c_str(), "--quiet", "--threads", threadCount.c_str()};
    cell.configure(6, argv);
    cell.solve();
    // tile the settled cell: kx x ky copies, as close to square as the count allows
    const long long tiles = std::max(1LL, std::llround(double(particles_) / double(cell.particles().size())));
    long long kx = std::llround(std::sqrt(double(tiles)));
    while (tiles % kx != 0) --kx;
    const long long ky = tiles / kx;
    species().add(scene_.species());
    setRadiiForTimeStep(0.5 * scene_.dMin, 0.5 * scene_.d50, 0.5 * scene_.dMax);
    periodicBox().setPeriodic(0, 0.0, double(kx) * cellWidth);
    periodicBox().setPeriodic(1, 0.0, double(ky) * cellWidth);
    addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero());
    const ParticleStore& c = cell.particles();
    for (long long a = 0; a < kx; ++a)
      for (long long b = 0; b < ky; ++b)
        for (std::size_t i = 0; i < c.size(); ++i) {
          Vec3 x = c.position[i];
          for (int axis = 0; axis < 2; ++axis) x[axis] -= cellWidth * std::floor(x[axis] / cellWidth);
          x += Vec3(double(a) * cellWidth, double(b) * cellWidth, 0.0);
          particles().add(x, c.velocity[i], c.radius[i], scene_.density, 0, c.angularVelocity[i]);
        }
    tiles_ = std::to_string(kx) + " x " + std::to_string(ky);
  }

  bool continueSolve() override { return steps() < std::uint64_t(steps_); }

  void actionsAfterSolve() override {
    reportBenchmark(*this, "settled bed, " + tiles_ + " tiles of a 0.6 mm cell, all effects");
    summary().set("tiles", tiles_);
  }

 private:
  SpreadingParameters scene_;
  long long particles_ = 10000, steps_ = 1000;
  double settleTime_ = 0.015;
  std::string tiles_;
};

int main(int argc, char** argv) { return runDriver<ScalingBenchmark>(argc, argv); }
