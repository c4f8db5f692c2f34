#pragma once
// Checks every manifold must pass, whatever the pair: finite, a unit normal, anchors on the
// surfaces, positions midway, and the same contact (mirrored) when the pair is swapped.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "geometry_oracle.h"
#include "tumble/collision/narrow_phase.h"

namespace tumble::collision::test {

// libccd's GJK/MPR stop at a tolerance of about 1e-6 on the support distance, so points FCL
// places (anything with a cone) can be that far off a surface; 1e-5 leaves a margin for the
// rotation round-off. Pairs FCL solves in closed form (spheres, boxes) pass at 1e-9 but are held
// to the same bound here; their tighter depth and normal checks are in the tests themselves.
inline constexpr double kSurfaceTolerance = 1e-5;

struct Expect {
  std::optional<Vec3> normal;  ///< A to B
  double normalTolerance = 1e-9;
  std::optional<double> depth;
  double depthTolerance = 1e-6;
  std::size_t minPoints = 1;
  std::size_t maxPoints = 4;
};

/// Whether two manifolds are the same to the bit in their frame and points: the normal, the
/// tangents, and each point's position, anchors and depth.
inline bool sameContactBits(const Manifold& x, const Manifold& y) {
  if (x.pointCount != y.pointCount || x.normal != y.normal || x.tangent1 != y.tangent1 ||
      x.tangent2 != y.tangent2) {
    return false;
  }
  for (std::size_t i = 0; i < x.pointCount; ++i) {
    const ContactPoint &p = x.points[i], &q = y.points[i];
    if (p.position != q.position || p.localA != q.localA || p.localB != q.localB ||
        p.depth != q.depth) {
      return false;
    }
  }
  return true;
}

inline void checkSane(const Manifold& m, const Shape& a, const Pose& pa, const Shape& b,
                      const Pose& pb, double margin) {
  ASSERT_TRUE(m.normal.allFinite());
  EXPECT_NEAR(m.normal.norm(), 1.0, 1e-12);
  EXPECT_NEAR(m.tangent1.norm(), 1.0, 1e-12);
  EXPECT_NEAR(m.tangent2.norm(), 1.0, 1e-12);
  EXPECT_NEAR(m.normal.dot(m.tangent1), 0.0, 1e-12);
  EXPECT_NEAR(m.normal.dot(m.tangent2), 0.0, 1e-12);
  ASSERT_GE(m.pointCount, 1u);
  ASSERT_LE(m.pointCount, kMaxManifoldPoints);
  for (const ContactPoint& p : m.contacts()) {
    ASSERT_TRUE(p.position.allFinite() && p.localA.allFinite() && p.localB.allFinite());
    ASSERT_TRUE(std::isfinite(p.depth));
    const Vec3 onA = pa.transformPoint(p.localA);
    const Vec3 onB = pb.transformPoint(p.localB);
    EXPECT_NEAR(signedDistance(a, pa, onA), 0.0, kSurfaceTolerance) << "anchor A off A's surface";
    EXPECT_NEAR(signedDistance(b, pb, onB), 0.0, kSurfaceTolerance) << "anchor B off B's surface";
    EXPECT_NEAR((onA - onB).dot(m.normal), p.depth, 1e-9);
    EXPECT_LT((0.5 * (onA + onB) - p.position).norm(), 1e-9);
    // Within the depth of both surfaces: the midpoint is at most |depth|/2 from each.
    const double half = std::abs(p.depth) / 2.0 + kSurfaceTolerance;
    EXPECT_LE(std::abs(signedDistance(a, pa, p.position)), half);
    EXPECT_LE(std::abs(signedDistance(b, pb, p.position)), half);
    EXPECT_GE(p.depth, -margin - 1e-9);
  }
}

inline Manifold checkOneOrder(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb,
                              const Expect& e, double margin) {
  const std::optional<Manifold> m = collide(a, pa, b, pb, margin);
  EXPECT_TRUE(m.has_value()) << "no contact";
  if (!m) {
    return {};
  }
  checkSane(*m, a, pa, b, pb, margin);
  if (e.normal) {
    EXPECT_LT((m->normal - *e.normal).norm(), e.normalTolerance)
        << "normal " << m->normal.transpose() << " expected " << e.normal->transpose();
  }
  if (e.depth) {
    EXPECT_NEAR(m->maxDepth(), *e.depth, e.depthTolerance);
  }
  EXPECT_GE(m->pointCount, e.minPoints);
  EXPECT_LE(m->pointCount, e.maxPoints);
  return *m;
}

/// Runs the pair as (a, b) and as (b, a); returns the (a, b) manifold.
inline Manifold checkPair(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb,
                          const Expect& e, double margin = 0.0) {
  Manifold forward;
  {
    SCOPED_TRACE("order (a, b)");
    forward = checkOneOrder(a, pa, b, pb, e, margin);
  }
  {
    SCOPED_TRACE("order (b, a)");
    Expect mirrored = e;
    if (e.normal) {
      mirrored.normal = -*e.normal;
    }
    const Manifold backward = checkOneOrder(b, pb, a, pa, mirrored, margin);
    EXPECT_NEAR(backward.maxDepth(), forward.maxDepth(), std::max(e.depthTolerance, 1e-9));
  }
  return forward;
}

/// The same pair after one rigid motion of the whole scene: the normal turns with it and the
/// depth does not change.
inline void checkRigidMotion(const Shape& a, const Pose& pa, const Shape& b, const Pose& pb,
                             Expect e, double margin = 0.0) {
  const Pose motion{Vec3(0.3, -1.2, 2.0), rotation(degrees(37.0), Vec3(1.0, 2.0, 3.0))};
  if (e.normal) {
    e.normal = motion.orientation * *e.normal;
  }
  SCOPED_TRACE("after a rigid motion of the scene");
  checkPair(a, motion * pa, b, motion * pb, e, margin);
}

/// The area of the polygon the points span, seen along the normal. Points come in no promised
/// order; sorting them by angle about their centroid gives the hull for points in convex
/// position, which clipped footprints are.
inline double footprintArea(const Manifold& m) {
  if (m.pointCount < 3) {
    return 0.0;
  }
  Vec3 centre = Vec3::Zero();
  for (const ContactPoint& p : m.contacts()) {
    centre += p.position;
  }
  centre /= static_cast<double>(m.pointCount);
  std::vector<std::pair<double, Eigen::Vector2d>> flat;
  for (const ContactPoint& p : m.contacts()) {
    const Vec3 d = p.position - centre;
    const Eigen::Vector2d q(d.dot(m.tangent1), d.dot(m.tangent2));
    flat.emplace_back(std::atan2(q.y(), q.x()), q);
  }
  std::sort(flat.begin(), flat.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  double twice = 0.0;
  for (std::size_t i = 0; i < flat.size(); ++i) {
    const Eigen::Vector2d& u = flat[i].second;
    const Eigen::Vector2d& v = flat[(i + 1) % flat.size()].second;
    twice += u.x() * v.y() - u.y() * v.x();
  }
  return std::abs(twice) / 2.0;
}

}  // namespace tumble::collision::test
