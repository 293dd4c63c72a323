#pragma once
// The particle store in a restart file: every array, in a fixed order, and the next free id.
#include "Base/ParticleStore.h"
#include "IO/RestartFile.h"

namespace dpm {

void writeParticles(RestartWriter& w, const ParticleStore& p);
void readParticles(RestartReader& r, ParticleStore& p);

}  // namespace dpm
