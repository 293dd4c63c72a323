// Restart files of the Kernel: everything a run needs to go on exactly as if it had never
// stopped (particles, contact history, neighbour list, walls' contacts, boundaries, counters,
// random generator, the driver's state), written with run.h5 at the same point.
#include <chrono>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "IO/AtomicFile.h"
#include "IO/Hdf5Writer.h"
#include "IO/ParticleStoreRestart.h"
#include "IO/RestartFile.h"
#include "Kernel/Simulation.h"

namespace dpm {

namespace {
// Options that may change between a run and its resumption: they do not change the physics.
const std::set<std::string> resumableOptions = {"out",      "threads",          "quiet",           "restart",
                                                "restart-interval", "time-max",  "force",           "config",
                                                "snapshot-interval", "energy-interval", "max-overlap-ratio", "overwrite", "check"};
}  // namespace

void Simulation::checkpoint() {
  // run.h5 first: if the run is killed between the two, the older restart file is still valid and
  // the resumed run drops what run.h5 holds beyond it
  output_->flush();
  copyFileAtomically(outputDirectory_ + "/run.h5.part", outputDirectory_ + "/run.h5");
  writeRestart(outputDirectory_ + "/run.restart");
}

void Simulation::writeRestart(const std::string& path) const {
  RestartWriter w;
  const auto entries = options_->values().entries();
  w.put(std::uint64_t(entries.size()));
  for (const auto& [key, text] : entries) {
    w.put(key);
    w.put(text);
  }
  const double wallSeconds =
      wallSecondsBefore_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
  for (double v : {time_, particleSteps_, timeStep_, maxOverlapRatio_, maxOverlapTime_, wallWork_, balanceAtStart_,
                   dissipation_.removed[0], dissipation_.removed[1], dissipation_.removed[2], energyOfRemoved_, energyInserted_, externalWorkOfRemoved_, nextSnapshot_, nextEnergy_, nextRestart_,
                   lastSnapshotTime_, wallSeconds})
    w.put(v);
  w.put(std::uint64_t(steps_));
  w.put(std::uint64_t(maxOverlapParticle_));
  w.put(maxOverlapPartner_);
  w.put(std::uint64_t(structureChanged_));
  std::ostringstream rng;
  rng << random_;
  w.put(rng.str());
  writeParticles(w, particles_);
  w.put(dissipation_.total);
  w.put(dissipation_.normal);
  w.put(dissipation_.rolling);
  w.put(externalForce_);
  w.put(externalWork_);
  neighbours_.writeState(w);
  engine_->writeState(w);
  w.put(std::uint64_t(deletionBoundaries_.size()));
  for (const auto& b : deletionBoundaries_) b->writeState(w);
  w.put(std::uint64_t(insertionBoundaries_.size()));
  for (const auto& b : insertionBoundaries_) b->writeState(w);
  w.put(std::uint64_t(xdmfSnapshots_.size()));
  for (const XdmfSnapshot& s : xdmfSnapshots_) {
    w.put(s.group);
    w.put(s.time);
    w.put(std::uint64_t(s.particles));
  }
  writeState(w);
  w.save(path, driverName_);
}

void Simulation::readRestart(RestartReader& r) {
  // the physical options must be those of the run that wrote the file
  std::map<std::string, std::string> now;
  for (const auto& [key, text] : options_->values().entries()) now[key] = text;
  for (std::uint64_t k = 0, n = r.getUint(); k < n; ++k) {
    const std::string key = r.getString(), text = r.getString();
    if (resumableOptions.count(key)) continue;
    const auto it = now.find(key);
    if (it == now.end() || it->second != text)
      throw OptionError("option --restart: '" + r.path() + "' was written with --" + key + " " + text +
                        (it == now.end() ? std::string(", an option this driver does not have")
                                         : ", this run has " + it->second));
  }
  double* scalars[] = {&time_, &particleSteps_, &timeStep_, &maxOverlapRatio_, &maxOverlapTime_, &wallWork_, &balanceAtStart_,
                       &dissipation_.removed[0], &dissipation_.removed[1], &dissipation_.removed[2],
                       &energyOfRemoved_, &energyInserted_, &externalWorkOfRemoved_, &nextSnapshot_, &nextEnergy_, &nextRestart_,
                       &lastSnapshotTime_, &wallSecondsBefore_};
  const double timeStep = timeStep_;
  for (double* v : scalars) *v = r.getDouble();
  if (timeStep_ != timeStep)
    throw OptionError("option --restart: '" + r.path() + "' was written with another time step");
  if (restartInterval_ > 0.0 && !(nextRestart_ < std::numeric_limits<double>::infinity()))
    nextRestart_ = time_ + restartInterval_;
  steps_ = r.getUint();
  maxOverlapParticle_ = r.getUint();
  maxOverlapPartner_ = r.getString();
  structureChanged_ = r.getUint() != 0;
  std::istringstream rng(r.getString());
  rng >> random_;
  readParticles(r, particles_);
  knownParticles_ = particles_.size();
  r.get(dissipation_.total);
  r.get(dissipation_.normal);
  r.get(dissipation_.rolling);
  r.get(externalForce_);
  r.get(externalWork_);
  neighbours_.readState(r);
  engine_->readState(r);
  if (r.getUint() != deletionBoundaries_.size())
    throw std::runtime_error("restart file '" + r.path() + "': the scene has another number of boundaries");
  for (auto& b : deletionBoundaries_) b->readState(r);
  if (r.getUint() != insertionBoundaries_.size())
    throw std::runtime_error("restart file '" + r.path() + "': the scene has another number of insertion boundaries");
  for (auto& b : insertionBoundaries_) b->readState(r);
  xdmfSnapshots_.resize(r.getUint());
  for (XdmfSnapshot& s : xdmfSnapshots_) {
    s.group = r.getString();
    s.time = r.getDouble();
    s.particles = r.getUint();
  }
  readState(r);
  if (!r.atEnd()) throw std::runtime_error("restart file '" + r.path() + "': unexpected data at the end");
}

void Simulation::resume() {
  std::unique_ptr<RestartReader> reader;
  try {
    reader = std::make_unique<RestartReader>(restartFile_, driverName_);
  } catch (const std::exception& e) {
    throw OptionError(std::string("option --restart: ") + e.what());
  }
  readRestart(*reader);
  updateLargestRadius();  // as the last rebuild left it (the wall search range with adhesion)
  prepareOutput();
  for (auto& w : walls_) w->moveTo(time_);
}

}  // namespace dpm
