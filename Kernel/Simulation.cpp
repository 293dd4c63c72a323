#include "Kernel/Simulation.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "IO/AtomicFile.h"
#include "Kernel/ForceLoop.h"
#include "Kernel/KickSweep.h"
#include "IO/Hdf5Writer.h"

namespace dpm {

Simulation::Simulation(std::string driverName)
    : driverName_(std::move(driverName)), outputDirectory_("out/" + driverName_),
      pairScratch_(std::make_unique<PairPassScratch>()) {}

Simulation::~Simulation() {
  if (outputLock_ >= 0) ::close(outputLock_);  // releases the folder (the kernel does so at exit too)
}

void Simulation::addKernelOptions(Options& o) {
  o.add("out", outputDirectory_, "output folder (created if missing)");
  o.add("time-max", timeMax_, "s", "simulated time at which the run stops", Range::above(0.0));
  o.add("time-step", timeStepOption_, "s", "time step; 0: use --time-step-ratio", Range::atLeast(0.0));
  o.add("time-step-ratio", timeStepRatio_, "-",
        "time step as a fraction of the shortest collision time (pair of the smallest particles)",
        {0.0, 1.0, true, false});
  o.add("skin-ratio", skinRatio_, "-", "neighbour-list skin as a fraction of the smallest particle diameter",
        {0.0, 10.0, true, false});
  o.add("snapshot-interval", snapshotInterval_, "s", "time between particle snapshots in the HDF5 file; "
        "0: first and last only", Range::atLeast(0.0));
  o.add("energy-interval", energyInterval_, "s", "time between energy samples; 0: time-max/200",
        Range::atLeast(0.0));
  o.add("seed", seed_, "seed of the random number generator", Range::atLeast(0.0));
  o.add("threads", threads_, "number of threads (results are identical for any number)", Range::between(1, 256));
  o.addSwitch("force", force_, "run even if the time step exceeds the stability limit");
  o.addSwitch("overwrite", overwrite_, "replace the earlier run in --out (its files are removed first)");
  o.addSwitch("check", checkOnly_, "check the options (everything they decide, the scene's set-up included) and "
              "exit without running or writing anything: 0 valid, 2 refused");
  o.add("max-overlap-ratio", maxOverlapLimit_, "-", "stop the run when an overlap exceeds this fraction of the "
        "smaller diameter of its pair", Range::above(0.0));
  o.add("restart-interval", restartInterval_, "s", "time between restart files (run.restart, with run.h5 at the "
        "same point); 0: none", Range::atLeast(0.0));
  o.add("restart", restartFile_, "resume from this restart file (written by the same driver and version, with "
        "the same physical options), writing on into --out");
  o.addSwitch("quiet", quiet_, "no progress line");
  auto models = [](std::vector<std::string> names, bool automatic) {
    if (automatic) names.insert(names.begin(), "auto");
    return names;
  };
  o.add("normal", lawChoice_.normal, "normal force model: linear (spring-dashpot, --kn --eta-n) or hertz (Hertz "
        "with the LIGGGHTS/EDEM dashpot, from Young's modulus, Poisson's ratio and restitution)",
        models(NormalModels::nameList(), false));
  o.add("tangential", lawChoice_.tangential, "sliding friction model (when mu_s > 0): linear spring-dashpot or "
        "mindlin (no-slip Mindlin stiffness, with --normal hertz); auto: linear with linear, mindlin with hertz",
        models(TangentialModels::nameList(), true));
  o.add("rolling", lawChoice_.rolling, "rolling friction model (when mu_r > 0): spring (spring-dashpot, with "
        "--normal linear) or cdt (constant directional torque); auto: spring with linear, cdt with hertz",
        models(RollingModels::nameList(), true));
  o.add("cohesion", lawChoice_.cohesion, "cohesion model (when the surface or cohesion energy > 0): linear (the "
        "paper's reversible adhesion, with --normal linear) or sjkr (simplified JKR, with --normal hertz); auto: "
        "linear with linear, sjkr with hertz", models(CohesionModels::nameList(), true));
  o.add("adhesion-range-springs", adhesionRangeSprings_, "the sliding and rolling springs of a pair inside the "
        "adhesion range without overlap (where it has no friction): drop (released, their energy dissipated) or "
        "freeze (kept unchanged until the pair overlaps again or leaves the range, as in MercuryDPM)",
        {"drop", "freeze"});
  o.add("adhesion-force-max", adhesionForceMax_, "f_max of the linear adhesion: pair (3/2 pi gamma R_eff of each "
        "pair, the paper's text) or species (one constant per pair of species, that of two median-sized (D50) "
        "particles, also against walls, as MercuryDPM's reversible adhesion)", {"pair", "species"});
  o.add("impact-speed", impactSpeed_, "m/s", "impact speed at which the Hertz law's collision time (for "
        "--time-step-ratio) and stable time step are taken", Range::above(0.0));
  o.add("dashpot-velocity", dashpotVelocityName_, "velocity the dashpots (normal, sliding, rolling) see: half-step "
        "(v(t + dt/2), as MercuryDPM and LIGGGHTS; restitution first order in dt) or predicted (v(t + dt/2) + dt/2 "
        "a(t), second order; 24 B more per particle, 48 B with friction, and a smaller stable time step)",
        dashpotVelocityNames());
}

bool Simulation::configure(int argc, const char* const* argv) {
  options_ = std::make_unique<Options>(driverName_ + " options (SI units)");
  addKernelOptions(*options_);
  addOptions(*options_);
  if (!options_->parse(argc, argv)) return false;
  dashpots_ = dashpotVelocityOf(dashpotVelocityName_);
  random_.seed(std::uint64_t(seed_));
  pool_ = std::make_unique<ThreadPool>(threads_);
  return true;
}

int Simulation::run(int argc, const char* const* argv) {
  const auto started = std::chrono::steady_clock::now();
  // The last line on stderr (not with --quiet), once the run has opened its output: where its files are.
  auto whereFiles = [&](const char* how) {
    if (quiet_ || !output_) return;
    std::string files;
    for (const char* name : {"summary.json", "run.h5", "run.xdmf", "run.restart", "run.h5.part"}) {
      std::error_code ec;
      if (std::filesystem::exists(outputDirectory_ + "/" + name, ec)) files += (files.empty() ? "" : ", ") + std::string(name);
    }
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    std::cerr << driverName_ << ": " << how << " in " << seconds << " s; " << (files.empty() ? "no " : "")
              << (std::string(how) == "finished" ? "" : "partial ") << "files in " << outputDirectory_
              << (files.empty() ? "" : " (" + files + ")") << "\n";
  };
  try {
    if (!configure(argc, argv)) return 0;
    solve();
    whereFiles("finished");
    return 0;
  } catch (const OptionError& e) {
    std::cerr << driverName_ << ": error: " << e.what() << "\n";
    return 2;
  } catch (const RunStopped& e) {
    std::cerr << driverName_ << ": run stopped: " << e.what() << "\n";
    whereFiles("stopped");
    return 3;
  } catch (const std::exception& e) {
    std::cerr << driverName_ << ": run failed: " << e.what() << "\n";
    whereFiles("failed");
    return 1;
  }
}

void Simulation::setRadiiForTimeStep(double smallest, double median, double largest) {
  radiiForTimeStep_[0] = smallest;
  radiiForTimeStep_[1] = median;
  radiiForTimeStep_[2] = largest;
  radiiGiven_ = true;
}

void Simulation::rebuildNeighbours(const std::vector<std::uint32_t>* newToOld) {
  if (structureChanged_) particles_.shrinkToFit();  // particles were added: no growth slack kept
  box_.wrap(particles_);
  // every few rebuilds the particles are put in spatial order: a particle's partners then lie near
  // it in memory (the order is a function of the state only, so results stay thread-independent)
  std::vector<std::uint32_t> sorted;
  if (!newToOld && particles_.size() >= sortMinimumParticles && neighbours_.builds() % sortEveryBuilds == 0) {
    double rmax = 0.0;
    for (double r : particles_.radius) rmax = std::max(rmax, r);
    sorted = spatialOrder(2.0 * rmax);
    reorder(sorted);
    newToOld = &sorted;
  }
  double rmax = 0.0;
  for (double r : particles_.radius) rmax = std::max(rmax, r);
  const double range = cohesionRange(rmax);
  std::function<bool(std::uint32_t)> hasHistory;
  if (engine_->keepsHistory()) hasHistory = [this](std::uint32_t k) { return engine_->pairHasHistory(k); };
  neighbours_.build(particles_, box_, range, newToOld, pool_.get(), hasHistory);
  engine_->carryPairHistory(neighbours_, pool_.get());
  updateLargestRadius();
  dissipation_.resize(particles_.size());
  knownParticles_ = particles_.size();
  structureChanged_ = false;
}

void Simulation::checkPeriodicLengths() const {
  // the neighbour search needs two cells of 2 R_max + adhesion range + skin across a periodic box;
  // decided by the options alone, so refused before any output
  double rmax = radiiForTimeStep_[2];
  for (double r : particles_.radius) rmax = std::max(rmax, r);
  const double cutoff = 2.0 * rmax + cohesionRange(rmax) + neighbours_.skin();
  for (int a = 0; a < 3; ++a)
    if (box_.periodic(a) && !(box_.length(a) >= 2.0 * cutoff)) {
      std::ostringstream msg;
      msg << "option --skin-ratio: the periodic length along " << "xyz"[a] << " (" << box_.length(a)
          << " m, the driver's width) must be at least twice the neighbour cutoff 2 R_max + adhesion range + skin = "
          << cutoff << " m; allowed: a smaller --skin-ratio or surface energy, or a wider box";
      throw OptionError(msg.str());
    }
}

void Simulation::updateLargestRadius() {
  largestRadius_ = 0.0;
  for (double r : particles_.radius) largestRadius_ = std::max(largestRadius_, r);
}

void Simulation::resetForces(std::size_t i) { kick::resetForces(KickArrays(particles_, dissipation_), i, gravity_); }

void Simulation::sizePredictedVelocities() {
  if (dashpotVelocity() != DashpotVelocity::predicted) return;
  particles_.predictedVelocity.resize(particles_.size());
  if (engine_->producesTorques()) particles_.predictedAngularVelocity.resize(particles_.size());
}

void Simulation::initialForces() {
  // at t = 0 the velocities are full-step ones: the predicted dashpots see them as they are
  sizePredictedVelocities();
  if (!particles_.predictedVelocity.empty()) particles_.predictedVelocity = particles_.velocity;
  if (!particles_.predictedAngularVelocity.empty()) particles_.predictedAngularVelocity = particles_.angularVelocity;
  pool_->parallelFor(particles_.size(), 2048, [&](std::size_t first, std::size_t last, int) {
    for (std::size_t i = first; i < last; ++i) resetForces(i);
  });
  computeContactForces();
  addExternalForces();
  const bool torques = engine_->producesTorques();
  pool_->parallelFor(particles_.size(), 1024, [&](std::size_t first, std::size_t last, int) {
    for (std::size_t i = first; i < last; ++i) addCrossingShares(particles_, neighbours_, *pairScratch_, i, torques);
  });
}

void Simulation::computeContactForces() {
  ForceTally tally;  // this step's largest overlap
  engine_->addContactForces(particles_, neighbours_, species_, box_, walls_, timeStep_, largestRadius_, dissipation_,
                            tally, *pairScratch_, *pool_);
  if (tally.maxOverlapRatio > maxOverlapLimit_) {
    std::ostringstream msg;
    msg << "at t = " << time_ << " s (step " << steps_ << ") particle " << particles_.id[tally.maxOverlapI]
        << " overlaps "
        << (tally.maxOverlapAtWall ? "wall " + walls_[tally.maxOverlapJ]->name()
                                   : "particle " + std::to_string(particles_.id[tally.maxOverlapJ]))
        << " by " << tally.maxOverlapRatio << " of the smaller diameter, past --max-overlap-ratio "
        << maxOverlapLimit_
        << (steps_ == 0 ? " in the initial state (the driver placed them overlapping)"
                        : " (contacts too soft for this load, or the time step too large)");
    throw RunStopped(msg.str());
  }
  if (tally.maxOverlapRatio > maxOverlapRatio_) {
    maxOverlapRatio_ = tally.maxOverlapRatio;
    maxOverlapTime_ = time_;
    maxOverlapParticle_ = particles_.id[tally.maxOverlapI];
    maxOverlapPartner_ = tally.maxOverlapAtWall ? walls_[tally.maxOverlapJ]->name() + " " +
                                                      std::to_string(tally.maxOverlapJ)
                                                : "particle " + std::to_string(particles_.id[tally.maxOverlapJ]);
  }
  wallWork_ += tally.wallWork;
}

template <class Loop>
void Simulation::withExternalForces(Loop&& loop) {
  // the sweeps are compiled twice: a scene without external forces pays nothing for them
  if (externalForce_.empty()) loop(std::false_type{});
  else loop(std::true_type{});
}

void Simulation::addExternalForce(std::size_t i, const Vec3& f) {
  if (externalForce_.empty()) {  // the first external force of the run: the arrays exist from now on
    externalForce_.assign(particles_.size(), Vec3::Zero());
    externalWork_.assign(particles_.size(), 0.0);
  }
  particles_.force[i] += f;
  externalForce_[i] += f;
}

void Simulation::firstHalfKickAndDrift() {
  const double dt = timeStep_;
  sizePredictedVelocities();
  const bool predict = !particles_.predictedVelocity.empty();
  withExternalForces([&](auto external) {
    pool_->parallelFor(particles_.size(), 1024, [&](std::size_t first, std::size_t last, int) {
      const KickArrays a(particles_, dissipation_);
      if constexpr (!decltype(external)::value) {
        firstHalfSweep(a, first, last, dt, gravity_);  // resets the spent forces in the same sweep
      } else {
        for (std::size_t i = first; i < last; ++i) {
          const Vec3 v0 = particles_.velocity[i];
          kick::one(a, i, 0.5 * dt);
          externalWork_[i] += 0.25 * dt * externalForce_[i].dot(v0 + particles_.velocity[i]);
          externalForce_[i].setZero();
          if (predict) kick::predict(a, i, 0.5 * dt);
          kick::driftAndReset(a, i, dt, gravity_);
        }
      }
    });
  });
  time_ += dt;
  for (auto& w : walls_) w->moveTo(time_);
}

void Simulation::secondHalfKick() {
  withExternalForces([&](auto external) {
    const bool torques = engine_->producesTorques();
    pool_->parallelFor(particles_.size(), 1024, [&](std::size_t first, std::size_t last, int) {
      const KickArrays a(particles_, dissipation_);
      if constexpr (!decltype(external)::value) {
        secondHalfSweep(a, particles_, neighbours_, *pairScratch_, torques, first, last, timeStep_);
      } else {
        for (std::size_t i = first; i < last; ++i) {
          addCrossingShares(particles_, neighbours_, *pairScratch_, i, torques);  // the forces' last part
          const Vec3 v0 = particles_.velocity[i];
          kick::one(a, i, 0.5 * timeStep_);
          externalWork_[i] += 0.25 * timeStep_ * externalForce_[i].dot(v0 + particles_.velocity[i]);
        }
      }
    });
  });
}

void Simulation::step() {
  particlesAdded();  // those a hook added (a no-op when there are none)
  const std::size_t n = particles_.size();
  firstHalfKickAndDrift();
  std::atomic<bool> moved{structureChanged_};
  pool_->parallelFor(n, 4096, [&](std::size_t first, std::size_t last, int) {
    if (!moved.load(std::memory_order_relaxed) && neighbours_.needsRebuild(particles_, first, last)) moved = true;
  });
  if (moved) rebuildNeighbours();
  computeContactForces();
  addExternalForces();
  secondHalfKick();
  ++steps_;
  particleSteps_ += double(n);
  for (auto& boundary : deletionBoundaries_) {
    std::atomic<bool> any{false};  // a parallel scan first: particles are rarely past the plane
    pool_->parallelFor(particles_.size(), 4096, [&](std::size_t first, std::size_t last, int) {
      if (!any.load(std::memory_order_relaxed) && boundary->anyPast(particles_, first, last)) any = true;
    });
    if (any) removeParticles(boundary->collect(particles_));
  }
  for (auto& boundary : insertionBoundaries_)
    if (boundary->insert(particles_, box_, time_, random_) > 0) particlesAdded();
}

std::size_t Simulation::memoryBytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t total = particles_.memoryBytes() + neighbours_.memoryBytes() + bytes(dissipation_.total) + bytes(dissipation_.normal) +
                      bytes(dissipation_.rolling);
  total += bytes(pairScratch_->shares) + bytes(externalForce_) + bytes(externalWork_);
  if (engine_) total += engine_->memoryBytes();
  return total;
}

std::size_t Simulation::contactCount() const {
  std::size_t count = 0;
  count += engine_ ? engine_->wallContactCount() : 0;
  for (std::size_t i = 0; i < std::min(particles_.size(), neighbours_.listedSlots()); ++i)
    for (std::uint32_t k = neighbours_.start[i]; k < neighbours_.start[i + 1]; ++k) {
      const std::uint32_t j = neighbours_.partner[k];
      const double reach = particles_.radius[i] + particles_.radius[j];
      if ((particles_.position[i] - particles_.position[j] - box_.shift(neighbours_.image[k])).squaredNorm() <
          reach * reach)
        ++count;
    }
  return count;
}

EnergyBudget Simulation::energy() const {
  EnergyBudget e;
  const ParticleStore& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.translational += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    e.rotational += 0.5 * p.inertia(i) * p.angularVelocity[i].squaredNorm();
    e.gravitational -= p.mass[i] * gravity_.dot(p.position[i]);
  }
  e.elastic = engine_->storedEnergy(p, neighbours_, species_, box_, walls_, largestRadius_);
  e.dissipated = dissipation_.removed[0];
  e.dissipatedNormal = dissipation_.removed[1];
  e.dissipatedRolling = dissipation_.removed[2];
  for (std::size_t i = 0; i < dissipation_.total.size(); ++i) {
    e.dissipated += dissipation_.total[i];
    e.dissipatedNormal += dissipation_.normal[i];
    e.dissipatedRolling += dissipation_.rolling[i];
  }
  e.wallWork = wallWork_;
  e.removed = energyOfRemoved_;
  e.inserted = energyInserted_;
  e.externalWork = externalWorkOfRemoved_;
  for (double w : externalWork_) e.externalWork += w;
  return e;
}

void Simulation::checkFinite() const {
  const ParticleStore& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const char* what = !p.position[i].allFinite()          ? "position"
                       : !p.velocity[i].allFinite()        ? "velocity"
                       : !p.angularVelocity[i].allFinite() ? "angular velocity"
                                                           : nullptr;
    if (!what) continue;
    std::ostringstream msg;
    msg << "at t = " << time_ << " s (step " << steps_ << ") particle " << p.id[i] << " has a non-finite " << what
        << (steps_ == 0 ? " in the initial state (set by the driver)"
                        : " (the time step may be too large for the contact stiffness, see --time-step-ratio)");
    throw RunStopped(msg.str());
  }
}

void Simulation::solve() {
  setupInitialConditions();
  if (species_.size() == 0) throw std::runtime_error("the driver added no species");
  chooseContactLaw();
  resolveTimeStep();
  setAdhesionForceRule();
  neighbours_.configure(engine_->keepsHistory());
  neighbours_.setSkin(skinRatio_ * 2.0 * radiiForTimeStep_[0]);
  checkPeriodicLengths();
  if (checkOnly_) {
    if (!quiet_) std::cout << driverName_ << ": the options are valid\n";
    return;
  }
  if (energyInterval_ <= 0.0) energyInterval_ = timeMax_ / 200.0;
  if (!pool_) pool_ = std::make_unique<ThreadPool>(threads_);
  runLoop();
}

void Simulation::start() {
  prepareOutput();
  for (auto& w : walls_) w->moveTo(time_);
  rebuildNeighbours();
  initialForces();
  checkFinite();
  balanceAtStart_ = energy().balance();
  writeSnapshot();
  writeEnergySample();
  const double never = std::numeric_limits<double>::infinity();
  nextSnapshot_ = snapshotInterval_ > 0 ? snapshotInterval_ : never;
  nextEnergy_ = energyInterval_;
  nextRestart_ = restartInterval_ > 0 ? restartInterval_ : never;
}

void Simulation::runLoop() {
  wallStart_ = lastProgress_ = std::chrono::steady_clock::now();
  loopStartSteps_ = steps_;
  loopStartParticleSteps_ = particleSteps_;
  std::string stopReason;
  try {
    // a guard may stop the run in its first force computation too: the same path writes the
    // summary and the HDF5 status for a stop at any step
    if (restartFile_.empty()) start();
    else resume();
    while (time_ < timeMax_ - 0.5 * timeStep_ && continueSolve()) {
      actionsBeforeTimeStep();
      step();
      actionsAfterTimeStep();
      const double due = time_ + 0.5 * timeStep_;
      const bool snapshot = due >= nextSnapshot_, sample = due >= nextEnergy_, restart = due >= nextRestart_;
      if (snapshot || sample || restart || steps_ % 100 == 0) checkFinite();  // nothing non-finite is written
      if (snapshot) {
        writeSnapshot();
        nextSnapshot_ += snapshotInterval_;
      }
      if (sample) {
        writeEnergySample();
        nextEnergy_ += energyInterval_;
      }
      if (restart) {
        nextRestart_ += restartInterval_;
        checkpoint();
      }
      progress(false);
    }
    checkFinite();
  } catch (const RunStopped& e) {
    stopReason = e.what();
  }
  const double wallSeconds =
      wallSecondsBefore_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
  if (!stopReason.empty()) {
    finishOutput("stopped: " + stopReason);
    writeSummary(wallSeconds, stopReason);
    throw RunStopped(stopReason);
  }
  if (lastSnapshotTime_ != time_) writeSnapshot();
  writeEnergySample();
  progress(true);
  actionsAfterSolve();
  writeXdmf(outputDirectory_ + "/run.xdmf", "run.h5", xdmfSnapshots_, xdmfImages_);
  finishOutput("finished");
  writeSummary(wallSeconds, "");
}

}  // namespace dpm
