#pragma once
// The paper's powder as options (Tables 1 and 2): the material, the sliding and rolling friction,
// the Bond number (or the surface energy) and the size distribution. The spreading drivers and the
// calibration drivers (Drivers/Calibration/) take the same options with the same defaults.
#include <string>

#include "Base/PhysicalConstants.h"
#include "Boundaries/ParticleSizeDistribution.h"
#include "Kernel/Options.h"
#include "Species/AdhesionRangeSprings.h"
#include "Species/SpeciesParameters.h"

namespace dpm {

struct PowderParameters {
  // The drivers of this powder keep a pair's sliding and rolling springs frozen in the adhesion
  // range without overlap, as MercuryDPM, which produced the paper's results, does (the default of
  // their --adhesion-range-springs; the Kernel's is drop).
  static constexpr AdhesionRangeSprings adhesionRangeSprings = AdhesionRangeSprings::freeze;

  // material (Table 1) and the study's factors (Table 2)
  double density = 4430.0, kn = 2.2, etaN = 3.3e-6, adhesionStiffnessRatio = 0.5;
  // --normal hertz: the material instead of k_n and eta_n (the run's normal model is set by the driver)
  std::string normalModel = "linear";
  double youngsModulus = 0.0, poissonRatio = 0.34, restitution = 0.0;
  double muS = 0.5, muR = 0.1, bondNumber = 0.0, surfaceEnergy = 0.0;
  double d10 = 24e-6, d50 = 37e-6, d90 = 56e-6, dMin = 12e-6, dMax = 79e-6;

  // --density ... --mu-r (the material and its friction)
  void addMaterialOptions(Options& o);
  // --bond-number, --surface-energy, --d10 ... --d-max
  void addCohesionAndSizeOptions(Options& o);
  void addOptions(Options& o) {
    addMaterialOptions(o);
    addCohesionAndSizeOptions(o);
  }
  // The surface energy from the Bond number unless given directly; checks the size distribution.
  void finalise(const Options& o);
  // The powder (with --normal hertz: Hertz material, its restitution by default that of the linear
  // law's D50 pair, and the Bond number's cohesion as the simplified JKR with the same D50 pull-off).
  SpeciesParameters species() const;
  // The same constants with other sliding and rolling friction coefficients (for a wall).
  SpeciesParameters speciesWithFriction(double slidingFriction, double rollingFriction) const;
  ParticleSizeDistribution sizeDistribution() const { return {d10, d50, d90, dMin, dMax}; }
  // Bo_50 = 9 gamma / (4 rho D50^2 g)
  double surfaceEnergyFromBondNumber(double bo) const { return bo * 4.0 * density * d50 * d50 * standardGravity / 9.0; }
};

}  // namespace dpm
