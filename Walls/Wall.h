#pragma once
// A wall finds the particles that touch it (geometry only); the Kernel applies the composed
// contact law to what it finds, so walls use the same laws as particle pairs. One virtual call
// per wall per time step, none per contact.
#include <cstdint>
#include <string>
#include <vector>

#include "Kernel/ParticleStore.h"

namespace dpm {

struct WallContactCandidate {
  std::uint32_t particle;
  Vec3 normal;         // unit, from the wall to the particle centre
  double overlap;      // R_i - distance from the wall surface
  Vec3 wallVelocity;   // velocity of the wall's surface at the contact point
  Vec3 wallSpin;       // angular velocity of the wall
};

class Wall {
 public:
  virtual ~Wall() = default;
  // Appends, in ascending slot order, every particle whose overlap exceeds -range.
  virtual void findContacts(const ParticleStore& p, double range, std::vector<WallContactCandidate>& out) const = 0;
  // Moves the wall to time t (prescribed motion); the default wall does not move.
  virtual void moveTo(double /*t*/) {}
  virtual std::string name() const = 0;
  std::uint32_t species = 0;
};

}  // namespace dpm
