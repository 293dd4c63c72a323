#pragma once
// What every benchmark adds to its summary.json and prints: the scene, the cost per particle-step
// and the memory per particle.
#include <cstdio>
#include <fstream>
#include <string>

#include "Kernel/Simulation.h"

namespace dpm {

inline double peakResidentBytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kb = 0.0;
      status >> kb;
      return kb * 1024.0;
    }
    status.ignore(1 << 20, '\n');
  }
  return 0.0;
}

inline void reportBenchmark(Simulation& s, const std::string& scene) {
  const ParticleStore& p = s.particles();
  const double n = double(p.size());
  JsonObject& j = s.summary();
  j.set("benchmark", s.driverName());
  j.set("scene", scene);
  j.set("contacts_per_particle", n > 0 ? 2.0 * double(s.contactCount()) / n : 0.0);
  j.set("neighbour_pairs_per_particle", n > 0 ? double(s.neighbourList().pairs()) / n : 0.0);
  j.set("memory_bytes_per_particle", n > 0 ? double(s.memoryBytes()) / n : 0.0);
  j.set("memory_bytes_per_particle_particles", n > 0 ? double(p.memoryBytes()) / n : 0.0);
  j.set("memory_bytes_per_particle_neighbour_list", n > 0 ? double(s.neighbourList().memoryBytes()) / n : 0.0);
  j.set("peak_resident_bytes", peakResidentBytes());
  std::printf("%s: %s, %zu particles, %d thread(s)\n", s.driverName().c_str(), scene.c_str(), p.size(), s.threads());
}

}  // namespace dpm
