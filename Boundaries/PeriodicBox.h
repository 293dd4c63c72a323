#pragma once
// Periodic boundaries in any of the three axes. A pair across a boundary is stored with an image
// code; the partner is seen at x_j + shift(code).
#include <array>
#include <cmath>
#include <cstdint>

#include "Base/ParticleStore.h"

namespace dpm {

class PeriodicBox {
 public:
  PeriodicBox() { updateShifts(); }
  void setPeriodic(int axis, double lo, double hi) {
    periodic_[axis] = true;
    lo_[axis] = lo;
    hi_[axis] = hi;
    updateShifts();
  }
  bool periodic(int axis) const { return periodic_[axis]; }
  bool anyPeriodic() const { return periodic_[0] || periodic_[1] || periodic_[2]; }
  double lo(int axis) const { return lo_[axis]; }
  double hi(int axis) const { return hi_[axis]; }
  double length(int axis) const { return hi_[axis] - lo_[axis]; }

  // Image code of offsets s in {-1, 0, 1}^3.
  static std::uint8_t code(int sx, int sy, int sz) { return std::uint8_t((sx + 1) + 3 * (sy + 1) + 9 * (sz + 1)); }
  static constexpr std::uint8_t noShift = 13;
  const Vec3& shift(std::uint8_t c) const { return shift_[c]; }

  // Moves every particle back into [lo, hi) along the periodic axes.
  void wrap(ParticleStore& p) const {
    for (int a = 0; a < 3; ++a) {
      if (!periodic_[a]) continue;
      const double L = length(a);
      for (auto& x : p.position) {
        if (x[a] >= lo_[a] && x[a] < hi_[a]) continue;
        x[a] -= L * std::floor((x[a] - lo_[a]) / L);
        if (x[a] >= hi_[a]) x[a] = lo_[a];  // rounding at the upper edge
      }
    }
  }

 private:
  void updateShifts() {
    for (int sz = -1; sz <= 1; ++sz)
      for (int sy = -1; sy <= 1; ++sy)
        for (int sx = -1; sx <= 1; ++sx)
          shift_[code(sx, sy, sz)] = Vec3(sx * (periodic_[0] ? length(0) : 0.0), sy * (periodic_[1] ? length(1) : 0.0),
                                          sz * (periodic_[2] ? length(2) : 0.0));
  }
  std::array<bool, 3> periodic_{{false, false, false}};
  std::array<double, 3> lo_{{0, 0, 0}}, hi_{{0, 0, 0}};
  std::array<Vec3, 27> shift_{};
};

}  // namespace dpm
