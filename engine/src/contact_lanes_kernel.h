#pragma once
// The lane kernels, for one instruction set. Included by one source per instruction set, each
// compiled for it. Every expression mirrors one in ImpulseSolver::solveConstraint, solveCentre,
// normalTarget, solveFriction and warmStartConstraint, grouped as C++ groups the scalar one, so
// that the lanes round exactly as the scalar pass does; a comment names the scalar line where the
// mirror is not plain.

#include <cstddef>
#include <utility>
#include <xsimd/xsimd.hpp>

#include "contact_lanes.h"

// The kernels are one function each: a call per gather or scatter costs as much as the work.
#if defined(__GNUC__)
#define TUMBLE_LANES_INLINE inline __attribute__((always_inline))
#else
#define TUMBLE_LANES_INLINE inline
#endif

namespace tumble::detail::lanes {

template <class B>
struct V3 {
  B x, y, z;
};

template <class B>
TUMBLE_LANES_INLINE V3<B> load(const LaneVec& v, std::size_t first) {
  return {B::load_aligned(v.x.lane + first), B::load_aligned(v.y.lane + first),
          B::load_aligned(v.z.lane + first)};
}
template <class B>
TUMBLE_LANES_INLINE B load(const LaneScalar& s, std::size_t first) {
  return B::load_aligned(s.lane + first);
}
// Two 3-vectors from each lane's six doubles.
template <class B>
struct Six {
  V3<B> first, second;
};

// Doubles `at` and `at + 1` of every lane's six, as two registers: the first of the pair in
// every lane, and the second. Each lane's pair is one 128-bit load into one half of a register
// (lanes 0 and 2 share one register, 1 and 3 the other), and interleaving the two registers
// within their halves sorts firsts from seconds. That is half the loads of building registers
// value by value, and where scatterSix wrote the velocities, each load reads exactly what one of
// its stores wrote, which the processor forwards without waiting for the store.
template <class B>
TUMBLE_LANES_INLINE std::pair<B, B> gatherPair(const double* const* from, std::size_t first,
                                               std::size_t at) {
  B even, odd;
#if XSIMD_WITH_AVX
  if constexpr (B::size == 4) {
    even = _mm256_loadu2_m128d(from[first + 2] + at, from[first] + at);
    odd = _mm256_loadu2_m128d(from[first + 3] + at, from[first + 1] + at);
  } else
#endif
  {
    even = B::load_unaligned(from[first] + at);
    odd = B::load_unaligned(from[first + 1] + at);
  }
  return {xsimd::zip_lo(even, odd), xsimd::zip_hi(even, odd)};
}

// Each lane's six doubles, in registers. Every width the kernels are built for is two lanes or
// four on AVX (kLanes is four), which gatherPair reads.
template <class B>
TUMBLE_LANES_INLINE Six<B> gatherSix(const double* const* from, std::size_t first) {
  static_assert(B::size == 2 || (XSIMD_WITH_AVX && B::size == 4));
  const auto [x, y] = gatherPair<B>(from, first, 0);
  const auto [z, xx] = gatherPair<B>(from, first, 2);
  const auto [yy, zz] = gatherPair<B>(from, first, 4);
  return {{x, y, z}, {xx, yy, zz}};
}

// Back to the lanes in use whose `dynamic` is set: the others are not written.
template <class B>
TUMBLE_LANES_INLINE void scatterSix(const Six<B>& six, double* const* to, const LaneScalar& dynamic,
                                    std::size_t first, std::size_t lanes) {
  const auto written = [&](std::size_t lane) {
    return first + lane < lanes && dynamic.lane[first + lane] != 0.0;
  };
  // gatherPair backwards: interleaving each pair's first and second doubles gives the pair of
  // lanes 0 and 2 in one register's halves and of lanes 1 and 3 in the other's.
  const B pairs[3][2] = {
      {xsimd::zip_lo(six.first.x, six.first.y), xsimd::zip_hi(six.first.x, six.first.y)},
      {xsimd::zip_lo(six.first.z, six.second.x), xsimd::zip_hi(six.first.z, six.second.x)},
      {xsimd::zip_lo(six.second.y, six.second.z), xsimd::zip_hi(six.second.y, six.second.z)}};
  for (std::size_t lane = 0; lane < B::size; ++lane) {
    if (!written(lane)) continue;
    double* body = to[first + lane];
    for (std::size_t k = 0; k < 3; ++k) {
      const B& pair = pairs[k][lane & 1];
#if XSIMD_WITH_AVX
      if constexpr (B::size == 4) {
        _mm_storeu_pd(body + 2 * k,
                      lane < 2 ? _mm256_castpd256_pd128(pair) : _mm256_extractf128_pd(pair, 1));
        continue;
      }
#endif
      pair.store_unaligned(body + 2 * k);
    }
  }
}

// Eigen's dot of two 3-vectors: (x x' + y y') + z z'.
template <class B>
TUMBLE_LANES_INLINE B dot(const V3<B>& a, const V3<B>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class B>
TUMBLE_LANES_INLINE V3<B> operator-(const V3<B>& a, const V3<B>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class B>
TUMBLE_LANES_INLINE V3<B> operator*(const B& s, const V3<B>& v) {
  return {s * v.x, s * v.y, s * v.z};
}
template <class B>
TUMBLE_LANES_INLINE V3<B> operator+(const V3<B>& a, const V3<B>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
// Where `mask` is set, `to` becomes `value`; elsewhere it keeps its bits (a signed zero too).
template <class B>
TUMBLE_LANES_INLINE void assignWhere(const typename B::batch_bool_type& mask, V3<B>& to,
                                     const V3<B>& value) {
  to = {xsimd::select(mask, value.x, to.x), xsimd::select(mask, value.y, to.y),
        xsimd::select(mask, value.z, to.z)};
}
// std::max(a, b), which returns a unless b is greater (on a tie, and when either is a NaN).
template <class B>
TUMBLE_LANES_INLINE B maxOf(const B& a, const B& b) {
  return xsimd::select(a < b, b, a);
}

// The velocities of each lane's two bodies, in registers for the whole batch. A body that is not
// dynamic is never written by the scalar pass, so its lanes keep their bits, a signed zero too.
template <class B>
struct Lanes {
  using Mask = typename B::batch_bool_type;
  V3<B> linearA, angularA, linearB, angularB;
  Mask movesA, movesB;  // dynamic: the scalar pass writes only those

  // a.linearVelocity_ -= (a.inverseMass() * impulse) * direction, and so on, in the lanes of
  // `where`.
  TUMBLE_LANES_INLINE void applyRow(const Mask& where, const V3<B>& direction,
                                    const V3<B>& angularRowA, const V3<B>& angularRowB,
                                    const B& inverseMassA, const B& inverseMassB,
                                    const B& impulse) {
    assignWhere(where && movesA, linearA, linearA - (inverseMassA * impulse) * direction);
    assignWhere(where && movesA, angularA, angularA - impulse * angularRowA);
    assignWhere(where && movesB, linearB, linearB + (inverseMassB * impulse) * direction);
    assignWhere(where && movesB, angularB, angularB + impulse * angularRowB);
  }
  TUMBLE_LANES_INLINE B rowVelocity(const V3<B>& direction, const V3<B>& crossA,
                                    const V3<B>& crossB) const {
    return dot(direction, linearB - linearA) + dot(crossB, angularB) - dot(crossA, angularA);
  }

  /// The bodies of lanes first to first + B::size of `batch`.
  TUMBLE_LANES_INLINE static Lanes gather(const LaneBatch& batch, std::size_t first) {
    const B zero(0.0);
    const Six<B> a = gatherSix<B>(batch.velocityA, first);
    const Six<B> b = gatherSix<B>(batch.velocityB, first);
    return {a.first,
            a.second,
            b.first,
            b.second,
            load<B>(batch.dynamicA, first) != zero,
            load<B>(batch.dynamicB, first) != zero};
  }
  TUMBLE_LANES_INLINE void scatter(const LaneBatch& batch, std::size_t first) const {
    scatterSix<B>({linearA, angularA}, batch.velocityA, batch.dynamicA, first, batch.lanes);
    scatterSix<B>({linearB, angularB}, batch.velocityB, batch.dynamicB, first, batch.lanes);
  }
};

template <class A>
void solveBatch(const LaneBatch& batch, LanePoint* points, const LanePass& pass) {
  using B = xsimd::batch<double, A>;
  using Mask = typename B::batch_bool_type;
  constexpr std::size_t width = B::size;
  static_assert(kLanes % width == 0);
  const std::size_t pointCount = batch.pointCount;
  const B zero(0.0), one(1.0);
  const B inverseH(pass.inverseH), lowestBias(-pass.maxPushVelocity);
  const Mask all = zero == zero;
  for (std::size_t first = 0; first < batch.lanes; first += width) {
    Lanes<B> v = Lanes<B>::gather(batch, first);
    const Six<B> motionA = gatherSix<B>(batch.motionA, first);
    const Six<B> motionB = gatherSix<B>(batch.motionB, first);
    const V3<B>& turnA = motionA.second;
    const V3<B>& turnB = motionB.second;
    const V3<B> normal = load<B>(batch.normal, first);
    // motionSincePrepare: (b.shift - a.shift).dot(c.normal)
    const B normalShift = dot(motionB.first - motionA.first, normal);
    const B inverseMassA = load<B>(batch.inverseMassA, first);
    const B inverseMassB = load<B>(batch.inverseMassB, first);
    const B splitDepth = load<B>(batch.splitDepth, first);
    // currentSeparation: separationAtPrepare + m.normalShift + m.turnB . crossB - m.turnA . crossA
    const auto separationOf = [&](const LaneRow& row, const B& atPrepare) {
      return atPrepare + normalShift + dot(turnB, load<B>(row.crossB, first)) -
             dot(turnA, load<B>(row.crossA, first));
    };
    // normalTarget, soft step: speculative, held, or pushed softly.
    struct NormalTarget {
      B bias, massScale, impulseScale;
    };
    const auto targetOf = [&](const B& separation, const B& biasRate, const B& massScale,
                              const B& impulseScale) {
      const Mask speculative = separation > zero;
      const Mask held = pass.useBias ? Mask(-separation > splitDepth) : all;
      const Mask plain = speculative || held;
      return NormalTarget{
          xsimd::select(speculative, separation * inverseH,
                        xsimd::select(held, zero, maxOf(biasRate * separation, lowestBias))),
          xsimd::select(plain, one, massScale), xsimd::select(plain, zero, impulseScale)};
    };
    B normalImpulse[kMaxLanePoints], tangentImpulse0[kMaxLanePoints],
        tangentImpulse1[kMaxLanePoints];
    for (std::size_t i = 0; i < pointCount; ++i) {
      normalImpulse[i] = load<B>(points[i].normalImpulse, first);
      tangentImpulse0[i] = load<B>(points[i].tangentImpulse0, first);
      tangentImpulse1[i] = load<B>(points[i].tangentImpulse1, first);
    }

    if (pointCount > 1) {  // solveCentre
      const LaneRow& row = batch.centreRow;
      const B separation = separationOf(row, load<B>(batch.centreSeparation, first));
      B accumulated = zero;
      for (std::size_t i = 0; i < pointCount; ++i) accumulated = accumulated + normalImpulse[i];
      const NormalTarget target =
          targetOf(separation, load<B>(batch.centreBiasRate, first),
                   load<B>(batch.centreMassScale, first), load<B>(batch.centreImpulseScale, first));
      const B vn = v.rowVelocity(normal, load<B>(row.crossA, first), load<B>(row.crossB, first));
      const B impulse = -load<B>(batch.centreMass, first) * target.massScale * (vn + target.bias) -
                        target.impulseScale * accumulated;
      // impulse / double(c.pointCount); a halving or quartering is exact, so a multiplication
      // gives its bits without a division's latency.
      const B share = pointCount == 2   ? impulse * B(0.5)
                      : pointCount == 4 ? impulse * B(0.25)
                                        : impulse / B(double(pointCount));
      Mask pulls = zero != zero;
      for (std::size_t i = 0; i < pointCount; ++i)
        pulls = pulls || (normalImpulse[i] + share < zero);
      const Mask pushes = !pulls;
      for (std::size_t i = 0; i < pointCount; ++i)
        normalImpulse[i] = xsimd::select(pushes, normalImpulse[i] + share, normalImpulse[i]);
      v.applyRow(pushes, normal, load<B>(row.angularA, first), load<B>(row.angularB, first),
                 inverseMassA, inverseMassB, impulse);
    }

    for (std::size_t k = 0; k < pointCount; ++k) {  // the normal rows
      const std::size_t i = pass.backwardsPoints ? pointCount - 1 - k : k;
      const LanePoint& p = points[i];
      const LaneRow& row = p.rows[0];
      const B separation = separationOf(row, load<B>(p.separation, first));
      const NormalTarget target =
          targetOf(separation, load<B>(p.biasRate, first), load<B>(p.massScale, first),
                   load<B>(p.impulseScale, first));
      const B vn = v.rowVelocity(normal, load<B>(row.crossA, first), load<B>(row.crossB, first));
      B impulse = -load<B>(p.normalMass, first) * target.massScale * (vn + target.bias) -
                  target.impulseScale * normalImpulse[i];
      const B accumulated = maxOf(normalImpulse[i] + impulse, zero);
      impulse = accumulated - normalImpulse[i];
      normalImpulse[i] = accumulated;
      v.applyRow(all, normal, load<B>(row.angularA, first), load<B>(row.angularB, first),
                 inverseMassA, inverseMassB, impulse);
    }

    const V3<B> tangent0 = load<B>(batch.tangent0, first);
    const V3<B> tangent1 = load<B>(batch.tangent1, first);
    const B friction = load<B>(batch.friction, first);
    for (std::size_t i = 0; i < pointCount; ++i) {  // solveFriction
      const LanePoint& p = points[i];
      const LaneRow& firstRow = p.rows[1];
      const LaneRow& secondRow = p.rows[2];
      const B bound = friction * normalImpulse[i];
      const V3<B> linear = v.linearB - v.linearA;
      const B slip0 = dot(tangent0, linear) + dot(load<B>(firstRow.crossB, first), v.angularB) -
                      dot(load<B>(firstRow.crossA, first), v.angularA);
      const B slip1 = dot(tangent1, linear) + dot(load<B>(secondRow.crossB, first), v.angularB) -
                      dot(load<B>(secondRow.crossA, first), v.angularA);
      const B frictionMass = load<B>(p.frictionMass, first);
      B speed0 = slip0, speed1 = slip1;
      if (pass.useBias) {  // anchored: the soft step's biased pass
        speed0 = slip0 + load<B>(p.anchorSpeed0, first);
        speed1 = slip1 + load<B>(p.anchorSpeed1, first);
      }
      const B wanted0 = tangentImpulse0[i] - frictionMass * speed0;
      const B wanted1 = tangentImpulse1[i] - frictionMass * speed1;
      const B lengthSq = wanted0 * wanted0 + wanted1 * wanted1;
      // The root and the division only where a lane slides: a sticking point, the common case,
      // would otherwise wait on both, and every later row of the batch on it.
      const Mask slides = lengthSq > bound * bound;
      B scale = one;
      if (xsimd::any(slides))
        scale =
            xsimd::select(slides, xsimd::select(bound > zero, bound / xsimd::sqrt(lengthSq), zero),
                          one);
      const B delta0 = scale * wanted0 - tangentImpulse0[i];
      const B delta1 = scale * wanted1 - tangentImpulse1[i];
      tangentImpulse0[i] = tangentImpulse0[i] + delta0;
      tangentImpulse1[i] = tangentImpulse1[i] + delta1;
      const V3<B> impulse = delta0 * tangent0 + delta1 * tangent1;
      // a.linearVelocity_ -= a.inverseMass() * impulse;
      // a.angularVelocity_ -= delta[0] * first.angularA + delta[1] * second.angularA;
      assignWhere(v.movesA, v.linearA, v.linearA - inverseMassA * impulse);
      assignWhere(v.movesA, v.angularA,
                  v.angularA - (delta0 * load<B>(firstRow.angularA, first) +
                                delta1 * load<B>(secondRow.angularA, first)));
      assignWhere(v.movesB, v.linearB, v.linearB + inverseMassB * impulse);
      assignWhere(v.movesB, v.angularB,
                  v.angularB + (delta0 * load<B>(firstRow.angularB, first) +
                                delta1 * load<B>(secondRow.angularB, first)));
    }

    for (std::size_t i = 0; i < pointCount; ++i) {
      normalImpulse[i].store_aligned(points[i].normalImpulse.lane + first);
      tangentImpulse0[i].store_aligned(points[i].tangentImpulse0.lane + first);
      tangentImpulse1[i].store_aligned(points[i].tangentImpulse1.lane + first);
    }
    v.scatter(batch, first);
  }
}

// ImpulseSolver::warmStart for one batch. Its constraints have no spin or rolling impulse.
template <class A>
void warmStartBatch(const LaneBatch& batch, const LanePoint* points) {
  using B = xsimd::batch<double, A>;
  constexpr std::size_t width = B::size;
  for (std::size_t first = 0; first < batch.lanes; first += width) {
    Lanes<B> v = Lanes<B>::gather(batch, first);
    const V3<B> normal = load<B>(batch.normal, first);
    const V3<B> tangent0 = load<B>(batch.tangent0, first);
    const V3<B> tangent1 = load<B>(batch.tangent1, first);
    const B inverseMassA = load<B>(batch.inverseMassA, first);
    const B inverseMassB = load<B>(batch.inverseMassB, first);
    for (std::size_t i = 0; i < batch.pointCount; ++i) {
      const LanePoint& p = points[i];
      const B j0 = load<B>(p.normalImpulse, first);
      const B j1 = load<B>(p.tangentImpulse0, first);
      const B j2 = load<B>(p.tangentImpulse1, first);
      // impulse = j[0] * c.normal + j[1] * c.tangent[0] + j[2] * c.tangent[1]
      const V3<B> impulse = j0 * normal + j1 * tangent0 + j2 * tangent1;
      // a.linearVelocity_ -= a.inverseMass() * impulse;
      // a.angularVelocity_ -= j[0] * rows[0].angularA + j[1] * rows[1].angularA + ...
      assignWhere(v.movesA, v.linearA, v.linearA - inverseMassA * impulse);
      assignWhere(v.movesA, v.angularA,
                  v.angularA - (j0 * load<B>(p.rows[0].angularA, first) +
                                j1 * load<B>(p.rows[1].angularA, first) +
                                j2 * load<B>(p.rows[2].angularA, first)));
      assignWhere(v.movesB, v.linearB, v.linearB + inverseMassB * impulse);
      assignWhere(v.movesB, v.angularB,
                  v.angularB + (j0 * load<B>(p.rows[0].angularB, first) +
                                j1 * load<B>(p.rows[1].angularB, first) +
                                j2 * load<B>(p.rows[2].angularB, first)));
    }
    v.scatter(batch, first);
  }
}

template <class A>
LaneKernels kernelsFor() {
  return {&solveBatch<A>, &warmStartBatch<A>};
}

}  // namespace tumble::detail::lanes
