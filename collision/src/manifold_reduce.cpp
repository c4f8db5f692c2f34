#include <algorithm>
#include <cmath>

#include "manifold_build.h"

namespace tumble::collision::detail {
namespace {

Vec3 midpoint(const SurfacePair& p) { return 0.5 * (p.onA + p.onB); }

/// Twice the signed area of triangle (p, q, s) seen along `normal`.
double signedArea(const Vec3& p, const Vec3& q, const Vec3& s, const Vec3& normal) {
  return (q - p).cross(s - p).dot(normal);
}

}  // namespace

std::size_t reduceToFour(std::span<const SurfacePair> points, const Vec3& normal,
                         std::array<std::size_t, kMaxManifoldPoints>& chosen) {
  const std::size_t n = points.size();
  if (n <= kMaxManifoldPoints) {
    for (std::size_t i = 0; i < n; ++i) {
      chosen[i] = i;
    }
    return n;
  }
  // 1: the deepest point, so the solver always sees the worst penetration. Depths within
  // kDepthTie count as equal and the tie goes to the point furthest along a fixed function of
  // the normal: otherwise a flat footprint wobbling by round-off would pick a different corner
  // each step and lose every point's persistent id.
  constexpr double kDepthTie = 1e-4;  // m
  Vec3 tangent1;
  Vec3 tangent2;
  tangentBasis(normal, tangent1, tangent2);
  double deepest = points[0].depth;
  for (std::size_t i = 1; i < n; ++i) {
    deepest = std::max(deepest, points[i].depth);
  }
  std::size_t first = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (points[i].depth < deepest - kDepthTie) {
      continue;
    }
    if (first == n ||
        midpoint(points[i]).dot(tangent1) > midpoint(points[first]).dot(tangent1) + 1e-12) {
      first = i;
    }
  }
  const Vec3 p0 = midpoint(points[first]);
  // 2: the point furthest from it.
  std::size_t second = first == 0 ? 1 : 0;
  double best = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = midpoint(points[i]) - p0;
    const double lateral = (d - d.dot(normal) * normal).squaredNorm();
    if (i != first && lateral > best + 1e-15) {
      best = lateral;
      second = i;
    }
  }
  const Vec3 p1 = midpoint(points[second]);
  // 3 and 4: the largest triangle on each side of the line through the first two, which together
  // give the largest quadrilateral over that diagonal.
  std::size_t left = n;
  std::size_t right = n;
  double leftArea = 0.0;
  double rightArea = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == first || i == second) {
      continue;
    }
    const double area = signedArea(p0, p1, midpoint(points[i]), normal);
    if (area > leftArea + 1e-15) {
      leftArea = area;
      left = i;
    } else if (-area > rightArea + 1e-15) {
      rightArea = -area;
      right = i;
    }
  }
  std::size_t count = 0;
  chosen[count++] = first;
  if (left != n) {
    chosen[count++] = left;
  }
  chosen[count++] = second;
  if (right != n) {
    chosen[count++] = right;
  }
  if (count < 4 && left != n && right == n) {
    // Everything lies on one side of the diagonal: add the point that widens the triangle most.
    const Vec3 p2 = midpoint(points[left]);
    double widest = 0.0;
    std::size_t extra = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (i == first || i == second || i == left) {
        continue;
      }
      const Vec3 s = midpoint(points[i]);
      const double gain = std::max(
          {0.0, signedArea(p0, s, p2, normal) * -1.0, signedArea(p2, s, p1, normal) * -1.0});
      if (gain > widest + 1e-15) {
        widest = gain;
        extra = i;
      }
    }
    if (extra != n) {
      chosen[count++] = extra;
    }
  }
  return count;
}

}  // namespace tumble::collision::detail
