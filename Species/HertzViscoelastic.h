#pragma once
// Normal slot, "hertz": Hertz's elastic force with the dashpot of LIGGGHTS and EDEM (Tsuji's
// form), f = 4/3 E* sqrt(R*) delta^1.5 + 2 sqrt(5/6) (-beta) sqrt(S_n m*) d(delta)/dt,
// S_n = 2 E* sqrt(R* delta), beta = ln e / sqrt(ln^2 e + pi^2). No tension cut-off, as for the
// linear law: so the restitution is the e put in (to about 1e-6; with a cut-off it would be higher),
// whatever the speed; hertzRestitution() integrates it (reported per pair).
#include <cmath>
#include <string>

#include "Species/ContactGeometry.h"
#include "Species/HertzCollision.h"
#include "Species/PairParameters.h"

namespace dpm {

struct HertzViscoelastic {
  static constexpr const char* name = "hertz";
  static constexpr bool needsMass = true;
  using History = NoHistory<0>;
  static double repulsiveForce(const PairParameters& p, const ContactGeometry& g, History&, double& damping) {
    if (!(g.overlap > 0.0)) return 0.0;
    const double a = std::sqrt(g.effectiveRadius * g.overlap);  // radius of the contact area
    const double stiffness = 2.0 * p.effectiveModulus * a;      // S_n, the tangent stiffness
    damping = p.hertzDampingFactor * std::sqrt(stiffness * g.effectiveMass) * g.overlapRate;
    return (2.0 / 3.0) * stiffness * g.overlap + damping;
  }
  static double elasticEnergy(const PairParameters& p, double overlap, double effectiveRadius, const History&) {
    return overlap > 0.0 ? (8.0 / 15.0) * p.effectiveModulus * std::sqrt(effectiveRadius) * std::pow(overlap, 2.5)
                         : 0.0;
  }
  // Why a species cannot be used with this model ("" if it can).
  static std::string refusal(const SpeciesParameters& s) {
    if (!(s.youngsModulus > 0.0)) return "option --youngs-modulus: --normal hertz needs Young's modulus > 0 Pa";
    if (!(s.poissonRatio > -1.0 && s.poissonRatio < 0.5)) return "option --poisson-ratio: allowed: -1 < nu < 0.5";
    if (!(s.restitution > 0.0 && s.restitution <= 1.0)) return "option --restitution: --normal hertz needs 0 < e <= 1";
    return "";
  }
  static OscillatorProperties collision(const SpeciesParameters& mixed, const PairParameters& p, double radiusI,
                                        double radiusJ, double speed, DashpotVelocity dashpots) {
    return hertzCollision(p, mixed.density, radiusI, radiusJ, speed, dashpots);
  }
};

}  // namespace dpm
