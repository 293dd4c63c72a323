// What a run writes: its output folder (claimed with a lock, earlier runs refused or replaced),
// run.h5 with its parameters, snapshots and energy series, run.xdmf, summary.json, and the
// progress line.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <variant>

#include "IO/AtomicFile.h"
#include "IO/Hdf5Writer.h"
#include "Kernel/Simulation.h"

namespace dpm {

void Simulation::prepareOutput() {
  const std::string live = outputDirectory_ + "/run.h5.part";
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool created = !fs::exists(outputDirectory_, ec);
  fs::create_directories(outputDirectory_, ec);
  if (ec) throw OptionError("option --out: cannot create folder '" + outputDirectory_ + "': " + ec.message());
  try {
    claimOutputDirectory();
    try {
      if (restartFile_.empty()) {
        output_ = std::make_unique<Hdf5Writer>(live);
      } else {  // go on from the run.h5 written with the restart file
        copyFileAtomically(outputDirectory_ + "/run.h5", live);
        output_ = std::make_unique<Hdf5Writer>(live, time_);
      }
    } catch (const std::exception& e) {
      throw OptionError("option --out: cannot write into '" + outputDirectory_ + "': " + e.what());
    }
  } catch (const OptionError&) {
    if (created) fs::remove_all(outputDirectory_, ec);  // a refused run leaves no folder of its own behind
    throw;
  }
  output_->setAttribute("/", "driver", driverName_);
  output_->setAttribute("/", "status", "running");
  const JsonObject values = options_ ? options_->values() : JsonObject();
  // the options with their types: numbers as double or 64-bit integer, switches as booleans, text as text
  for (const auto& member : values.scalars())
    std::visit([&](const auto& value) { output_->setAttribute("/parameters", member.first, value); },
               member.second);
}

void Simulation::claimOutputDirectory() {
  // One run owns a folder: a lock held for the life of the process (released by the kernel however
  // the process ends), taken before any file is opened for writing.
  namespace fs = std::filesystem;
  const std::string lockPath = outputDirectory_ + "/run.lock";
  outputLock_ = ::open(lockPath.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (outputLock_ < 0)
    throw OptionError("option --out: cannot write into '" + outputDirectory_ + "': " + std::strerror(errno));
  if (::flock(outputLock_, LOCK_EX | LOCK_NB) != 0) {
    ::close(outputLock_);
    outputLock_ = -1;
    throw OptionError("option --out: '" + outputDirectory_ +
                      "' is in use by another run (it holds run.lock); choose another folder or wait for it");
  }
  // An earlier run's files: replaced only when asked (--overwrite), kept when resuming it (--restart,
  // whose restart file must be that folder's own).
  std::vector<std::string> earlier;
  for (const char* name : runFiles)
    if (fs::exists(outputDirectory_ + "/" + name)) earlier.push_back(name);
  std::error_code ec;
  if (!restartFile_.empty()) {
    if (!fs::equivalent(fs::path(restartFile_).parent_path().empty() ? "." : fs::path(restartFile_).parent_path(),
                        outputDirectory_, ec))
      throw OptionError("option --restart: '" + restartFile_ + "' is not in --out '" + outputDirectory_ +
                        "'; a run resumes in its own folder (give --out the restart file's folder)");
    fs::remove(outputDirectory_ + "/summary.json", ec);  // the run is unfinished again until it ends
    return;
  }
  if (earlier.empty()) return;
  if (!overwrite_) {
    std::string list;
    for (const auto& name : earlier) list += (list.empty() ? "" : ", ") + name;
    throw OptionError("option --out: '" + outputDirectory_ + "' holds an earlier run (" + list +
                      "); give --overwrite to replace it, or --restart " + outputDirectory_ +
                      "/run.restart to resume it, or another folder");
  }
  for (const auto& name : earlier) fs::remove(outputDirectory_ + "/" + name, ec);
}

void Simulation::writeSnapshot() {
  output_->writeSnapshot(time_, particles_);
  lastSnapshotTime_ = time_;
  char group[32];
  std::snprintf(group, sizeof group, "/snapshots/%06zu", output_->snapshotCount() - 1);
  xdmfSnapshots_.push_back({group, time_, particles_.size()});
  writeXdmf(outputDirectory_ + "/run.xdmf", "run.h5", xdmfSnapshots_, xdmfImages_);
}

void Simulation::writeEnergySample() {
  const EnergyBudget e = energy();
  output_->appendSeries("energy",
                        {"time", "translational", "rotational", "gravitational", "elastic", "dissipated", "wall_work",
                         "removed", "balance", "dissipated_normal", "dissipated_sliding", "dissipated_rolling",
                         "inserted", "external_work"},
                        {time_, e.translational, e.rotational, e.gravitational, e.elastic, e.dissipated, e.wallWork,
                         e.removed, e.balance(), e.dissipatedNormal, e.dissipatedSliding(), e.dissipatedRolling,
                         e.inserted, e.externalWork});
}

void Simulation::progress(bool force) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - lastProgress_ < std::chrono::seconds(5)) return;
  lastProgress_ = now;
  const double elapsed = std::chrono::duration<double>(now - wallStart_).count();
  const double rate = elapsed > 0 ? double(steps_ - loopStartSteps_) / elapsed : 0.0;
  const double particleRate = elapsed > 0 ? (particleSteps_ - loopStartParticleSteps_) / elapsed : 0.0;
  // the driver's expected end (all its phases), never before now; the steps left at the rate of the
  // particles there are now (a bed that loses particles to the deletion plane speeds up, one that
  // gains them slows down)
  const double end = std::max(time_, std::min(expectedEndTime(), timeMax_));
  const double stepsLeft = (end - time_) / timeStep_;
  const double stepRateNow = particles_.empty() ? rate : particleRate / double(particles_.size());
  const double left = stepRateNow > 0 ? stepsLeft / stepRateNow : 0.0;
  std::cerr << driverName_ << " [" << phase() << "] t = " << std::setprecision(4) << time_ << " s of " << end
            << " s, " << particles_.size() << " particles, " << std::setprecision(3) << rate << " steps/s ("
            << particleRate << " particle-steps/s), about " << left << " s left\n";
}

void Simulation::writeSummary(double wallSeconds, const std::string& stopReason) {
  JsonObject j;
  j.set("driver", driverName_);
  j.set("finished", stopReason.empty());
  if (!stopReason.empty()) j.set("stop_reason", stopReason);
  j.set("parameters", options_ ? options_->values() : JsonObject());
  j.set("particles", particles_.size());
  j.set("steps", steps_);
  j.set("time_step", timeStep_);
  j.set("simulated_time", time_);
  j.set("wall_seconds", wallSeconds);
  j.set("particle_steps_per_second", wallSeconds > 0 ? particleSteps_ / wallSeconds : 0.0);
  j.set("threads", threads_);
  j.set("max_overlap_ratio", maxOverlapRatio_);
  j.set("max_overlap_time", maxOverlapTime_);
  j.set("max_overlap_particle", maxOverlapParticle_);
  j.set("max_overlap_partner", maxOverlapPartner_);
  j.set("neighbour_list_builds", neighbours_.builds());
  j.set("neighbour_pairs", neighbours_.pairs());
  j.set("neighbour_pairs_crossing_blocks", neighbours_.crossingPairs());
  reportPairs(j);
  const EnergyBudget e = energy();
  JsonObject energyJson;
  energyJson.set("translational", e.translational).set("rotational", e.rotational);
  energyJson.set("gravitational", e.gravitational).set("elastic", e.elastic);
  energyJson.set("dissipated", e.dissipated).set("wall_work", e.wallWork).set("removed", e.removed);
  energyJson.set("dissipated_normal", e.dissipatedNormal).set("dissipated_sliding", e.dissipatedSliding());
  energyJson.set("dissipated_rolling", e.dissipatedRolling).set("inserted", e.inserted);
  energyJson.set("external_work", e.externalWork);
  j.set("energy", energyJson);
  // residual of the budget (walls' work - dissipated - change of kinetic, potential and elastic
  // energy - what deleted particles carried off + what inserted ones brought) over the energy put
  // in (the dissipated energy when no wall did work and nothing was inserted)
  const double put = std::max(e.wallWork + std::abs(e.inserted) + std::abs(e.externalWork), e.dissipated);
  j.set("energy_balance_error", put > 0.0 ? (e.balance() - balanceAtStart_) / put : 0.0);
  j.merge(summary_);
  writeFileAtomically(outputDirectory_ + "/summary.json", j.str() + "\n");
}

void Simulation::finishOutput(const std::string& status) {
  output_->setAttribute("/", "status", status);
  output_->close();
  std::error_code ec;
  std::filesystem::rename(outputDirectory_ + "/run.h5.part", outputDirectory_ + "/run.h5", ec);
  if (ec) throw std::runtime_error("cannot rename run.h5.part in '" + outputDirectory_ + "': " + ec.message());
}

}  // namespace dpm
