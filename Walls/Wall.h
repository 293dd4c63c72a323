#pragma once
// A wall finds the particles that touch it (geometry only); the Kernel applies the composed
// contact law to what it finds, so walls use the same laws as particle pairs. One virtual call
// per wall per time step, none per contact.
//
// Every wall can follow a prescribed translation, a function of time (setMotion, or the
// piecewise-constant setTranslation); moveTo(t), called by the Kernel every step, updates the
// wall's displacement (from where it was built) and velocity. Walls that also spin (the roller)
// add their rotation to the surface velocity they report.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "Base/ParticleStore.h"

namespace dpm {

struct WallContactCandidate {
  std::uint32_t particle;
  Vec3 normal;         // unit, from the wall to the particle centre
  double overlap;      // R_i - distance from the wall surface
  Vec3 wallVelocity;   // velocity of the wall's surface at the contact point (translation + rotation)
  Vec3 wallSpin;       // angular velocity of the wall
};

class Wall {
 public:
  virtual ~Wall() = default;
  // Appends, in ascending slot order, every particle whose overlap exceeds -range.
  // Appends, in ascending slot order, the particles of slots [first, last) whose overlap exceeds
  // -range (the Kernel searches chunks of slots in parallel and joins them in order).
  virtual void findContacts(const ParticleStore& p, double range, std::size_t first, std::size_t last,
                            std::vector<WallContactCandidate>& out) const = 0;
  void findContacts(const ParticleStore& p, double range, std::vector<WallContactCandidate>& out) const {
    findContacts(p, range, 0, p.size(), out);
  }
  virtual std::string name() const = 0;

  // General prescribed translation: displacement(t) from the built position and its velocity(t).
  // The wall takes the new motion's state at the time of its last moveTo (0 before the run).
  void setMotion(std::function<Vec3(double)> displacement, std::function<Vec3(double)> velocity) {
    if (!displacement || !velocity) throw std::invalid_argument("Wall::setMotion: both functions are needed");
    displacementAt_ = std::move(displacement);
    velocityAt_ = std::move(velocity);
    moveTo(time_);
  }
  // At rest before startTime, at `velocity` until stopTime, then at rest again. The displacement
  // is continuous and starts from the wall's current displacement (so motions can be chained).
  void setTranslation(const Vec3& velocity, double startTime,
                      double stopTime = std::numeric_limits<double>::infinity()) {
    if (!(stopTime >= startTime)) throw std::invalid_argument("Wall::setTranslation: stopTime < startTime");
    const Vec3 start = displacement_;
    setMotion([=](double t) -> Vec3 { return start + velocity * (std::clamp(t, startTime, stopTime) - startTime); },
              [=](double t) -> Vec3 { return t >= startTime && t < stopTime ? velocity : Vec3::Zero(); });
  }
  // Moves the wall to time t along its prescribed motion; without one it stays put.
  void moveTo(double t) {
    time_ = t;
    if (!displacementAt_) return;
    displacement_ = displacementAt_(t);
    velocity_ = velocityAt_(t);
  }
  const Vec3& displacement() const { return displacement_; }
  const Vec3& velocity() const { return velocity_; }

  std::uint32_t species = 0;

 protected:
  Vec3 displacement_ = Vec3::Zero();  // from the position the wall was built at
  Vec3 velocity_ = Vec3::Zero();      // of the translation

 private:
  std::function<Vec3(double)> displacementAt_, velocityAt_;
  double time_ = 0.0;  // of the last moveTo
};

}  // namespace dpm
