#pragma once
// The Kernel: a simulation base class with virtual hooks. A driver derives from it, overrides
// what its experiment needs, and hands argc/argv to run().
//
//   per step: actionsBeforeTimeStep -> kick-drift (velocity Verlet) -> neighbour list (when due)
//             -> forces (pairs, walls) -> kick -> actionsAfterTimeStep -> output when due
#include <chrono>
#include <cstdint>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "Base/PhysicalConstants.h"
#include "Boundaries/DeletionBoundary.h"
#include "Boundaries/InsertionBoundary.h"
#include "Kernel/EnergyBudget.h"
#include "IO/JsonWriter.h"
#include "Kernel/NeighbourList.h"
#include "Kernel/Options.h"
#include "Base/ParticleStore.h"
#include "Boundaries/PeriodicBox.h"
#include "Kernel/ThreadPool.h"
#include "Kernel/ForceEngine.h"
#include "IO/XdmfWriter.h"
#include "Species/SpeciesTable.h"
#include "Walls/Wall.h"

namespace dpm {

class Hdf5Writer;
struct PairPassScratch;
class RestartWriter;
class RestartReader;

// A run that cannot go on (a non-finite value, an overlap past the bound): the message says which
// particle, when and why. The files written so far stay valid and record that the run stopped.
class RunStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Simulation {
 public:
  // The files of a run in its --out folder (--overwrite removes them; run.lock stays).
  static constexpr const char* runFiles[] = {"summary.json", "run.h5",       "run.h5.part",  "run.xdmf",
                                             "run.restart",  "phi_bar.png",  "top_view.png", "side_view.png",
                                             "retained_psd.png"};
  explicit Simulation(std::string driverName);
  virtual ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Parses the options, runs, writes the output; returns the process exit code
  // (0 done, 1 run failed, 2 bad input, 3 stopped by a guard). Errors are reported on stderr.
  int run(int argc, const char* const* argv);
  // The two halves of run(), for tests: configure() returns false after --help.
  bool configure(int argc, const char* const* argv);
  void solve();

  // --- scene ---------------------------------------------------------------------------------
  ParticleStore& particles() { return particles_; }
  const ParticleStore& particles() const { return particles_; }
  SpeciesTable& species() { return species_; }
  PeriodicBox& periodicBox() { return box_; }
  template <class W, class... Args>
  W& addWall(Args&&... args) {
    walls_.push_back(std::make_unique<W>(std::forward<Args>(args)...));
    return static_cast<W&>(*walls_.back());
  }
  const std::vector<std::unique_ptr<Wall>>& walls() const { return walls_; }
  void setGravity(const Vec3& g) { gravity_ = g; }
  const Vec3& gravity() const { return gravity_; }
  // Removes the particles in these slots (their dissipated energy is kept in the budget).
  void removeParticles(const std::vector<std::uint32_t>& slots);
  // Adds f to particle i's force for this step (inside addExternalForces only); its work is booked
  // as external_work in the energy budget. Arrays for it exist only once a driver uses it.
  void addExternalForce(std::size_t i, const Vec3& f);
  // Takes in particles a driver added to particles() during the run: their force becomes their
  // weight, their energy is booked as inserted, and the next step rebuilds the neighbour list.
  // The Kernel also calls it itself before each step, so forgetting it is harmless.
  void particlesAdded();
  // Particles whose centres pass this plane are removed after every step (and counted there).
  DeletionBoundary& addDeletionBoundary(const Vec3& normal, const Vec3& point) {
    deletionBoundaries_.push_back(std::make_unique<DeletionBoundary>(normal, point));
    return *deletionBoundaries_.back();
  }
  // Inserts batches of particles during the run (after the step at which each batch is due).
  InsertionBoundary& addInsertionBoundary(const ParticleSizeDistribution& psd, const InsertionSettings& settings) {
    insertionBoundaries_.push_back(std::make_unique<InsertionBoundary>(psd, settings));
    return *insertionBoundaries_.back();
  }

  // --- time ----------------------------------------------------------------------------------
  double time() const { return time_; }
  double timeStep() const { return timeStep_; }
  double timeMax() const { return timeMax_; }
  void setTimeMax(double t) { timeMax_ = t; }
  // Defaults of --time-step-ratio, --skin-ratio, --snapshot-interval and --energy-interval for
  // this driver (call in the constructor).
  void setTimeStepRatio(double ratio) { timeStepRatio_ = ratio; }
  void setSkinRatio(double ratio) { skinRatio_ = ratio; }
  void setRestartInterval(double interval) { restartInterval_ = interval; }
  // Default of --adhesion-range-springs for this driver (call in the constructor; Kernel: drop).
  void setAdhesionRangeSprings(AdhesionRangeSprings s) {
    adhesionRangeSprings_ = s == AdhesionRangeSprings::freeze ? "freeze" : "drop";
  }
  void setOutputIntervals(double snapshot, double energy) {
    snapshotInterval_ = snapshot;
    energyInterval_ = energy;
  }
  std::uint64_t steps() const { return steps_; }
  // Radii from which the time step and the reported pair properties follow (e.g. those of the
  // size distribution); without this call they are taken from the particles at the start.
  void setRadiiForTimeStep(double smallest, double median, double largest);

  // --- diagnostics ---------------------------------------------------------------------------
  EnergyBudget energy() const;
  double maxOverlapRatio() const { return maxOverlapRatio_; }
  const NeighbourList& neighbourList() const { return neighbours_; }
  const ForceEngine& forceEngine() const { return *engine_; }  // from solve() on
  // --normal: the normal force model the species must be made for ("linear" or "hertz")
  const std::string& normalModel() const { return lawChoice_.normal; }
  // --dashpot-velocity: the velocity the dashpots see (Species/DashpotVelocity.h)
  DashpotVelocity dashpotVelocity() const { return dashpots_; }
  // The impact speed the Hertz collision time and time step refer to, unless --impact-speed is given.
  void setImpactSpeed(double speed) {
    if (!options().given("impact-speed")) impactSpeed_ = speed;
  }
  // Memory held by the particle, contact and buffer arrays.
  std::size_t memoryBytes() const;
  // Contacts now (pairs and wall contacts that touch or attract).
  std::size_t contactCount() const;
  const std::string& outputDirectory() const { return outputDirectory_; }
  const std::string& driverName() const { return driverName_; }
  std::mt19937_64& random() { return random_; }
  // Results the driver adds to summary.json (in actionsAfterSolve, typically).
  JsonObject& summary() { return summary_; }
  Hdf5Writer* output() { return output_.get(); }
  // A 2-D field written to run.h5 (e.g. a layer map) that run.xdmf should show in ParaView.
  void addXdmfImage(const XdmfImage& image) { xdmfImages_.push_back(image); }
  int threads() const { return threads_; }
  bool quiet() const { return quiet_; }

 protected:
  // --- hooks (called once per run or once per step, never per particle) ---------------------------
  virtual void addOptions(Options& /*options*/) {}
  virtual void setupInitialConditions() {}
  virtual void actionsBeforeTimeStep() {}
  virtual void actionsAfterTimeStep() {}
  // The driver's own forces (drag, a field), once per step after the contact forces and before
  // the second half-kick: call addExternalForce(i, f) for each. Read velocities and positions
  // here, not forces (the contacts' are not complete yet).
  virtual void addExternalForces() {}
  virtual bool continueSolve() { return true; }
  virtual void actionsAfterSolve() {}
  // The driver's own state for restart files (phase, times, counters); read back in the same order.
  virtual void writeState(RestartWriter& /*w*/) const {}
  virtual void readState(RestartReader& /*r*/) {}
  // Shown in the progress line: the phase, and the simulated time at which the run should end.
  virtual std::string phase() const { return "run"; }
  virtual double expectedEndTime() const { return timeMax_; }
  const Options& options() const { return *options_; }

 private:
  void addKernelOptions(Options& o);
  void start();
  void resume();
  void runLoop();
  void checkFinite() const;
  void checkpoint();
  void writeRestart(const std::string& path) const;
  void readRestart(RestartReader& r);
  void finishOutput(const std::string& status);
  void chooseContactLaw();  // the force engine, once the driver has added its species
  void setAdhesionForceRule();  // --adhesion-force-max species: the species' f_max, once the radii are known
  void checkMaterials() const;  // every species usable with the law, or OptionError
  void resolveTimeStep();
  void prepareOutput();
  void claimOutputDirectory();
  void rebuildNeighbours(const std::vector<std::uint32_t>* newToOld = nullptr);
  void reorder(const std::vector<std::uint32_t>& newToOld);  // keeps these slots, in this order
  std::vector<std::uint32_t> spatialOrder(double cellSize) const;
  static constexpr std::size_t sortEveryBuilds = 10;
  static constexpr std::size_t sortMinimumParticles = 1000;  // smaller scenes fit in cache anyway
  void updateLargestRadius();
  double cohesionRange(double largestRadius) const;  // the largest of any pair (0 without cohesion range)
  void checkPeriodicLengths() const;
  void resetForces(std::size_t i);  // gravity only, no torque
  // One step of velocity Verlet, in its named phases: the first half-kick with the old forces and
  // the drift (resetting the forces in the same sweep); the contact forces (pairs, walls); the
  // driver's external forces; the second half-kick, which adds the pairs' shares that cross into
  // a later block first (one sweep over memory less each).
  void firstHalfKickAndDrift();
  // With predicted dashpots: the arrays of the predicted velocities sized to the particles (the
  // angular ones only when the law has torques); nothing otherwise.
  void sizePredictedVelocities();
  void computeContactForces();
  void secondHalfKick();
  void initialForces();  // the same forces at the start, before the first step
  void step();
  template <class Loop>
  void withExternalForces(Loop&& loop);  // loop(std::true_type) once external forces are used
  void writeSnapshot();
  void writeEnergySample();
  void writeSummary(double wallSeconds, const std::string& stopReason);
  void progress(bool force);
  void reportPairs(JsonObject& j) const;

  std::string driverName_;
  ParticleStore particles_;
  SpeciesTable species_;
  PeriodicBox box_;
  std::vector<std::unique_ptr<Wall>> walls_;
  std::vector<std::unique_ptr<DeletionBoundary>> deletionBoundaries_;
  std::vector<std::unique_ptr<InsertionBoundary>> insertionBoundaries_;
  NeighbourList neighbours_;
  Vec3 gravity_ = Vec3(0.0, 0.0, -standardGravity);
  ContactLawChoice lawChoice_;         // --normal, --tangential, --rolling, --cohesion
  std::string adhesionRangeSprings_ = "drop";  // --adhesion-range-springs
  std::string adhesionForceMax_ = "pair";      // --adhesion-force-max
  std::string dashpotVelocityName_ = "half-step";  // --dashpot-velocity
  DashpotVelocity dashpots_ = DashpotVelocity::halfStep;  // its value, from configure() on
  std::unique_ptr<ForceEngine> engine_;  // the law's forces and contact history, from solve() on
  double impactSpeed_ = 1.0;            // --impact-speed: the Hertz collision time and time step refer to it
  bool structureChanged_ = true;
  double largestRadius_ = 0.0;  // of the particles at the last rebuild

  // options
  std::unique_ptr<Options> options_;
  std::string outputDirectory_;
  double timeMax_ = 1e-3;
  double timeStepOption_ = 0.0;
  double timeStepRatio_ = 0.02;
  double skinRatio_ = 0.1;
  double snapshotInterval_ = 0.0;
  double energyInterval_ = 0.0;
  long long seed_ = 1;
  int threads_ = 1;
  bool force_ = false;
  bool overwrite_ = false;
  bool checkOnly_ = false;  // --check
  int outputLock_ = -1;  // descriptor of --out/run.lock, locked while this run owns the folder
  std::string restartFile_;
  double restartInterval_ = 0.0;
  double maxOverlapLimit_ = 0.2;
  bool quiet_ = false;

  // state
  double time_ = 0.0;
  double timeStep_ = 0.0;
  std::uint64_t steps_ = 0;
  double particleSteps_ = 0.0;
  double maxOverlapRatio_ = 0.0, maxOverlapTime_ = 0.0;
  std::uint64_t maxOverlapParticle_ = 0;
  std::string maxOverlapPartner_ = "none";
  double wallWork_ = 0.0;
  Dissipation dissipation_;  // per particle slot, accumulated over the run
  double energyOfRemoved_ = 0.0;  // mechanical energy the removed particles took with them
  double energyInserted_ = 0.0;   // mechanical energy the particles added during the run brought
  std::vector<Vec3> externalForce_;   // this step's external force per slot (empty: none used)
  std::vector<double> externalWork_;  // the work it did so far, per slot
  double externalWorkOfRemoved_ = 0.0;
  std::size_t knownParticles_ = 0;  // particles the Kernel has taken in (the rest were just added)
  double balanceAtStart_ = 0.0;   // EnergyBudget::balance() at t = 0
  bool radiiGiven_ = false;
  double radiiForTimeStep_[3] = {0.0, 0.0, 0.0};
  double nextSnapshot_ = 0.0, nextEnergy_ = 0.0, nextRestart_ = 0.0, lastSnapshotTime_ = -1.0;
  double wallSecondsBefore_ = 0.0;  // spent before the restart this run resumed from
  std::uint64_t loopStartSteps_ = 0;  // where this process's time loop began (for its rates)
  double loopStartParticleSteps_ = 0.0;
  std::mt19937_64 random_;
  JsonObject summary_;
  std::unique_ptr<Hdf5Writer> output_;
  std::vector<XdmfSnapshot> xdmfSnapshots_;
  std::vector<XdmfImage> xdmfImages_;
  std::unique_ptr<PairPassScratch> pairScratch_;
  std::unique_ptr<ThreadPool> pool_;
  std::chrono::steady_clock::time_point wallStart_, lastProgress_;
};

// main() of a driver: return dpm::runDriver<MyDriver>(argc, argv);
template <class Driver>
int runDriver(int argc, char** argv) {
  Driver driver;
  return driver.run(argc, argv);
}

}  // namespace dpm
