#include "Kernel/KickSweep.h"

#include <cstdlib>
#include <cstring>
#include <stdexcept>

#if defined(__x86_64__) && defined(__GNUC__)
#define DPM_KICK_AVX2 1
#include <immintrin.h>
#endif

namespace dpm {

namespace {

void firstHalfScalar(const KickArrays& a, std::size_t first, std::size_t last, double dt, const Vec3& gravity) {
  for (std::size_t i = first; i < last; ++i) {
    kick::one(a, i, 0.5 * dt);
    kick::driftAndReset(a, i, dt, gravity);
  }
}

void secondHalfScalar(const KickArrays& a, ParticleStore& p, const NeighbourList& nl, const PairPassScratch& scratch,
                      bool torques, std::size_t first, std::size_t last, double dt) {
  for (std::size_t i = first; i < last; ++i) {
    addCrossingShares(p, nl, scratch, i, torques);
    kick::one(a, i, 0.5 * dt);
  }
}

#ifdef DPM_KICK_AVX2
#define DPM_AVX2 __attribute__((target("avx2")))

// The Vec3s of 4 consecutive slots (12 doubles from p) in three registers:
// a = [x0 y0 x2 y2], b = [z0 x1 z2 x3], c = [y1 z1 y3 z3]. Component-wise arithmetic works on
// these as on the scalars; a per-slot value enters spread over the same pattern.
struct Quad {
  __m256d a, b, c;
};

DPM_AVX2 inline __m256d pair(const double* low, const double* high) {
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(low)), _mm_loadu_pd(high), 1);
}
DPM_AVX2 inline Quad load4(const double* p) { return {pair(p, p + 6), pair(p + 2, p + 8), pair(p + 4, p + 10)}; }
DPM_AVX2 inline void store4(double* p, const Quad& q) {
  _mm_storeu_pd(p, _mm256_castpd256_pd128(q.a));
  _mm_storeu_pd(p + 2, _mm256_castpd256_pd128(q.b));
  _mm_storeu_pd(p + 4, _mm256_castpd256_pd128(q.c));
  _mm_storeu_pd(p + 6, _mm256_extractf128_pd(q.a, 1));
  _mm_storeu_pd(p + 8, _mm256_extractf128_pd(q.b, 1));
  _mm_storeu_pd(p + 10, _mm256_extractf128_pd(q.c, 1));
}
// s = [s0 s1 s2 s3], one value per slot, as a [s0 s0 s2 s2], b [s0 s1 s2 s3], c [s1 s1 s3 s3]
DPM_AVX2 inline Quad spread(__m256d s) { return {_mm256_movedup_pd(s), s, _mm256_permute_pd(s, 0xF)}; }
DPM_AVX2 inline Quad operator+(const Quad& u, const Quad& w) {
  return {_mm256_add_pd(u.a, w.a), _mm256_add_pd(u.b, w.b), _mm256_add_pd(u.c, w.c)};
}
DPM_AVX2 inline Quad operator*(const Quad& u, const Quad& w) {
  return {_mm256_mul_pd(u.a, w.a), _mm256_mul_pd(u.b, w.b), _mm256_mul_pd(u.c, w.c)};
}
// [u_k . w_k] for the 4 slots, as kick::dot: (x x' + y y') + z z'
DPM_AVX2 inline __m256d dot4(const Quad& u, const Quad& w) {
  const Quad p = u * w;
  const __m256d x = _mm256_shuffle_pd(p.a, p.b, 0xA), y = _mm256_shuffle_pd(p.a, p.c, 0x5),
                z = _mm256_shuffle_pd(p.b, p.c, 0xA);
  return _mm256_add_pd(_mm256_add_pd(x, y), z);
}

// kick::one for slots i to i + 3; returns their new velocities.
DPM_AVX2 inline Quad kick4(const KickArrays& a, std::size_t i, double halfStep) {
  const std::size_t k = 3 * i;
  const __m256d h = _mm256_set1_pd(halfStep);
  const Quad cv = spread(_mm256_mul_pd(h, _mm256_loadu_pd(a.inverseMass + i)));
  const Quad cw = spread(_mm256_mul_pd(h, _mm256_loadu_pd(a.inverseInertia + i)));
  const Quad v0 = load4(a.velocity + k), w0 = load4(a.angularVelocity + k), t = load4(a.torque + k);
  const Quad v1 = v0 + cv * load4(a.force + k), w1 = w0 + cw * t;
  const Quad vSum = v0 + v1, wSum = w0 + w1;
  const __m256d half = _mm256_set1_pd(0.5 * halfStep);
  const __m256d dTotal =
      _mm256_mul_pd(half, _mm256_add_pd(dot4(load4(a.nonConservativeForce + k), vSum), dot4(t, wSum)));
  const __m256d dNormal = _mm256_mul_pd(half, dot4(load4(a.dampingForce + k), vSum));
  const __m256d dRolling = _mm256_mul_pd(half, dot4(load4(a.rollingTorque + k), wSum));
  store4(a.velocity + k, v1);
  store4(a.angularVelocity + k, w1);
  _mm256_storeu_pd(a.total + i, _mm256_sub_pd(_mm256_loadu_pd(a.total + i), dTotal));
  _mm256_storeu_pd(a.normal + i, _mm256_sub_pd(_mm256_loadu_pd(a.normal + i), dNormal));
  _mm256_storeu_pd(a.rolling + i, _mm256_sub_pd(_mm256_loadu_pd(a.rolling + i), dRolling));
  return v1;
}

DPM_AVX2 void firstHalfAvx2(const KickArrays& a, std::size_t first, std::size_t last, double dt,
                            const Vec3& gravity) {
  const __m256d step = _mm256_set1_pd(dt), zero = _mm256_setzero_pd();
  // the weight m g in the pattern of Quad
  const Quad g = {_mm256_setr_pd(gravity[0], gravity[1], gravity[0], gravity[1]),
                  _mm256_setr_pd(gravity[2], gravity[0], gravity[2], gravity[0]),
                  _mm256_setr_pd(gravity[1], gravity[2], gravity[1], gravity[2])};
  std::size_t i = first;
  for (; i + 4 <= last; i += 4) {
    const std::size_t k = 3 * i;
    const Quad v1 = kick4(a, i, 0.5 * dt);
    const Quad x = load4(a.position + k);
    store4(a.position + k, {_mm256_add_pd(x.a, _mm256_mul_pd(step, v1.a)), _mm256_add_pd(x.b, _mm256_mul_pd(step, v1.b)),
                            _mm256_add_pd(x.c, _mm256_mul_pd(step, v1.c))});
    store4(a.force + k, spread(_mm256_loadu_pd(a.mass + i)) * g);
    for (double* reset : {a.nonConservativeForce, a.dampingForce, a.torque, a.rollingTorque})
      for (int r = 0; r < 3; ++r) _mm256_storeu_pd(reset + k + 4 * r, zero);
  }
  firstHalfScalar(a, i, last, dt, gravity);
}

DPM_AVX2 void secondHalfAvx2(const KickArrays& a, ParticleStore& p, const NeighbourList& nl,
                             const PairPassScratch& scratch, bool torques, std::size_t first, std::size_t last,
                             double dt) {
  std::size_t i = first;
  for (; i + 4 <= last; i += 4) {
    if (nl.crossingToStart[i] != nl.crossingToStart[i + 4])
      for (std::size_t j = i; j < i + 4; ++j) addCrossingShares(p, nl, scratch, j, torques);
    kick4(a, i, 0.5 * dt);
  }
  secondHalfScalar(a, p, nl, scratch, torques, i, last, dt);
}
#endif

KickPath initialPath() {
  const char* choice = std::getenv("DPM_KICK");
  if (choice && std::strcmp(choice, "scalar") == 0) return KickPath::scalar;
  return kickPathAvailable(KickPath::avx2) ? KickPath::avx2 : KickPath::scalar;
}

KickPath& currentPath() {
  static KickPath path = initialPath();
  return path;
}

}  // namespace

bool kickPathAvailable(KickPath path) {
  if (path == KickPath::scalar) return true;
#ifdef DPM_KICK_AVX2
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

KickPath kickPath() { return currentPath(); }

void setKickPath(KickPath path) {
  if (!kickPathAvailable(path)) throw std::invalid_argument("this CPU has no AVX2 for the kick sweeps");
  currentPath() = path;
}

void firstHalfSweep(const KickArrays& a, std::size_t first, std::size_t last, double dt, const Vec3& gravity) {
#ifdef DPM_KICK_AVX2
  if (currentPath() == KickPath::avx2) return firstHalfAvx2(a, first, last, dt, gravity);
#endif
  firstHalfScalar(a, first, last, dt, gravity);
}

void secondHalfSweep(const KickArrays& a, ParticleStore& p, const NeighbourList& nl, const PairPassScratch& scratch,
                     bool torques, std::size_t first, std::size_t last, double dt) {
#ifdef DPM_KICK_AVX2
  if (currentPath() == KickPath::avx2) return secondHalfAvx2(a, p, nl, scratch, torques, first, last, dt);
#endif
  secondHalfScalar(a, p, nl, scratch, torques, first, last, dt);
}

}  // namespace dpm
