#pragma once
// The energy bookkeeping of a run: what the particles hold, what the contacts store, what has
// been dissipated and what the walls have put in.

namespace dpm {

struct EnergyBudget {
  double translational = 0.0;
  double rotational = 0.0;
  double gravitational = 0.0;  // -sum m g.x
  double elastic = 0.0;        // normal and tangential springs, adhesion potential
  double dissipated = 0.0;     // so far, by damping, sliding and rolling
  double wallWork = 0.0;       // so far, by moving walls on the particles
  double removed = 0.0;        // mechanical energy carried off by deleted particles

  double mechanical() const { return translational + rotational + gravitational + elastic; }
  // Conserved quantity: mechanical energy plus what was dissipated or carried off, minus what the
  // walls put in.
  double balance() const { return mechanical() + dissipated + removed - wallWork; }
};

}  // namespace dpm
