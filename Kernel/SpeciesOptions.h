#pragma once
// The species options every verification driver shares: for --normal linear the stiffness and
// damping either directly (--kn, --eta-n) or from a collision time and restitution (for the pair
// the driver simulates); for --normal hertz Young's modulus, Poisson's ratio and the restitution;
// friction, rolling friction, and the surface energy (linear) or cohesion energy density (hertz).
#include <string>

#include "Kernel/Options.h"
#include "Species/SpeciesParameters.h"

namespace dpm {

struct SpeciesOptions {
  double density = 4430.0;
  double kn = 2.2, etaN = 3.3e-6;
  double collisionTime = 0.0, restitution = 0.0;
  double muS = 0.0, muR = 0.0, surfaceEnergy = 0.0;
  double youngsModulus = 0.0, poissonRatio = 0.25, cohesionEnergyDensity = 0.0;

  void add(Options& o) {
    o.add("density", density, "kg/m^3", "particle density", Range::above(0.0));
    o.add("kn", kn, "kg/s^2", "normal stiffness k_n (Table 1)", Range::above(0.0));
    o.add("eta-n", etaN, "kg/s", "normal damping eta_n (Table 1)", Range::atLeast(0.0));
    o.add("collision-time", collisionTime, "s", "collision time of the simulated pair; "
          "with --restitution replaces --kn and --eta-n (0: not used)", Range::atLeast(0.0));
    o.add("restitution", restitution, "-", "restitution: of the simulated pair (--normal linear, with "
          "--collision-time), or of the Hertz dashpot (--normal hertz)", Range::between(0.0, 1.0));
    o.add("youngs-modulus", youngsModulus, "Pa", "Young's modulus E (--normal hertz)", Range::atLeast(0.0));
    o.add("poisson-ratio", poissonRatio, "-", "Poisson's ratio nu (--normal hertz)", {-1.0, 0.5, true, true});
    o.add("mu-s", muS, "-", "sliding friction coefficient", Range::between(0.0, 10.0));
    o.add("mu-r", muR, "-", "rolling friction coefficient", Range::between(0.0, 10.0));
    o.add("surface-energy", surfaceEnergy, "J/m^2", "surface energy gamma of the linear adhesion (--normal linear)",
          Range::between(0.0, 10.0));
    o.add("cohesion-energy-density", cohesionEnergyDensity, "J/m^3", "cohesion energy density k_c of the "
          "simplified JKR (--normal hertz)", Range::between(0.0, 1e12));
  }

  // The species, given the effective mass of the simulated pair (for --collision-time) and the
  // normal model the run uses (Simulation::normalModel()).
  SpeciesParameters make(double effectiveMass, const std::string& normalModel) const {
    SpeciesParameters s;
    s.density = density;
    if (normalModel == "hertz") {
      if (collisionTime > 0.0)
        throw OptionError("option --collision-time: with --normal hertz the collision time follows from "
                          "--youngs-modulus, the size and --impact-speed; give --restitution alone");
      if (!(restitution > 0.0)) throw OptionError("option --restitution: --normal hertz needs 0 < e <= 1");
      s.youngsModulus = youngsModulus;
      s.poissonRatio = poissonRatio;
      s.restitution = restitution;
    } else if ((collisionTime > 0.0) != (restitution > 0.0)) {
      throw OptionError("options --collision-time and --restitution: give both (each > 0) or neither");
    }
    s.cohesionEnergyDensity = cohesionEnergyDensity;
    if (collisionTime > 0.0) s.setCollisionTimeAndRestitution(collisionTime, restitution, effectiveMass);
    else s.setNormal(kn, etaN);
    s.slidingFriction = muS;
    s.rollingFriction = muR;
    s.surfaceEnergy = surfaceEnergy;
    return s;
  }
};

}  // namespace dpm
