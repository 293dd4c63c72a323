#pragma once
// Deletes particles whose centres have passed a plane, and keeps account of what it removed.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "Kernel/ParticleStore.h"
#include "Kernel/RestartFile.h"
#include "Kernel/Vec3.h"

namespace dpm {

class DeletionBoundary {
 public:
  // Particles with normal . (x - point) > 0 are past the plane. Throws std::invalid_argument for a
  // zero or non-finite normal.
  DeletionBoundary(const Vec3& normal, const Vec3& point);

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
