#pragma once
// The species options every verification driver shares: the stiffness and damping either directly
// (--kn, --eta-n) or from a collision time and restitution (for the pair the driver simulates),
// friction, rolling friction and surface energy.
#include "Kernel/Options.h"
#include "Species/SpeciesParameters.h"

namespace dpm {

struct SpeciesOptions {
  double density = 4430.0;
  double kn = 2.2, etaN = 3.3e-6;
  double collisionTime = 0.0, restitution = 0.0;
  double muS = 0.0, muR = 0.0, surfaceEnergy = 0.0;

  void add(Options& o) {
    o.add("density", density, "kg/m^3", "particle density", Range::above(0.0));
    o.add("kn", kn, "kg/s^2", "normal stiffness k_n (Table 1)", Range::above(0.0));
    o.add("eta-n", etaN, "kg/s", "normal damping eta_n (Table 1)", Range::atLeast(0.0));
    o.add("collision-time", collisionTime, "s", "collision time of the simulated pair; "
          "with --restitution replaces --kn and --eta-n (0: not used)", Range::atLeast(0.0));
    o.add("restitution", restitution, "-", "restitution of the simulated pair (with --collision-time)",
          Range::between(0.0, 1.0));
    o.add("mu-s", muS, "-", "sliding friction coefficient", Range::between(0.0, 10.0));
    o.add("mu-r", muR, "-", "rolling friction coefficient", Range::between(0.0, 10.0));
    o.add("surface-energy", surfaceEnergy, "J/m^2", "surface energy gamma of the adhesion", Range::between(0.0, 10.0));
  }

  // The species, given the effective mass of the simulated pair (for --collision-time).
  SpeciesParameters make(double effectiveMass) const {
    if ((collisionTime > 0.0) != (restitution > 0.0))
      throw OptionError("options --collision-time and --restitution: give both (each > 0) or neither");
    SpeciesParameters s;
    s.density = density;
    if (collisionTime > 0.0) s.setCollisionTimeAndRestitution(collisionTime, restitution, effectiveMass);
    else s.setNormal(kn, etaN);
    s.slidingFriction = muS;
    s.rollingFriction = muR;
    s.surfaceEnergy = surfaceEnergy;
    return s;
  }
};

}  // namespace dpm
