#include "Species/PairParameters.h"

#include <cmath>

namespace dpm {

namespace {
// 1 / sum of the compliances (a rigid body, E = inf, adds none)
double effective(double complianceA, double complianceB) {
  const double c = complianceA + complianceB;
  return c > 0.0 ? 1.0 / c : 0.0;
}
double compliance(double factor, double modulus) { return modulus > 0.0 ? factor / modulus : 0.0; }
}  // namespace

double hertzDampingFactorFor(double restitution) {
  // LIGGGHTS and EDEM: gamma_n = 2 sqrt(5/6) (-beta) sqrt(S_n m*), beta = ln e / sqrt(ln^2 e + pi^2)
  if (!(restitution > 0.0)) return 2.0 * std::sqrt(5.0 / 6.0);
  const double l = std::log(restitution);
  return 2.0 * std::sqrt(5.0 / 6.0) * (-l / std::sqrt(l * l + M_PI * M_PI));
}

PairParameters PairParameters::from(const SpeciesParameters& mixed, const SpeciesParameters& a,
                                    const SpeciesParameters& b) {
  PairParameters p;
  p.normalStiffness = mixed.normalStiffness;
  p.normalDamping = mixed.normalDamping;
  p.slidingStiffness = mixed.slidingStiffness;
  p.slidingDamping = mixed.slidingDamping;
  p.slidingFriction = mixed.slidingFriction;
  p.rollingStiffness = mixed.rollingStiffness;
  p.rollingDamping = mixed.rollingDamping;
  p.rollingFriction = mixed.rollingFriction;
  p.adhesionForcePerRadius = mixed.adhesionForcePerRadius();
  p.adhesionStiffness = mixed.adhesionStiffness;
  // 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b,  1/G* = (2 - nu_a)/G_a + (2 - nu_b)/G_b
  p.effectiveModulus = effective(compliance(1.0 - a.poissonRatio * a.poissonRatio, a.youngsModulus),
                                 compliance(1.0 - b.poissonRatio * b.poissonRatio, b.youngsModulus));
  p.effectiveShearModulus = effective(compliance(2.0 - a.poissonRatio, a.shearModulus()),
                                      compliance(2.0 - b.poissonRatio, b.shearModulus()));
  p.hertzDampingFactor = hertzDampingFactorFor(mixed.restitution);
  p.cohesionEnergyDensity = mixed.cohesionEnergyDensity;
  return p;
}

}  // namespace dpm
