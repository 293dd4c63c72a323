#pragma once
// Whether this build has the AVX2 code paths (x86-64 with GCC or Clang), and the attribute that
// compiles one function for AVX2 (without FMA, so that no product and sum are fused). The
// functions run only where vectorPath() chose AVX2 (Kernel/VectorPath.h).
#if defined(__x86_64__) && defined(__GNUC__)
#define DPM_HAS_AVX2 1
#define DPM_AVX2 __attribute__((target("avx2")))
#else
#define DPM_HAS_AVX2 0
#endif
