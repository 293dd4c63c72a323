// The particles' slots: taking in particles added during the run, removing particles, and the
// spatial (Morton) order the Kernel puts them in every few neighbour-list builds.
#include <algorithm>
#include <limits>
#include <stdexcept>

#include "Kernel/Simulation.h"

namespace dpm {

void Simulation::reorder(const std::vector<std::uint32_t>& newToOld) {
  std::vector<std::uint32_t> oldToNew(particles_.size(), std::numeric_limits<std::uint32_t>::max());
  for (std::size_t k = 0; k < newToOld.size(); ++k) oldToNew[newToOld[k]] = std::uint32_t(k);
  dissipation_.resize(particles_.size());  // particles added since the last rebuild have none yet
  dissipation_.keep(newToOld);
  if (!externalForce_.empty()) {  // the external forces of this step and the work they did so far
    externalForce_.resize(particles_.size(), Vec3::Zero());
    externalWork_.resize(particles_.size(), 0.0);
    keepSlots(externalForce_, newToOld, Vec3(Vec3::Zero()));
    externalWorkOfRemoved_ = keepSlots(externalWork_, newToOld, externalWorkOfRemoved_);
  }
  particles_.permute(newToOld);
  engine_->remapWallContacts(oldToNew);
}

namespace {
// The bits of x spread to every third bit (x < 2^21).
std::uint64_t spreadBits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}
}  // namespace

std::vector<std::uint32_t> Simulation::spatialOrder(double cellSize) const {
  // particles sorted by the Morton (Z-order) code of their cell: neighbours lie near in memory, and
  // a run of slots (a block of the force pass) is a compact region with few pairs leaving it
  const ParticleStore& p = particles_;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  for (const Vec3& x : p.position) lo = lo.cwiseMin(x);
  std::vector<std::uint64_t> key(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::uint64_t code = 0;
    for (int a = 0; a < 3; ++a)
      code |= spreadBits(std::uint64_t(std::min(2097151.0, (p.position[i][a] - lo[a]) / cellSize))) << a;
    key[i] = code;
  }
  std::vector<std::uint32_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = std::uint32_t(i);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return order;
}

void Simulation::particlesAdded() {
  const ParticleStore& p = particles_;
  if (p.size() == knownParticles_) return;
  if (p.size() < knownParticles_)
    throw std::logic_error("particles were taken out of the store directly: use removeParticles()");
  for (std::size_t i = knownParticles_; i < p.size(); ++i) {
    resetForces(i);
    energyInserted_ += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() +
                       0.5 * p.inertia(i) * p.angularVelocity[i].squaredNorm() - p.mass[i] * gravity_.dot(p.position[i]);
  }
  dissipation_.resize(p.size());
  if (!externalForce_.empty()) {
    externalForce_.resize(p.size(), Vec3::Zero());
    externalWork_.resize(p.size(), 0.0);
  }
  knownParticles_ = p.size();
  structureChanged_ = true;
}

void Simulation::removeParticles(const std::vector<std::uint32_t>& slots) {
  if (slots.empty()) return;
  const double before = energy().mechanical();
  const std::size_t n = particles_.size();
  std::vector<bool> gone(n, false);
  for (std::uint32_t s : slots) gone[s] = true;
  std::vector<std::uint32_t> newToOld;
  for (std::uint32_t i = 0; i < n; ++i)
    if (!gone[i]) newToOld.push_back(i);
  reorder(newToOld);
  rebuildNeighbours(&newToOld);
  energyOfRemoved_ += before - energy().mechanical();
}

}  // namespace dpm
