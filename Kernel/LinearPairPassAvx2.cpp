#include "Kernel/LinearPairPass.h"

#if DPM_HAS_AVX2
#include <immintrin.h>

#include <algorithm>
#include <type_traits>

#include "Kernel/ForceLoop.h"

namespace dpm {

namespace {

// Four lanes of doubles (GCC's vector type: + - * / act lane by lane) and four lanes of 3-vectors.
using V = __m256d;
struct V3 {
  V x, y, z;
};

DPM_AVX2 inline V splat(double s) { return _mm256_set1_pd(s); }
DPM_AVX2 inline V3 splat(const Vec3& a) { return {splat(a[0]), splat(a[1]), splat(a[2])}; }
DPM_AVX2 inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
DPM_AVX2 inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
DPM_AVX2 inline V3 operator*(V s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
DPM_AVX2 inline V3 operator/(const V3& a, V s) { return {a.x / s, a.y / s, a.z / s}; }
// Eigen's order for 3-vectors: (x x' + y y') + z z', and its cross product
DPM_AVX2 inline V dot(const V3& a, const V3& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
DPM_AVX2 inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
DPM_AVX2 inline V negate(V a) { return _mm256_xor_pd(a, splat(-0.0)); }  // -a, as the scalar code's unary minus
DPM_AVX2 inline V3 negate(const V3& a) { return {negate(a.x), negate(a.y), negate(a.z)}; }
DPM_AVX2 inline V absolute(V a) { return _mm256_andnot_pd(splat(-0.0), a); }
// where `mask` is set `yes`, else `no`
DPM_AVX2 inline V pick(V mask, V yes, V no) { return _mm256_blendv_pd(no, yes, mask); }
DPM_AVX2 inline V3 pick(V mask, const V3& yes, const V3& no) {
  return {pick(mask, yes.x, no.x), pick(mask, yes.y, no.y), pick(mask, yes.z, no.z)};
}
// where `mask` is set `a`, else +0 (as the scalar code's zero-initialised sums)
DPM_AVX2 inline V3 keep(V mask, const V3& a) {
  return {_mm256_and_pd(mask, a.x), _mm256_and_pd(mask, a.y), _mm256_and_pd(mask, a.z)};
}
template <int Predicate>
DPM_AVX2 inline V compare(V a, V b) {
  return _mm256_cmp_pd(a, b, Predicate);
}

// (Lambdas would not inherit the AVX2 target: helpers are functions.)
// The 3 doubles at r as [x y z 0].
DPM_AVX2 inline V row(const double* r) {
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(r)), _mm_load_sd(r + 2), 1);
}
// The 3-vectors at a[0..3] (3 doubles each) as lanes.
DPM_AVX2 inline V3 gather(const double* const a[4]) {
  const V r0 = row(a[0]), r1 = row(a[1]), r2 = row(a[2]), r3 = row(a[3]);  // [x y z 0]
  const V xz01 = _mm256_unpacklo_pd(r0, r1), y01 = _mm256_unpackhi_pd(r0, r1);
  const V xz23 = _mm256_unpacklo_pd(r2, r3), y23 = _mm256_unpackhi_pd(r2, r3);
  return {_mm256_permute2f128_pd(xz01, xz23, 0x20), _mm256_permute2f128_pd(y01, y23, 0x20),
          _mm256_permute2f128_pd(xz01, xz23, 0x31)};
}
// Lane by lane into three arrays of 4 (x, y, z).
DPM_AVX2 inline void store(const V3& a, double out[3][4]) {
  _mm256_storeu_pd(out[0], a.x);
  _mm256_storeu_pd(out[1], a.y);
  _mm256_storeu_pd(out[2], a.z);
}

// The pair constants the linear laws read, lane by lane. `adhesionForce` is f_max / R_eff, or f_max
// itself with the per-species rule.
template <bool AdhesionPerSpecies>
struct LaneParameters {
  V normalStiffness, normalDamping, slidingStiffness, slidingDamping, slidingFriction;
  V rollingStiffness, rollingDamping, rollingFriction, adhesionForce, adhesionStiffness;
  DPM_AVX2 static V lanes(const PairParameters* const q[4], double PairParameters::*field) {
    return _mm256_setr_pd(q[0]->*field, q[1]->*field, q[2]->*field, q[3]->*field);
  }
  DPM_AVX2 void set(const PairParameters* const q[4]) {
    normalStiffness = lanes(q, &PairParameters::normalStiffness);
    normalDamping = lanes(q, &PairParameters::normalDamping);
    slidingStiffness = lanes(q, &PairParameters::slidingStiffness);
    slidingDamping = lanes(q, &PairParameters::slidingDamping);
    slidingFriction = lanes(q, &PairParameters::slidingFriction);
    rollingStiffness = lanes(q, &PairParameters::rollingStiffness);
    rollingDamping = lanes(q, &PairParameters::rollingDamping);
    rollingFriction = lanes(q, &PairParameters::rollingFriction);
    adhesionForce = lanes(q, AdhesionPerSpecies ? &PairParameters::adhesionForceMax
                                                : &PairParameters::adhesionForcePerRadius);
    adhesionStiffness = lanes(q, &PairParameters::adhesionStiffness);
  }
};

// TangentialSpring::advance with Luding's rule (dashpotInSpring), lane by lane; `released` gets
// the change of the stored energy subtracted from 0.
struct SpringStep {
  V3 force, spring;
  V released;
};
DPM_AVX2 inline SpringStep advanceSpring(V stiffness, V damping, V friction, V repulsive, const V3& normal,
                                         const V3& velocity, const V3& dashpotVelocity, V dt, V3 spring,
                                         V storedBefore) {
  spring = spring - dot(normal, spring) * normal;
  spring = spring + dt * velocity;
  V3 f = negate(stiffness) * spring - damping * dashpotVelocity;
  const V limit = friction * absolute(repulsive);
  const V f2 = dot(f, f);
  const V yields = compare<_CMP_GT_OQ>(f2, limit * limit);
  if (_mm256_movemask_pd(yields)) {
    const V3 truncated = (limit / _mm256_sqrt_pd(f2)) * f;
    spring = pick(yields, negate(truncated + damping * dashpotVelocity) / stiffness, spring);
    f = pick(yields, truncated, f);
  }
  const V storedAfter = splat(0.5) * stiffness * dot(spring, spring);
  return {f, spring, splat(0.0) - (storedAfter - storedBefore)};
}

// What one group of up to 4 pairs gives, lane by lane, for the pair-by-pair sums.
struct GroupResponse {
  double force[3][4], nonConservative[3][4], damping[3][4], torqueI[3][4], torqueJ[3][4], rollingTorque[3][4];
  double dissipated[4], dissipatedRolling[4], overlap[4];
  int acts;  // bit l: lane l interacts
};

// (Freeze: the springs of lanes in the adhesion range without overlap are kept, else released.
// Predicted: the dashpots see the particles' predicted velocities, DashpotVelocity::predicted.)
template <bool Sliding, bool Rolling, bool Adhesion, bool AdhesionPerSpecies, bool Freeze, bool Predicted>
struct LinearPairPass {
  static constexpr bool torques = Sliding || Rolling, history = Sliding || Rolling;
  ParticleStore& p;
  const NeighbourList& nl;
  const PairSprings& springs;
  const PeriodicBox& box;
  double dt;

  // f_max lane by lane
  DPM_AVX2 static V maximumForce(const LaneParameters<AdhesionPerSpecies>& lp, V reff) {
    if constexpr (AdhesionPerSpecies) return (void)reff, lp.adhesionForce;
    else return lp.adhesionForce * reff;
  }

  double* spring(std::uint32_t k, std::size_t offset) const { return springs.history + k * springs.stride + offset; }

  // Responses of pairs k[0..3] = (i[l], j[l]) (lanes past `count` repeat the last pair and are not
  // written), with their springs advanced in place.
  DPM_AVX2 void respond(const std::uint32_t i[4], const std::uint32_t k[4], const std::uint32_t j[4], int count,
                        const PairParameters* const q[4], LaneParameters<AdhesionPerSpecies>& lp,
                        const PairParameters*& lpFor,
                        GroupResponse& out) const {
    const double* position = reinterpret_cast<const double*>(p.position.data());
    const double* velocity = reinterpret_cast<const double*>(p.velocity.data());
    const double* spin = reinterpret_cast<const double*>(p.angularVelocity.data());
    const double* at[4];
    if (q[0] != lpFor || q[1] != lpFor || q[2] != lpFor || q[3] != lpFor) {
      lp.set(q);
      lpFor = (q[0] == q[1] && q[0] == q[2] && q[0] == q[3]) ? q[0] : nullptr;
    }
    const double* radius = p.radius.data();
    const V ri = _mm256_setr_pd(radius[i[0]], radius[i[1]], radius[i[2]], radius[i[3]]),
            rj = _mm256_setr_pd(radius[j[0]], radius[j[1]], radius[j[2]], radius[j[3]]);
    const V sumR = ri + rj;
    const V reff = ri * rj / sumR;
    for (int l = 0; l < 4; ++l) at[l] = position + 3 * std::size_t(i[l]);
    V3 r = gather(at);
    for (int l = 0; l < 4; ++l) at[l] = position + 3 * std::size_t(j[l]);
    r = r - gather(at);
    const std::uint8_t* image = nl.image.data();
    if (image[k[0]] != PeriodicBox::noShift || image[k[1]] != PeriodicBox::noShift ||
        image[k[2]] != PeriodicBox::noShift || image[k[3]] != PeriodicBox::noShift) {
      for (int l = 0; l < 4; ++l) at[l] = box.shift(image[k[l]]).data();
      r = r - gather(at);  // (subtracting the zero shift changes no bit)
    }
    const V d2 = dot(r, r);
    V reach = sumR;
    if constexpr (Adhesion) reach = sumR + maximumForce(lp, reff) / lp.adhesionStiffness;
    const V acts = compare<_CMP_NGE_UQ>(d2, reach * reach);
    out.acts = _mm256_movemask_pd(acts) & ((1 << count) - 1);

    // the springs as they were, and the energy a release gives back
    V3 slidingSpring{}, rollingSpring{};
    V slidingBefore = splat(0.0), rollingBefore = splat(0.0), releasedEnergy = splat(0.0);
    if constexpr (Sliding) {
      for (int l = 0; l < 4; ++l) at[l] = spring(k[l], springs.slidingOffset);
      slidingSpring = gather(at);
      slidingBefore = splat(0.5) * lp.slidingStiffness * dot(slidingSpring, slidingSpring);
      releasedEnergy = releasedEnergy + slidingBefore;
    }
    if constexpr (Rolling) {
      for (int l = 0; l < 4; ++l) at[l] = spring(k[l], springs.rollingOffset);
      rollingSpring = gather(at);
      rollingBefore = splat(0.5) * lp.rollingStiffness * dot(rollingSpring, rollingSpring);
      releasedEnergy = releasedEnergy + rollingBefore;
    }
    V dissipated = releasedEnergy, dissipatedRolling = rollingBefore;
    const V zero = splat(0.0);
    const V3 zero3{zero, zero, zero};
    V3 newSliding = zero3, newRolling = zero3;

    if (out.acts) {
      const V d = _mm256_sqrt_pd(d2);
      const V3 n = r / d;
      const V overlap = sumR - d;
      for (int l = 0; l < 4; ++l) at[l] = velocity + 3 * std::size_t(i[l]);
      V3 vrel = gather(at);
      for (int l = 0; l < 4; ++l) at[l] = velocity + 3 * std::size_t(j[l]);
      vrel = vrel - gather(at);
      V rate = negate(dot(vrel, n));
      V3 predictedVrel{};  // with predicted dashpots: the relative velocity they see
      if constexpr (Predicted) {
        const double* predicted = reinterpret_cast<const double*>(p.predictedVelocity.data());
        for (int l = 0; l < 4; ++l) at[l] = predicted + 3 * std::size_t(i[l]);
        predictedVrel = gather(at);
        for (int l = 0; l < 4; ++l) at[l] = predicted + 3 * std::size_t(j[l]);
        predictedVrel = predictedVrel - gather(at);
        rate = negate(dot(predictedVrel, n));
      }
      // normal: the spring-dashpot while overlapping, the adhesion
      const V touching = compare<_CMP_GT_OQ>(overlap, zero);
      const V damping = pick(touching, lp.normalDamping * rate, zero);
      const V repulsive = pick(touching, lp.normalStiffness * overlap + damping, zero);
      V normalForce = repulsive;
      if constexpr (Adhesion) {
        const V fmax = maximumForce(lp, reff);
        const V falling = negate(fmax + lp.adhesionStiffness * overlap);
        const V adhesive = pick(compare<_CMP_GE_OQ>(overlap, zero), negate(fmax),
                                pick(compare<_CMP_LT_OQ>(falling, zero), falling, zero));
        normalForce = repulsive + adhesive;
      }
      V3 force = normalForce * n;
      const V3 dampingForce = damping * n;
      V3 nonConservative = dampingForce, torqueI = zero3, torqueJ = zero3, rollingTorque = zero3;
      V contactDissipated = zero, contactRolling = zero;
      if constexpr (torques) {
        // friction where the pair overlaps; in the adhesion range alone the springs are released,
        // or kept as they were (frozen)
        const V frictional = _mm256_and_pd(acts, compare<_CMP_NLE_UQ>(overlap, zero));
        V frozen = zero;
        if constexpr (Freeze) frozen = _mm256_andnot_pd(frictional, acts);
        const V armI = ri - splat(0.5) * overlap, armJ = rj - splat(0.5) * overlap;
        for (int l = 0; l < 4; ++l) at[l] = spin + 3 * std::size_t(i[l]);
        const V3 wi = gather(at);
        for (int l = 0; l < 4; ++l) at[l] = spin + 3 * std::size_t(j[l]);
        const V3 wj = gather(at);
        V3 predictedWi{}, predictedWj{};
        if constexpr (Predicted) {
          const double* predicted = reinterpret_cast<const double*>(p.predictedAngularVelocity.data());
          for (int l = 0; l < 4; ++l) at[l] = predicted + 3 * std::size_t(i[l]);
          predictedWi = gather(at);
          for (int l = 0; l < 4; ++l) at[l] = predicted + 3 * std::size_t(j[l]);
          predictedWj = gather(at);
        }
        const V dtLanes = splat(dt);
        if constexpr (Sliding) {
          const V3 contactVelocity = vrel - cross(armI * wi + armJ * wj, n);
          const V3 tangential = contactVelocity - dot(n, contactVelocity) * n;
          SpringStep s;
          if constexpr (Predicted) {
            const V3 v = predictedVrel - cross(armI * predictedWi + armJ * predictedWj, n);
            s = advanceSpring(lp.slidingStiffness, lp.slidingDamping, lp.slidingFriction, repulsive, n, tangential,
                              v - dot(n, v) * n, dtLanes, slidingSpring, slidingBefore);
          } else {
            s = advanceSpring(lp.slidingStiffness, lp.slidingDamping, lp.slidingFriction, repulsive, n, tangential,
                              tangential, dtLanes, slidingSpring, slidingBefore);
          }
          contactDissipated = s.released;
          force = force + s.force;
          nonConservative = nonConservative + s.force;
          const V3 nxf = cross(n, s.force);
          torqueI = zero3 - armI * nxf;
          torqueJ = zero3 - armJ * nxf;
          newSliding = keep(frictional, s.spring);
          if constexpr (Freeze) newSliding = pick(frozen, slidingSpring, newSliding);
        }
        if constexpr (Rolling) {
          const V arm = splat(2.0) * reff;
          const V3 rollingVelocity = arm * cross(wi - wj, n);
          SpringStep s;
          if constexpr (Predicted)
            s = advanceSpring(lp.rollingStiffness, lp.rollingDamping, lp.rollingFriction, repulsive, n,
                              rollingVelocity, arm * cross(predictedWi - predictedWj, n), dtLanes, rollingSpring,
                              rollingBefore);
          else
            s = advanceSpring(lp.rollingStiffness, lp.rollingDamping, lp.rollingFriction, repulsive, n,
                              rollingVelocity, rollingVelocity, dtLanes, rollingSpring, rollingBefore);
          contactDissipated = contactDissipated + s.released;
          contactRolling = zero + s.released;
          const V3 torque = arm * cross(n, s.force);
          torqueI = torqueI + torque;
          torqueJ = torqueJ - torque;
          rollingTorque = zero3 + torque;
          newRolling = keep(frictional, s.spring);
          if constexpr (Freeze) newRolling = pick(frozen, rollingSpring, newRolling);
        }
        force = pick(frictional, force, normalForce * n);
        nonConservative = pick(frictional, nonConservative, dampingForce);
        torqueI = keep(frictional, torqueI);
        torqueJ = keep(frictional, torqueJ);
        rollingTorque = keep(frictional, rollingTorque);
        if constexpr (Freeze) {  // a frozen spring releases nothing
          dissipated = _mm256_andnot_pd(frozen, dissipated);
          dissipatedRolling = _mm256_andnot_pd(frozen, dissipatedRolling);
        }
        dissipated = pick(frictional, contactDissipated, dissipated);
        dissipatedRolling = pick(frictional, contactRolling, dissipatedRolling);
      }
      store(force, out.force);
      store(nonConservative, out.nonConservative);
      store(dampingForce, out.damping);
      if constexpr (torques) {
        store(torqueI, out.torqueI);
        store(torqueJ, out.torqueJ);
        store(rollingTorque, out.rollingTorque);
      }
      _mm256_storeu_pd(out.overlap, overlap);
    }
    _mm256_storeu_pd(out.dissipated, dissipated);
    _mm256_storeu_pd(out.dissipatedRolling, dissipatedRolling);
    if constexpr (Sliding) putSprings(newSliding, k, count, springs.slidingOffset);
    if constexpr (Rolling) putSprings(newRolling, k, count, springs.rollingOffset);
  }

  // The springs of lanes [0, count) back into the history.
  DPM_AVX2 void putSprings(const V3& v, const std::uint32_t k[4], int count, std::size_t offset) const {
    double s[3][4];
    store(v, s);
    for (int l = 0; l < count; ++l) {
      double* to = spring(k[l], offset);
      to[0] = s[0][l], to[1] = s[1][l], to[2] = s[2][l];
    }
  }

  // The sums of one slot's own pairs, added to its particle once they are complete.
  struct SlotSums {
    double f[3], fnc[3], fd[3], t[3], tr[3], d, dr;
    void clear() {
      for (int c = 0; c < 3; ++c) f[c] = fnc[c] = fd[c] = t[c] = tr[c] = 0.0;
      d = dr = 0.0;
    }
  };
  DPM_AVX2 void addSums(std::size_t i, const SlotSums& s, Dissipation& dissipation) const {
    double* force = reinterpret_cast<double*>(p.force.data()) + 3 * i;
    double* nonConservative = reinterpret_cast<double*>(p.nonConservativeForce.data()) + 3 * i;
    double* damping = reinterpret_cast<double*>(p.dampingForce.data()) + 3 * i;
    double* torque = reinterpret_cast<double*>(p.torque.data()) + 3 * i;
    double* rollingTorque = reinterpret_cast<double*>(p.rollingTorque.data()) + 3 * i;
    for (int c = 0; c < 3; ++c) {
      force[c] += s.f[c];
      nonConservative[c] += s.fnc[c];
      damping[c] += s.fd[c];
      if constexpr (torques) torque[c] += s.t[c];
      if constexpr (Rolling) rollingTorque[c] += s.tr[c];
    }
    dissipation.total[i] += s.d;
    dissipation.rolling[i] += s.dr;
  }

  // The pairs of slots [firstSlot, lastSlot) in list order, 4 at a time (a group may span
  // slots), summed pair by pair as addPairForces does: each slot's own sums are added to it after
  // its last pair, and a slot without pairs gets its zero sums, as there.
  DPM_AVX2 void slots(std::size_t firstSlot, std::size_t lastSlot, const PairParameters* pairs, std::size_t ns,
                      PairPassScratch& scratch, Dissipation& dissipation, ForceTally& tally) const {
    double* force = reinterpret_cast<double*>(p.force.data());
    double* nonConservative = reinterpret_cast<double*>(p.nonConservativeForce.data());
    double* damping = reinterpret_cast<double*>(p.dampingForce.data());
    double* torque = reinterpret_cast<double*>(p.torque.data());
    double* rollingTorque = reinterpret_cast<double*>(p.rollingTorque.data());
    const std::uint32_t* start = nl.start.data();
    LaneParameters<AdhesionPerSpecies> lp{};
    const PairParameters* lpFor = nullptr;
    SlotSums sums;
    sums.clear();
    std::size_t current = firstSlot, owner = firstSlot;
    const std::uint32_t end = start[lastSlot];
    GroupResponse g;
    for (std::uint32_t k0 = start[firstSlot]; k0 < end; k0 += 4) {
      const int count = int(std::min<std::uint32_t>(4, end - k0));
      std::uint32_t k[4], i[4], j[4];
      const PairParameters* q[4];
      for (int l = 0; l < 4; ++l) {
        k[l] = k0 + std::uint32_t(std::min(l, count - 1));
        while (start[owner + 1] <= k[l]) ++owner;
        i[l] = std::uint32_t(owner);
        j[l] = nl.partner[k[l]];
        q[l] = pairs + p.species[owner] * ns + p.species[j[l]];
      }
      respond(i, k, j, count, q, lp, lpFor, g);
      for (int l = 0; l < count; ++l) {
        for (; current < i[l]; ++current) {
          addSums(current, sums, dissipation);
          sums.clear();
        }
        const bool acts = (g.acts >> l) & 1;
        if (acts || history) {
          sums.d += g.dissipated[l];
          if (acts || Rolling) sums.dr += g.dissipatedRolling[l];
        }
        if (acts) detail::noteOverlap(g.overlap[l], std::min(p.radius[current], p.radius[j[l]]),
                                      std::uint32_t(current), j[l], false, tally);
        const std::uint32_t crossingStart = nl.crossingStart[current];
        if (k[l] < crossingStart) {  // the partner's sums belong to this thread
          if (!acts) continue;
          const std::size_t b = 3 * std::size_t(j[l]);
          for (int c = 0; c < 3; ++c) {
            force[b + c] -= g.force[c][l];
            nonConservative[b + c] -= g.nonConservative[c][l];
            damping[b + c] -= g.damping[c][l];
            if constexpr (torques) torque[b + c] += g.torqueJ[c][l];
            if constexpr (Rolling) rollingTorque[b + c] -= g.rollingTorque[c][l];
          }
        } else {  // its share is kept for later
          PartnerShare& share = scratch.shares[nl.crossingBase[current] + (k[l] - crossingStart)];
          if (!acts) {
            share.force.setZero();
            share.nonConservative.setZero();
            share.damping.setZero();
            if constexpr (torques) {
              share.torque.setZero();
              share.rollingTorque.setZero();
            }
            continue;
          }
          for (int c = 0; c < 3; ++c) {
            share.force[c] = -g.force[c][l];
            share.nonConservative[c] = -g.nonConservative[c][l];
            share.damping[c] = -g.damping[c][l];
            if constexpr (torques) {
              share.torque[c] = g.torqueJ[c][l];
              share.rollingTorque[c] = Rolling ? -g.rollingTorque[c][l] : 0.0;
            }
          }
        }
        for (int c = 0; c < 3; ++c) {
          sums.f[c] += g.force[c][l];
          sums.fnc[c] += g.nonConservative[c][l];
          sums.fd[c] += g.damping[c][l];
          if constexpr (torques) sums.t[c] += g.torqueI[c][l];
          if constexpr (Rolling) sums.tr[c] += g.rollingTorque[c][l];
        }
      }
    }
    for (; current < lastSlot; ++current) {
      addSums(current, sums, dissipation);
      sums.clear();
    }
  }
};

}  // namespace

template <bool Sliding, bool Rolling, bool Adhesion, bool AdhesionPerSpecies>
void addLinearPairForcesAvx2(ParticleStore& p, const NeighbourList& nl, const PairSprings& springs,
                             const SpeciesTable& table, const PeriodicBox& box, double dt, bool freezeRangeSprings,
                             bool predictedDashpots, Dissipation& dissipation, ForceTally& tally,
                             PairPassScratch& scratch, ThreadPool& pool) {
  const std::size_t n = p.size(), ns = table.size(), blockSize = nl.blockSize();
  const PairParameters* pairs = table.pairData();
  sizeBuffer(scratch.shares, nl.crossingPairs());
  scratch.tallies.assign(std::size_t(pool.size()), tally);
  auto run = [&](auto freeze, auto predicted) {
    const LinearPairPass<Sliding, Rolling, Adhesion, AdhesionPerSpecies, decltype(freeze)::value,
                         decltype(predicted)::value>
        pass{p, nl, springs, box, dt};
    pool.parallelFor(nl.blocks(), 1, [&](std::size_t firstBlock, std::size_t lastBlock, int worker) {
      const std::size_t firstSlot = std::min(n, firstBlock * blockSize), lastSlot = std::min(n, lastBlock * blockSize);
      pass.slots(firstSlot, lastSlot, pairs, ns, scratch, dissipation, scratch.tallies[std::size_t(worker)]);
    });
  };
  auto withDashpots = [&](auto freeze) {
    if (predictedDashpots) run(freeze, std::true_type{});
    else run(freeze, std::false_type{});
  };
  // the frozen springs compiled in only where there are springs and a range to freeze them in
  if constexpr (Adhesion && (Sliding || Rolling)) {
    if (freezeRangeSprings) withDashpots(std::true_type{});
    else withDashpots(std::false_type{});
  } else {
    (void)freezeRangeSprings, withDashpots(std::false_type{});
  }
  for (const ForceTally& t : scratch.tallies) tally.merge(t);
}

#define DPM_LINEAR_PAIR_PASS(S, R, A, PS)                                                                          \
  template void addLinearPairForcesAvx2<S, R, A, PS>(ParticleStore&, const NeighbourList&, const PairSprings&,     \
                                                     const SpeciesTable&, const PeriodicBox&, double, bool, bool,  \
                                                     Dissipation&, ForceTally&, PairPassScratch&, ThreadPool&);
#define DPM_LINEAR_PAIR_PASSES(S, R)          \
  DPM_LINEAR_PAIR_PASS(S, R, false, false)    \
  DPM_LINEAR_PAIR_PASS(S, R, true, false)     \
  DPM_LINEAR_PAIR_PASS(S, R, true, true)
DPM_LINEAR_PAIR_PASSES(false, false)
DPM_LINEAR_PAIR_PASSES(false, true)
DPM_LINEAR_PAIR_PASSES(true, false)
DPM_LINEAR_PAIR_PASSES(true, true)
#undef DPM_LINEAR_PAIR_PASSES
#undef DPM_LINEAR_PAIR_PASS

}  // namespace dpm
#endif
