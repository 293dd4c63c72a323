#pragma once
// The models of a slot a scene does not use (no friction, no rolling resistance, no cohesion):
// no history, no code, no search range.
#include "Species/ContactGeometry.h"
#include "Species/PairParameters.h"

namespace dpm {

struct NoSliding {
  static constexpr const char* name = "none";
  static constexpr const char* requiresNormal = nullptr;
  static constexpr bool present = false, needsMass = false;
  using History = NoHistory<1>;
  static double energy(const PairParameters&, const History&) { return 0.0; }
};

struct NoRolling {
  static constexpr const char* name = "none";
  static constexpr const char* requiresNormal = nullptr;
  static constexpr bool present = false, needsMass = false;
  using History = NoHistory<2>;
  static double energy(const PairParameters&, const History&) { return 0.0; }
};

struct NoCohesion {
  static constexpr const char* name = "none";
  static constexpr const char* requiresNormal = nullptr;
  static constexpr bool present = false, hasRange = false;
  using History = NoHistory<3>;
  static double range(const PairParameters&, double) { return 0.0; }
};

}  // namespace dpm
