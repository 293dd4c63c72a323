#include "Kernel/VectorPath.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace dpm {

namespace {
VectorPath initialPath() {
  if (std::getenv("DPM_KICK"))
    std::fprintf(stderr, "warning: DPM_KICK is no longer read; DPM_VECTOR=scalar chooses the scalar paths\n");
  const char* choice = std::getenv("DPM_VECTOR");
  if (choice && std::strcmp(choice, "scalar") == 0) return VectorPath::scalar;
  if (choice && *choice && std::strcmp(choice, "avx2") != 0)
    std::fprintf(stderr, "warning: DPM_VECTOR=%s is not scalar or avx2; ignored\n", choice);
  if (choice && std::strcmp(choice, "avx2") == 0 && !vectorPathAvailable(VectorPath::avx2))
    std::fprintf(stderr, "warning: DPM_VECTOR=avx2, but this CPU has no AVX2: the scalar paths run\n");
  return vectorPathAvailable(VectorPath::avx2) ? VectorPath::avx2 : VectorPath::scalar;
}

VectorPath& currentPath() {
  static VectorPath path = initialPath();
  return path;
}
}  // namespace

bool vectorPathAvailable(VectorPath path) {
  if (path == VectorPath::scalar) return true;
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

VectorPath vectorPath() { return currentPath(); }

void setVectorPath(VectorPath path) {
  if (!vectorPathAvailable(path)) throw std::invalid_argument("this CPU has no AVX2 for the vectorised loops");
  currentPath() = path;
}

}  // namespace dpm
