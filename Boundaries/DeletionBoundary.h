#pragma once
// Deletes particles whose centres have passed a plane, and keeps account of what it removed.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "Base/ParticleStore.h"
#include "IO/RestartFile.h"
#include "Base/Vec3.h"

namespace dpm {

class DeletionBoundary {
 public:
  // Particles with normal . (x - point) > 0 are past the plane. Throws std::invalid_argument for a
  // zero or non-finite normal.
  DeletionBoundary(const Vec3& normal, const Vec3& point);

  bool past(const ParticleStore& p, std::size_t i) const { return normal_.dot(p.position[i] - point_) > 0.0; }
  // True when a particle of slots [first, last) is past the plane (the Kernel scans in parallel).
  bool anyPast(const ParticleStore& p, std::size_t first, std::size_t last) const {
    for (std::size_t i = first; i < last; ++i)
      if (past(p, i)) return true;
    return false;
  }
  // Slots (ascending) of the particles past the plane; records their masses and diameters. The
  // caller removes these slots (Simulation::removeParticles).
  std::vector<std::uint32_t> collect(const ParticleStore& p);

  // Totals over all calls to collect().
  std::size_t count() const { return diameters_.size(); }
  double mass() const { return mass_; }
  const std::vector<double>& diameters() const { return diameters_; }
  const std::vector<double>& masses() const { return masses_; }

  const Vec3& normal() const { return normal_; }
  const Vec3& point() const { return point_; }

 private:
  Vec3 normal_, point_;
 public:
  void writeState(RestartWriter& w) const {
    w.put(mass_);
    w.put(diameters_);
    w.put(masses_);
  }
  void readState(RestartReader& r) {
    mass_ = r.getDouble();
    r.get(diameters_);
    r.get(masses_);
  }

 private:
  double mass_ = 0.0;
  std::vector<double> diameters_, masses_;
};

}  // namespace dpm
