// The contact law of a run: its choice from the options and the species, and what follows from
// it (the time step, the collision figures of the summary, the cohesion range of the search).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "Kernel/Simulation.h"

namespace dpm {

void Simulation::chooseContactLaw() {
  ContactLawChoice choice = lawChoice_;
  choice.usesSliding = species_.usesSliding();
  choice.usesRolling = species_.usesRolling();
  choice.usesCohesion = species_.usesAdhesion();
  choice.adhesionForcePerSpecies = adhesionForceMax_ == "species";
  choice.rangeSprings = adhesionRangeSprings_ == "freeze" ? AdhesionRangeSprings::freeze : AdhesionRangeSprings::drop;
  try {
    engine_ = makeForceEngine(choice, walls_.size(), dashpotVelocity());
  } catch (const std::invalid_argument& e) {
    throw OptionError(e.what());
  }
  checkMaterials();
  summary_.set("contact_law", engine_->describe());
  summary_.set("adhesion_range_springs", adhesionRangeSprings_);
  summary_.set("adhesion_force_max", adhesionForceMax_);
}

void Simulation::setAdhesionForceRule() {
  // the R_eff of two particles of the median radius (D50/4 of the size distribution)
  if (adhesionForceMax_ == "species") species_.setAdhesionReferenceRadius(0.5 * radiiForTimeStep_[1]);
}

void Simulation::checkMaterials() const {
  for (std::size_t a = 0; a < species_.size(); ++a) {
    const std::string why = engine_->materialRefusal(species_[a]);
    if (!why.empty()) throw OptionError(why + " (species " + std::to_string(a) + ")");
  }
}

double Simulation::cohesionRange(double largestRadius) const {
  return engine_->largestRange(species_, largestRadius);
}

void Simulation::resolveTimeStep() {
  if (!radiiGiven_ && !particles_.empty()) {
    std::vector<double> r = particles_.radius;
    std::sort(r.begin(), r.end());
    radiiForTimeStep_[0] = r.front();
    radiiForTimeStep_[1] = r[r.size() / 2];
    radiiForTimeStep_[2] = r.back();
  }
  const double rmin = radiiForTimeStep_[0], rmax = radiiForTimeStep_[2];
  if (!(rmin > 0.0)) throw OptionError("option --time-step: the scene starts without particles, so set it");
  double shortest = std::numeric_limits<double>::infinity(), stable = shortest;
  for (std::size_t a = 0; a < species_.size(); ++a)
    for (std::size_t b = 0; b < species_.size(); ++b) {
      const SpeciesParameters& s = species_.mixed(a, b);
      const PairParameters& pair = species_.pair(a, b);
      for (double rj : {rmin, 0.0}) {
        const OscillatorProperties o = engine_->collision(s, pair, rmin, rj, impactSpeed_);
        shortest = std::min(shortest, o.overdamped ? o.undampedHalfPeriod : o.collisionTime);
      }
      for (double rj : {rmin, rmax, 0.0})
        stable = std::min(stable, engine_->collision(s, pair, rmin, rj, impactSpeed_).stableTimeStep);
    }
  const bool direct = timeStepOption_ > 0.0;
  timeStep_ = direct ? timeStepOption_ : timeStepRatio_ * shortest;
  // a step that is 0, subnormal, infinite or NaN (extreme stiffness, radius, density or collision
  // time) would loop at t = 0 or end after no step at all
  if (!(std::isfinite(timeStep_) && timeStep_ >= std::numeric_limits<double>::min() && std::isfinite(stable))) {
    std::ostringstream msg;
    msg << "option " << (direct ? "--time-step" : "--time-step-ratio") << ": the time step comes out as "
        << timeStep_ << " s (shortest collision time " << shortest << " s, stability limit " << stable
        << " s); the species' stiffness, density or collision time, or the particle radii, are out of any "
           "usable range";
    throw OptionError(msg.str());
  }
  if (timeMax_ / timeStep_ > 1e12) {
    std::ostringstream msg;
    msg << "option --time-max: " << timeMax_ << " s takes " << timeMax_ / timeStep_ << " steps of " << timeStep_
        << " s; allowed: at most 1e12 steps";
    throw OptionError(msg.str());
  }
  summary_.set("collision_time_shortest", shortest);
  summary_.set("time_step_stability_limit", stable);
  if (!(timeStep_ <= stable) && !force_) {
    const bool predicted = dashpotVelocity() == DashpotVelocity::predicted;
    std::ostringstream msg;
    msg << "option " << (direct ? "--time-step" : "--time-step-ratio") << ": the time step " << timeStep_
        << " s exceeds the stability limit " << stable << " s of the smallest particles (ratio "
        << stable / shortest << " of the shortest collision time " << shortest << " s"
        << (predicted ? ", with --dashpot-velocity predicted" : "")
        << "); choose a smaller step, or --force to run anyway";
    throw OptionError(msg.str());
  }
}

void Simulation::reportPairs(JsonObject& j) const {
  // species 0 with itself, and against the first wall (of its own material, if it has one)
  const std::size_t w = walls_.empty() ? 0 : walls_.front()->species;
  const char* names[3] = {"smallest", "median", "largest"};
  for (int k = 0; k < 3; ++k) {
    const double r = radiiForTimeStep_[k];
    const OscillatorProperties pair = engine_->collision(species_[0], species_.pair(0, 0), r, r, impactSpeed_),
                               wall = engine_->collision(species_.mixed(0, w), species_.pair(0, w), r, 0.0,
                                                         impactSpeed_);
    j.set(std::string("collision_time_") + names[k], pair.collisionTime);
    j.set(std::string("restitution_") + names[k], pair.restitution);
    j.set(std::string("collision_time_wall_") + names[k], wall.collisionTime);
    j.set(std::string("restitution_wall_") + names[k], wall.restitution);
    j.set(std::string("radius_") + names[k], r);
  }
}

}  // namespace dpm
