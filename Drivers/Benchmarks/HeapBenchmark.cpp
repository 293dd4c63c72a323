// The paper's heap (a settled heap of the paper preset, 17268 particles, read from a run's HDF5 file) with the blade
// moving through it, timed over --steps steps. Options switch effects off (--mu-s 0, --mu-r 0,
// --bond-number 0) and choose --threads; summary.json gets particle_steps_per_second.
//   make the heap once: build/Drivers/Spreading/BladeSpreading --preset paper --settle-speed 1e-12
//                       --settle-time-max 1 --time-max 0.04 --restart-interval 0 --out out/heap-paper
#include "Drivers/Benchmarks/BenchmarkReport.h"
#include "Drivers/Spreading/SpreadingParameters.h"
#include "IO/SnapshotReader.h"
#include "Walls/ConvexPolyhedronWall.h"
#include "Walls/PlaneWall.h"

using namespace dpm;

class HeapBenchmark : public Simulation {
 public:
  HeapBenchmark() : Simulation("HeapBenchmark") {
    setTimeStepRatio(0.05);
    setSkinRatio(0.3);
    setOutputIntervals(0.0, 1e9);  // no energy samples inside the timed loop
    scene_.bondNumber = 4.0;
    scene_.toolSpeed = 0.1;
    scene_.width = 1e-3;
    scene_.length = 10e-3;
    scene_.heapXMin = 0.5e-3;
  }

 protected:
  void addOptions(Options& o) override {
    o.add("heap", heapFile_, "run.h5 whose last snapshot is the settled heap");
    o.add("steps", steps_, "time steps timed", Range::between(1, 1e9));
    o.add("mu-s", scene_.muS, "-", "sliding friction (0: switched off)", Range::between(0.0, 10.0));
    o.add("mu-r", scene_.muR, "-", "rolling friction (0: switched off)", Range::between(0.0, 10.0));
    o.add("bond-number", scene_.bondNumber, "-", "Bo_50 of the adhesion (0: switched off)", Range::between(0.0, 1e4));
    o.add("tool-speed", scene_.toolSpeed, "m/s", "blade speed", Range::atLeast(0.0));
    o.add("width", scene_.width, "m", "periodic width of the heap's bed", Range::above(0.0));
    o.add("youngs-modulus", scene_.youngsModulus, "Pa", "Young's modulus (--normal hertz)", Range::atLeast(0.0));
    o.add("poisson-ratio", scene_.poissonRatio, "-", "Poisson's ratio (--normal hertz)", {-1.0, 0.5, true, true});
  }

  void setupInitialConditions() override {
    scene_.surfaceEnergy = scene_.surfaceEnergyFromBondNumber(scene_.bondNumber);
    scene_.normalModel = normalModel();
    setImpactSpeed(scene_.toolSpeed);
    species().add(scene_.species());
    setRadiiForTimeStep(0.5 * scene_.dMin, 0.5 * scene_.d50, 0.5 * scene_.dMax);
    periodicBox().setPeriodic(1, 0.0, scene_.width);
    addWall<PlaneWall>(Vec3(0, 0, 1), Vec3::Zero());
    addDeletionBoundary(Vec3(1, 0, 0), Vec3(scene_.length, 0, 0));
    try {
      readSnapshot(heapFile_, -1, scene_.density, 0, particles());
    } catch (const std::exception& e) {
      throw OptionError(std::string("option --heap: ") + e.what() + " (make it as the file's header says)");
    }
    auto& blade = addWall<ConvexPolyhedronWall>(
        ConvexPolyhedronWall::blade(scene_.heapXMin, scene_.gap, scene_.bladeThickness, 3e-3));
    blade.setTranslation(Vec3(scene_.toolSpeed, 0, 0), 0.0);
  }

  bool continueSolve() override { return steps() < std::uint64_t(steps_); }

  void actionsAfterSolve() override {
    std::string effects = normalModel() == "hertz" ? "hertz" : "normal";
    if (scene_.muS > 0) effects += "+sliding";
    if (scene_.muR > 0) effects += "+rolling";
    if (scene_.surfaceEnergy > 0) effects += "+adhesion";
    reportBenchmark(*this, "settled paper heap, blade at " + std::to_string(scene_.toolSpeed) + " m/s, " + effects);
    summary().set("effects", effects);
  }

 private:
  SpreadingParameters scene_;
  std::string heapFile_ = "out/heap-paper/run.h5";
  long long steps_ = 2000;
};

int main(int argc, char** argv) { return runDriver<HeapBenchmark>(argc, argv); }
