#pragma once
// Reads a particle snapshot back from a run's HDF5 file (e.g. a settled heap to start a benchmark
// or another experiment from).
#include <string>

#include "Base/ParticleStore.h"

namespace dpm {

// Adds the particles of snapshot `index` (-1: the last) of `path` to `p` with the given density
// and species (histories are not in snapshots: contacts start afresh). Returns the snapshot time.
// Throws std::runtime_error naming the file on failure.
double readSnapshot(const std::string& path, int index, double density, std::uint32_t species, ParticleStore& p);

}  // namespace dpm
