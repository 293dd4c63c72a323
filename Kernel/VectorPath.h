#pragma once
// Which code path the engine's vectorised loops (the kick sweeps, the pair pass of the linear
// laws) take: 4 slots or pairs at a time with AVX2 where the CPU has it, each lane doing the
// scalar arithmetic in the same order, else one at a time. Both give the same bits. The
// environment variable DPM_VECTOR=scalar chooses the scalar path (to compare the two; another
// value than scalar or avx2 is ignored with a warning); setVectorPath does so for tests.
namespace dpm {

enum class VectorPath { scalar, avx2 };
bool vectorPathAvailable(VectorPath path);
VectorPath vectorPath();
void setVectorPath(VectorPath path);  // std::invalid_argument when this CPU has no such path

}  // namespace dpm
