#include "Base/ParticleStore.h"

#include <cmath>

namespace dpm {

namespace {
template <class T>
void keepSlots(std::vector<T>& values, const std::vector<std::uint32_t>& newToOld, std::vector<T>& scratch) {
  scratch.resize(newToOld.size());
  for (std::size_t k = 0; k < newToOld.size(); ++k) scratch[k] = values[newToOld[k]];
  values.swap(scratch);
}
}  // namespace

std::size_t ParticleStore::add(const Vec3& x, const Vec3& v, double r, double density,
                               std::uint32_t speciesIndex, const Vec3& w) {
  const double m = density * 4.0 / 3.0 * M_PI * r * r * r;
  position.push_back(x);
  velocity.push_back(v);
  angularVelocity.push_back(w);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  nonConservativeForce.push_back(Vec3::Zero());
  dampingForce.push_back(Vec3::Zero());
  rollingTorque.push_back(Vec3::Zero());
  radius.push_back(r);
  mass.push_back(m);
  inverseMass.push_back(1.0 / m);
  inverseInertia.push_back(1.0 / (0.4 * m * r * r));
  species.push_back(speciesIndex);
  id.push_back(nextId_++);
  return position.size() - 1;
}

void ParticleStore::permute(const std::vector<std::uint32_t>& newToOld) {
  std::vector<Vec3> v3;
  // the predicted velocities, when set (particles added since the last first half-kick have none yet)
  for (auto* predicted : {&predictedVelocity, &predictedAngularVelocity})
    if (!predicted->empty()) {
      predicted->resize(size(), Vec3::Zero());
      keepSlots(*predicted, newToOld, v3);
    }
  keepSlots(position, newToOld, v3);
  keepSlots(velocity, newToOld, v3);
  keepSlots(angularVelocity, newToOld, v3);
  keepSlots(force, newToOld, v3);
  keepSlots(torque, newToOld, v3);
  keepSlots(nonConservativeForce, newToOld, v3);
  keepSlots(dampingForce, newToOld, v3);
  keepSlots(rollingTorque, newToOld, v3);
  std::vector<double> d;
  keepSlots(radius, newToOld, d);
  keepSlots(mass, newToOld, d);
  keepSlots(inverseMass, newToOld, d);
  keepSlots(inverseInertia, newToOld, d);
  std::vector<std::uint32_t> u;
  keepSlots(species, newToOld, u);
  std::vector<std::uint64_t> ids;
  keepSlots(id, newToOld, ids);
}

double ParticleStore::rmsSpeed() const {
  double kinetic2 = 0.0, totalMass = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    kinetic2 += mass[i] * velocity[i].squaredNorm();
    totalMass += mass[i];
  }
  return totalMass > 0.0 ? std::sqrt(kinetic2 / totalMass) : 0.0;
}

double ParticleStore::volume(std::size_t i) const {
  return 4.0 / 3.0 * M_PI * radius[i] * radius[i] * radius[i];
}

void ParticleStore::shrinkToFit() {
  for (auto* v : {&position, &velocity, &angularVelocity, &force, &torque, &nonConservativeForce, &dampingForce,
                  &rollingTorque, &predictedVelocity, &predictedAngularVelocity}) v->shrink_to_fit();
  for (auto* v : {&radius, &mass, &inverseMass, &inverseInertia}) v->shrink_to_fit();
  species.shrink_to_fit();
  id.shrink_to_fit();
}

std::size_t ParticleStore::memoryBytes() const {
  return sizeof(Vec3) * (position.capacity() + velocity.capacity() + angularVelocity.capacity() + force.capacity() +
                         torque.capacity() + nonConservativeForce.capacity() + dampingForce.capacity() +
                         rollingTorque.capacity() + predictedVelocity.capacity() +
                         predictedAngularVelocity.capacity()) +
         sizeof(double) * (radius.capacity() + mass.capacity() + inverseMass.capacity() + inverseInertia.capacity()) +
         sizeof(std::uint32_t) * species.capacity() + sizeof(std::uint64_t) * id.capacity();
}

void ParticleStore::clear() {
  position.clear();
  velocity.clear();
  angularVelocity.clear();
  force.clear();
  torque.clear();
  nonConservativeForce.clear();
  dampingForce.clear();
  rollingTorque.clear();
  predictedVelocity.clear();
  predictedAngularVelocity.clear();
  radius.clear();
  mass.clear();
  inverseMass.clear();
  inverseInertia.clear();
  species.clear();
  id.clear();
  nextId_ = 0;
}

}  // namespace dpm
