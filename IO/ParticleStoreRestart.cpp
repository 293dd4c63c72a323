#include "IO/ParticleStoreRestart.h"

namespace dpm {

void writeParticles(RestartWriter& w, const ParticleStore& p) {
  w.put(p.position);
  w.put(p.velocity);
  w.put(p.angularVelocity);
  w.put(p.force);
  w.put(p.torque);
  w.put(p.nonConservativeForce);
  w.put(p.dampingForce);
  w.put(p.rollingTorque);
  w.put(p.radius);
  w.put(p.mass);
  w.put(p.inverseMass);
  w.put(p.inverseInertia);
  w.put(p.species);
  w.put(p.id);
  w.put(std::uint64_t(p.nextId()));
}

void readParticles(RestartReader& r, ParticleStore& p) {
  r.get(p.position);
  r.get(p.velocity);
  r.get(p.angularVelocity);
  r.get(p.force);
  r.get(p.torque);
  r.get(p.nonConservativeForce);
  r.get(p.dampingForce);
  r.get(p.rollingTorque);
  r.get(p.radius);
  r.get(p.mass);
  r.get(p.inverseMass);
  r.get(p.inverseInertia);
  r.get(p.species);
  r.get(p.id);
  p.setNextId(r.getUint());
}

}  // namespace dpm
