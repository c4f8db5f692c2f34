#include "manifold_match.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tumble::collision::detail {

void matchManifold(const Manifold& previous, Manifold& fresh, const CollisionSettings& settings) {
  std::uint32_t nextId = 0;
  for (const ContactPoint& p : previous.contacts()) {
    nextId = std::max(nextId, p.id + 1);
  }
  struct Candidate {
    double distanceSq;
    std::size_t fresh;
    std::size_t old;
  };
  std::array<Candidate, kMaxManifoldPoints * kMaxManifoldPoints> candidates{};
  std::size_t count = 0;
  if (previous.normal.dot(fresh.normal) >= std::cos(settings.matchAngle)) {
    const double limitSq = settings.matchDistance * settings.matchDistance;
    for (std::size_t i = 0; i < fresh.pointCount; ++i) {
      for (std::size_t j = 0; j < previous.pointCount; ++j) {
        const double dA = (fresh.points[i].localA - previous.points[j].localA).squaredNorm();
        const double dB = (fresh.points[i].localB - previous.points[j].localB).squaredNorm();
        if (dA <= limitSq && dB <= limitSq) {
          candidates[count++] = {dA + dB, i, j};
        }
      }
    }
  }
  // Closest pairs first, ties by index, so the assignment does not depend on point order luck.
  std::sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(count),
            [](const Candidate& x, const Candidate& y) {
              if (x.distanceSq != y.distanceSq) {
                return x.distanceSq < y.distanceSq;
              }
              return x.fresh != y.fresh ? x.fresh < y.fresh : x.old < y.old;
            });
  std::array<bool, kMaxManifoldPoints> freshTaken{};
  std::array<bool, kMaxManifoldPoints> oldTaken{};
  for (std::size_t k = 0; k < count; ++k) {
    const Candidate& c = candidates[k];
    if (freshTaken[c.fresh] || oldTaken[c.old]) {
      continue;
    }
    freshTaken[c.fresh] = true;
    oldTaken[c.old] = true;
    const ContactPoint& from = previous.points[c.old];
    ContactPoint& to = fresh.points[c.fresh];
    to.id = from.id;
    to.age = from.age + 1;
    to.normalImpulse = from.normalImpulse;
    const Vec3 friction =
        from.tangentImpulse[0] * previous.tangent1 + from.tangentImpulse[1] * previous.tangent2;
    to.tangentImpulse = {friction.dot(fresh.tangent1), friction.dot(fresh.tangent2)};
    const Vec3 drift = from.drift[0] * previous.tangent1 + from.drift[1] * previous.tangent2;
    to.drift = {drift.dot(fresh.tangent1), drift.dot(fresh.tangent2)};
  }
  for (std::size_t i = 0; i < fresh.pointCount; ++i) {
    if (!freshTaken[i]) {
      ContactPoint& p = fresh.points[i];
      p.id = nextId++;
      p.age = 0;
      p.normalImpulse = 0.0;
      p.tangentImpulse = {0.0, 0.0};
      p.drift = {0.0, 0.0};
    }
  }
}

}  // namespace tumble::collision::detail
