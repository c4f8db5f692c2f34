#include "manifold_build.h"

#include <algorithm>
#include <cmath>

#include "shapes/shape_dispatch.h"
#include "support_feature.h"

namespace tumble::collision::detail {
namespace {

/// Clipping a convex n-gon by a convex m-gon gives at most n + m vertices.
constexpr std::size_t kMaxClipped = 2 * kMaxFeatureVertices + 4;

struct PointList {
  std::array<Vec3, kMaxClipped> v{};
  std::size_t n = 0;
  void push(const Vec3& p) {
    if (n < v.size()) {
      v[n++] = p;
    }
  }
};

/// Keeps the part of the closed polygon (or, with `closed` false, the segment) where
/// m . p <= offset.
void clipByPlane(const PointList& in, const Vec3& m, double offset, bool closed, PointList& out) {
  out.n = 0;
  if (in.n == 0) {
    return;
  }
  const std::size_t edges = closed ? in.n : in.n - 1;
  if (!closed && in.n == 1) {
    if (m.dot(in.v[0]) <= offset) {
      out.push(in.v[0]);
    }
    return;
  }
  for (std::size_t i = 0; i < edges; ++i) {
    const Vec3& p = in.v[i];
    const Vec3& q = in.v[(i + 1) % in.n];
    const double dp = m.dot(p) - offset;
    const double dq = m.dot(q) - offset;
    if (dp <= 0.0) {
      out.push(p);
    }
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) {
      out.push(p + (dp / (dp - dq)) * (q - p));
    }
    if (!closed && i + 1 == edges && dq <= 0.0) {
      out.push(q);
    }
  }
}

/// The incident feature clipped to the prism the reference polygon sweeps along `normal`.
/// Writes into `out`; `scratch` is the second buffer the passes alternate with.
void clipToPolygon(const Feature& reference, const Feature& incident, const Vec3& normal,
                   PointList& out, PointList& scratch) {
  PointList* current = &out;
  PointList* next = &scratch;
  current->n = 0;
  for (std::size_t i = 0; i < incident.count; ++i) {
    current->push(incident.vertices[i]);
  }
  const bool closed = incident.count >= 3;
  Vec3 centre = Vec3::Zero();
  for (std::size_t i = 0; i < reference.count; ++i) {
    centre += reference.vertices[i];
  }
  centre /= static_cast<double>(reference.count);
  for (std::size_t i = 0; i < reference.count && current->n > 0; ++i) {
    const Vec3& p = reference.vertices[i];
    const Vec3& q = reference.vertices[(i + 1) % reference.count];
    Vec3 side = (q - p).cross(normal);
    const double length = side.norm();
    if (length < 1e-12) {
      continue;
    }
    side /= length;
    if (side.dot(centre - p) > 0.0) {
      side = -side;
    }
    clipByPlane(*current, side, side.dot(p), closed, *next);
    std::swap(current, next);  // the buffers, not their contents
  }
  if (current != &out) {
    out.n = current->n;
    std::copy(current->v.begin(), current->v.begin() + static_cast<std::ptrdiff_t>(current->n),
              out.v.begin());
  }
}

Vec3 acrossNormal(const Vec3& v, const Vec3& normal) { return v - v.dot(normal) * normal; }

/// The point of the reference feature that lies on the line through `q` along `normal`
/// (for a segment: the nearest such point in the projection). False when none is defined.
bool pointOnReference(const Feature& reference, const Vec3& q, const Vec3& normal, Vec3& out) {
  if (reference.count >= 3) {
    const double along = normal.dot(reference.faceNormal);
    if (std::abs(along) < 0.1) {
      return false;
    }
    const double t = (reference.vertices[0] - q).dot(reference.faceNormal) / along;
    out = q + t * normal;
    return true;
  }
  const Vec3& a = reference.vertices[0];
  const Vec3 d = reference.vertices[1] - a;
  const Vec3 dAcross = acrossNormal(d, normal);
  const double lengthSq = dAcross.squaredNorm();
  if (lengthSq < 1e-18) {
    return false;
  }
  const double s = std::clamp(acrossNormal(q - a, normal).dot(dAcross) / lengthSq, 0.0, 1.0);
  out = a + s * d;
  return true;
}

/// Two segments seen along the normal: their overlap when they are parallel there, else their
/// crossing (or nearest) point. Points are on `incident`.
PointList clipSegments(const Feature& reference, const Feature& incident, const Vec3& normal) {
  PointList result;
  const Vec3& a = reference.vertices[0];
  const Vec3 d1 = acrossNormal(reference.vertices[1] - a, normal);
  const Vec3& c = incident.vertices[0];
  const Vec3 d2full = incident.vertices[1] - c;
  const Vec3 d2 = acrossNormal(d2full, normal);
  const double l1 = d1.norm();
  const double l2 = d2.norm();
  if (l1 < 1e-12 || l2 < 1e-12) {
    return result;
  }
  const double sinAngle = d1.cross(d2).dot(normal) / (l1 * l2);
  if (std::abs(sinAngle) < std::sin(kFeatureAngle)) {
    // Parallel: clip the incident segment to the reference's extent along d1.
    const Vec3 e = d1 / l1;
    const double s0 = acrossNormal(c - a, normal).dot(e);
    const double s1 = s0 + d2.dot(e);
    const double lo = std::max(0.0, std::min(s0, s1));
    const double hi = std::min(l1, std::max(s0, s1));
    if (lo > hi || std::abs(s1 - s0) < 1e-12) {
      return result;
    }
    result.push(c + ((lo - s0) / (s1 - s0)) * d2full);
    if (hi - lo > 1e-9) {
      result.push(c + ((hi - s0) / (s1 - s0)) * d2full);
    }
    return result;
  }
  // Crossing in the projection: solve a + s d1 = c + t d2 (across the normal).
  const Vec3 w = acrossNormal(c - a, normal);
  const double denom = d1.cross(d2).dot(normal);
  const double t = std::clamp(d1.cross(w).dot(normal) / -denom, 0.0, 1.0);
  result.push(c + t * d2full);
  return result;
}

/// One point from FCL's answer. A vertex is exact, so it wins over a sphere's point (which is as
/// good as FCL's normal, off by up to ~1e-3 rad from MPR) and the other surface lies the depth
/// back along the normal; with no point feature FCL's midpoint is used.
SurfacePair singlePoint(const Feature& fa, const Feature& fb, const FclContact& contact) {
  SurfacePair p;
  const Vec3 offset = contact.depth * contact.normal;
  const bool vertexA = fa.count == 1 && !fa.fromNormal;
  const bool vertexB = fb.count == 1 && !fb.fromNormal;
  if (vertexA || (fa.count == 1 && !vertexB)) {
    p.onA = fa.vertices[0];
    p.onB = p.onA - offset;
  } else if (fb.count == 1) {
    p.onB = fb.vertices[0];
    p.onA = p.onB + offset;
  } else {
    p.onA = contact.point + 0.5 * offset;
    p.onB = contact.point - 0.5 * offset;
  }
  p.depth = contact.depth;
  return p;
}

}  // namespace

std::size_t buildContactPoints(const Shape& a, const Pose& poseA, const Shape& b, const Pose& poseB,
                               const FclContact& contact, double margin,
                               std::array<SurfacePair, kMaxManifoldPoints>& out) {
  const Vec3& n = contact.normal;
  const Feature fa = supportFeature(a, poseA, n);
  const Feature fb = supportFeature(b, poseB, -n);
  if (fa.count == 1 || fb.count == 1) {
    out[0] = singlePoint(fa, fb, contact);
    return 1;
  }
  // The clipped points lie on the incident feature, which the reference's side planes cut. A
  // segment is always the incident one (a face cuts it, never the reverse); of two polygons the
  // one with fewer sides is the reference, so a cone's 16-sided base is cut by a box face's 4
  // planes rather than the other way round. Ties go to A.
  bool referenceIsA;
  if (fa.count >= 3 && fb.count >= 3) {
    referenceIsA = fa.count <= fb.count;
  } else {
    referenceIsA = fa.count >= fb.count;
  }
  const Feature& reference = referenceIsA ? fa : fb;
  const Feature& incident = referenceIsA ? fb : fa;
  PointList clipped;
  if (reference.count >= 3) {
    PointList scratch;
    clipToPolygon(reference, incident, n, clipped, scratch);
  } else {
    clipped = clipSegments(reference, incident, n);
  }

  // A point with more gap than the margin is not a contact. The tolerance absorbs round-off in
  // the clipping, not geometry.
  const double tolerance = 1e-9 + 1e-6 * std::max(1.0, std::abs(contact.depth));
  std::array<SurfacePair, kMaxClipped> candidates;
  std::size_t count = 0;
  for (std::size_t i = 0; i < clipped.n; ++i) {
    Vec3 onReference;
    if (!pointOnReference(reference, clipped.v[i], n, onReference)) {
      continue;
    }
    SurfacePair p;
    p.onA = referenceIsA ? onReference : clipped.v[i];
    p.onB = referenceIsA ? clipped.v[i] : onReference;
    p.depth = (p.onA - p.onB).dot(n);
    if (!p.onA.allFinite() || !p.onB.allFinite() || !std::isfinite(p.depth) ||
        p.depth < -margin - tolerance) {
      continue;
    }
    // Drop duplicates that clipping leaves at shared corners.
    bool duplicate = false;
    for (std::size_t j = 0; j < count && !duplicate; ++j) {
      duplicate = (candidates[j].onB - p.onB).squaredNorm() < 1e-18;
    }
    if (!duplicate) {
      candidates[count++] = p;
    }
  }
  if (count == 0) {
    out[0] = singlePoint(fa, fb, contact);
    return 1;
  }
  std::array<std::size_t, kMaxManifoldPoints> chosen{};
  const std::size_t kept =
      reduceToFour(std::span<const SurfacePair>(candidates.data(), count), n, chosen);
  for (std::size_t i = 0; i < kept; ++i) {
    out[i] = candidates[chosen[i]];
  }
  return kept;
}

}  // namespace tumble::collision::detail
