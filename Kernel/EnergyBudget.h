#pragma once
// The energy bookkeeping of a run: what the particles hold, what the contacts store, what has
// been dissipated and what the walls have put in.

#include <cstdint>
#include <vector>

namespace dpm {

// Keeps the entries newToOld of a per-slot array (in that order) and returns the sum of the
// entries dropped, taken in ascending slot order.
template <class T>
T keepSlots(std::vector<T>& v, const std::vector<std::uint32_t>& newToOld, T dropped) {
  std::vector<bool> kept(v.size(), false);
  for (std::uint32_t k : newToOld) kept[k] = true;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!kept[i]) dropped += v[i];
  std::vector<T> next(newToOld.size());
  for (std::size_t k = 0; k < newToOld.size(); ++k) next[k] = v[newToOld[k]];
  v.swap(next);
  return dropped;
}

// Energy dissipated so far, per particle slot: in all (`total`), and the parts of the normal
// dashpots and of rolling friction (sliding friction has the rest). Deleted particles leave
// theirs in `removed`.
struct Dissipation {
  std::vector<double> total, normal, rolling;
  double removed[3] = {0.0, 0.0, 0.0};

  void resize(std::size_t n) {
    total.resize(n, 0.0);
    normal.resize(n, 0.0);
    rolling.resize(n, 0.0);
  }
  // Keeps the slots newToOld (in that order); the others' energy goes to `removed`.
  void keep(const std::vector<std::uint32_t>& newToOld) {
    std::vector<double>* channels[3] = {&total, &normal, &rolling};
    for (int c = 0; c < 3; ++c) removed[c] = keepSlots(*channels[c], newToOld, removed[c]);
  }
};

struct EnergyBudget {
  double translational = 0.0;
  double rotational = 0.0;
  double gravitational = 0.0;  // -sum m g.x
  double elastic = 0.0;        // normal and tangential springs, adhesion potential
  double dissipated = 0.0;     // so far, by damping, sliding and rolling
  double dissipatedNormal = 0.0;   // of that, by the normal dashpots
  double dissipatedRolling = 0.0;  // by rolling friction
  double dissipatedSliding() const { return dissipated - dissipatedNormal - dissipatedRolling; }
  double wallWork = 0.0;       // so far, by moving walls on the particles
  double removed = 0.0;        // mechanical energy carried off by deleted particles
  double inserted = 0.0;       // mechanical energy brought by particles added during the run
  double externalWork = 0.0;   // so far, by the driver's external forces (addExternalForces)

  double mechanical() const { return translational + rotational + gravitational + elastic; }
  // Conserved quantity: mechanical energy plus what was dissipated or carried off, minus what the
  // walls, the inserted particles and the external forces put in.
  double balance() const { return mechanical() + dissipated + removed - wallWork - inserted - externalWork; }
};

}  // namespace dpm
