#include "Kernel/KickSweep.h"

#include <algorithm>

#include "Kernel/Avx2.h"
#include "Kernel/VectorPath.h"
#if DPM_HAS_AVX2
#include <immintrin.h>
#endif

namespace dpm {

namespace {

template <bool Predict>
void firstHalfScalar(const KickArrays& a, std::size_t first, std::size_t last, double dt, const Vec3& gravity) {
  for (std::size_t i = first; i < last; ++i) {
    kick::one(a, i, 0.5 * dt);
    if constexpr (Predict) kick::predict(a, i, 0.5 * dt);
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

#if DPM_HAS_AVX2

// The Vec3s of 4 consecutive slots as they lie in memory (12 doubles from p) in three registers:
// [x0 y0 z0 x1], [y1 z1 x2 y2], [z2 x3 y3 z3]. Component-wise arithmetic works on these as on the
// scalars; a per-slot value enters spread over the same pattern.
struct Quad {
  __m256d r0, r1, r2;
};

DPM_AVX2 inline Quad load4(const double* p) {
  return {_mm256_loadu_pd(p), _mm256_loadu_pd(p + 4), _mm256_loadu_pd(p + 8)};
}
DPM_AVX2 inline void store4(double* p, const Quad& q) {
  _mm256_storeu_pd(p, q.r0);
  _mm256_storeu_pd(p + 4, q.r1);
  _mm256_storeu_pd(p + 8, q.r2);
}
// s = [s0 s1 s2 s3], one value per slot, as [s0 s0 s0 s1], [s1 s1 s2 s2], [s2 s3 s3 s3]
DPM_AVX2 inline Quad spread(__m256d s) {
  return {_mm256_permute4x64_pd(s, 0x40), _mm256_permute4x64_pd(s, 0xA5), _mm256_permute4x64_pd(s, 0xFE)};
}
DPM_AVX2 inline Quad operator+(const Quad& u, const Quad& w) {
  return {_mm256_add_pd(u.r0, w.r0), _mm256_add_pd(u.r1, w.r1), _mm256_add_pd(u.r2, w.r2)};
}
DPM_AVX2 inline Quad operator*(const Quad& u, const Quad& w) {
  return {_mm256_mul_pd(u.r0, w.r0), _mm256_mul_pd(u.r1, w.r1), _mm256_mul_pd(u.r2, w.r2)};
}
DPM_AVX2 inline Quad operator*(__m256d s, const Quad& w) {
  return {_mm256_mul_pd(s, w.r0), _mm256_mul_pd(s, w.r1), _mm256_mul_pd(s, w.r2)};
}
// [u_k . w_k] for the 4 slots, as kick::one: (x x' + y y') + z z'
DPM_AVX2 inline __m256d dot4(const Quad& u, const Quad& w) {
  const Quad p = u * w;
  // a = [x0 y0 x2 y2], b = [z0 x1 z2 x3], c = [y1 z1 y3 z3]
  const __m256d a = _mm256_permute2f128_pd(p.r0, p.r1, 0x30), b = _mm256_permute2f128_pd(p.r0, p.r2, 0x21),
                c = _mm256_permute2f128_pd(p.r1, p.r2, 0x30);
  const __m256d x = _mm256_shuffle_pd(a, b, 0xA), y = _mm256_shuffle_pd(a, c, 0x5), z = _mm256_shuffle_pd(b, c, 0xA);
  return _mm256_add_pd(_mm256_add_pd(x, y), z);
}

// kick::one for slots i to i + 3; returns their new velocities.
DPM_AVX2 inline Quad kick4(const KickArrays& a, std::size_t i, double halfStep) {
  const std::size_t k = 3 * i;
  const __m256d h = _mm256_set1_pd(halfStep), half = _mm256_set1_pd(0.5 * halfStep);
  // translation: v += F/m h, and the work of F_nc and of the dashpots
  const Quad v0 = load4(a.velocity + k);
  const Quad v1 = v0 + spread(_mm256_mul_pd(h, _mm256_loadu_pd(a.inverseMass + i))) * load4(a.force + k);
  store4(a.velocity + k, v1);
  const Quad vSum = v0 + v1;
  const __m256d nonConservative = dot4(load4(a.nonConservativeForce + k), vSum);
  const __m256d dNormal = _mm256_mul_pd(half, dot4(load4(a.dampingForce + k), vSum));
  _mm256_storeu_pd(a.normal + i, _mm256_sub_pd(_mm256_loadu_pd(a.normal + i), dNormal));
  // rotation: w += T/I h, and the work of the torques and of rolling friction
  const Quad w0 = load4(a.angularVelocity + k), t = load4(a.torque + k);
  const Quad w1 = w0 + spread(_mm256_mul_pd(h, _mm256_loadu_pd(a.inverseInertia + i))) * t;
  store4(a.angularVelocity + k, w1);
  const Quad wSum = w0 + w1;
  const __m256d dTotal = _mm256_mul_pd(half, _mm256_add_pd(nonConservative, dot4(t, wSum)));
  _mm256_storeu_pd(a.total + i, _mm256_sub_pd(_mm256_loadu_pd(a.total + i), dTotal));
  const __m256d dRolling = _mm256_mul_pd(half, dot4(load4(a.rollingTorque + k), wSum));
  _mm256_storeu_pd(a.rolling + i, _mm256_sub_pd(_mm256_loadu_pd(a.rolling + i), dRolling));
  return v1;
}

// kick::predict for slots i to i + 3, whose half-kick gave them the velocities v1.
template <bool Spin>
DPM_AVX2 inline void predict4(const KickArrays& a, std::size_t i, double halfStep, const Quad& v1) {
  const std::size_t k = 3 * i;
  const __m256d h = _mm256_set1_pd(halfStep);
  store4(a.predictedVelocity + k,
         v1 + spread(_mm256_mul_pd(h, _mm256_loadu_pd(a.inverseMass + i))) * load4(a.force + k));
  if constexpr (Spin)
    store4(a.predictedAngularVelocity + k, load4(a.angularVelocity + k) +
                                               spread(_mm256_mul_pd(h, _mm256_loadu_pd(a.inverseInertia + i))) *
                                                   load4(a.torque + k));
}

// (The sweeps take a copy of the pointers: the vector stores may alias anything, a KickArrays in
// memory included, and would have the pointers reloaded after each.)
// Predict: 0 none, 1 the velocities, 2 the velocities and the spins.
template <int Predict>
DPM_AVX2 void firstHalfAvx2(const KickArrays& arrays, std::size_t first, std::size_t last, double dt,
                            const Vec3& gravity) {
  const KickArrays a = arrays;
  const __m256d step = _mm256_set1_pd(dt), zero = _mm256_setzero_pd();
  // the weight m g in the pattern of Quad
  const Quad g = {_mm256_setr_pd(gravity[0], gravity[1], gravity[2], gravity[0]),
                  _mm256_setr_pd(gravity[1], gravity[2], gravity[0], gravity[1]),
                  _mm256_setr_pd(gravity[2], gravity[0], gravity[1], gravity[2])};
  std::size_t i = first;
  for (; i + 4 <= last; i += 4) {
    const std::size_t k = 3 * i;
    const Quad v1 = kick4(a, i, 0.5 * dt);
    if constexpr (Predict > 0) predict4<Predict == 2>(a, i, 0.5 * dt, v1);
    store4(a.position + k, load4(a.position + k) + step * v1);
    store4(a.force + k, spread(_mm256_loadu_pd(a.mass + i)) * g);
    for (double* reset : {a.nonConservativeForce, a.dampingForce, a.torque, a.rollingTorque})
      store4(reset + k, {zero, zero, zero});
  }
  firstHalfScalar<(Predict > 0)>(a, i, last, dt, gravity);
}

// The crossing shares of the slots in [first, last) that have some (NeighbourList::crossingReceivers),
// added as addCrossingShares does; no test per slot.
template <bool torques>
DPM_AVX2 inline void addReceivedShares(const KickArrays& a, const NeighbourList& nl, const PairPassScratch& scratch,
                                       std::size_t first, std::size_t last) {
  using kick::Map3;
  const std::uint32_t *receiver = std::lower_bound(nl.crossingReceivers.data(),
                                                   nl.crossingReceivers.data() + nl.crossingReceivers.size(), first),
                      *end = nl.crossingReceivers.data() + nl.crossingReceivers.size();
  const std::uint32_t *to = nl.crossingTo.data(), *toStart = nl.crossingToStart.data();
  const PartnerShare* shares = scratch.shares.data();
  for (; receiver < end && *receiver < last; ++receiver) {
    const std::size_t j = *receiver, k = 3 * j;
    Vec3 f = Map3(a.force + k), fnc = Map3(a.nonConservativeForce + k), fd = Map3(a.dampingForce + k), t, tr;
    if constexpr (torques) t = Map3(a.torque + k), tr = Map3(a.rollingTorque + k);
    for (std::uint32_t r = toStart[j]; r < toStart[j + 1]; ++r) {
      const PartnerShare& s = shares[to[r]];
      f += s.force;
      fnc += s.nonConservative;
      fd += s.damping;
      if constexpr (torques) {
        t += s.torque;
        tr += s.rollingTorque;
      }
    }
    Map3(a.force + k) = f;
    Map3(a.nonConservativeForce + k) = fnc;
    Map3(a.dampingForce + k) = fd;
    if constexpr (torques) Map3(a.torque + k) = t, Map3(a.rollingTorque + k) = tr;
  }
}

DPM_AVX2 void secondHalfAvx2(const KickArrays& arrays, const NeighbourList& nl, const PairPassScratch& scratch,
                             bool torques, std::size_t first, std::size_t last, double dt) {
  const KickArrays a = arrays;
  // the shares first, for the whole range (a sweep over few slots), then the kicks
  if (torques) addReceivedShares<true>(a, nl, scratch, first, last);
  else addReceivedShares<false>(a, nl, scratch, first, last);
  std::size_t i = first;
  for (; i + 4 <= last; i += 4) kick4(a, i, 0.5 * dt);
  for (; i < last; ++i) kick::one(a, i, 0.5 * dt);
}
#endif

}  // namespace

void firstHalfSweep(const KickArrays& a, std::size_t first, std::size_t last, double dt, const Vec3& gravity) {
  const int predict = a.predictedVelocity ? (a.predictedAngularVelocity ? 2 : 1) : 0;
#if DPM_HAS_AVX2
  if (vectorPath() == VectorPath::avx2) {
    if (predict == 0) return firstHalfAvx2<0>(a, first, last, dt, gravity);
    if (predict == 1) return firstHalfAvx2<1>(a, first, last, dt, gravity);
    return firstHalfAvx2<2>(a, first, last, dt, gravity);
  }
#endif
  if (predict == 0) firstHalfScalar<false>(a, first, last, dt, gravity);
  else firstHalfScalar<true>(a, first, last, dt, gravity);
}

void secondHalfSweep(const KickArrays& a, ParticleStore& p, const NeighbourList& nl, const PairPassScratch& scratch,
                     bool torques, std::size_t first, std::size_t last, double dt) {
#if DPM_HAS_AVX2
  if (vectorPath() == VectorPath::avx2) return secondHalfAvx2(a, nl, scratch, torques, first, last, dt);
#endif
  secondHalfScalar(a, p, nl, scratch, torques, first, last, dt);
}

}  // namespace dpm
