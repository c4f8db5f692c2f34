#include "tumble/collision/narrow_phase.h"

#include "fcl_adapter.h"
#include "manifold_build.h"
#include "narrow_phase_detail.h"
#include "normal_refinement.h"
#include "shapes/shape_dispatch.h"
#include "tumble/internal/validation.h"

namespace tumble::collision {
namespace detail {

namespace {

/// FCL's distance is GJK's, an upper bound that can stop millimetres high for a pair of cones
/// (two cones 19.2 mm apart, by the support functions, were reported 24.5 mm apart, beyond a 2 cm
/// margin), while the separation along any direction is a lower bound. So FCL's "apart" is
/// believed when the separation along its own direction clears the margin; otherwise the
/// direction of largest separation near it settles the question, and a contact within the
/// margin is returned. `*apartBy` gets the lower bound when the pair is apart.
std::optional<FclContact> checkApart(const Shape& a, const Pose& poseA, const Shape& b,
                                     const Pose& poseB, const FclApart& apart, double margin,
                                     double* apartBy) {
  if (apart.direction == Vec3::Zero()) {
    return std::nullopt;  // nothing to check it by; FCL is taken at its word, with no bound
  }
  const double separation = -overlapAlong(a, poseA, b, poseB, apart.direction);
  if (separation > margin) {
    if (apartBy) *apartBy = separation;
    return std::nullopt;
  }
  double overlap = 0.0;
  const Vec3 normal = leastOverlapNear(a, poseA, b, poseB, apart.direction, overlap);
  if (-overlap > margin) {
    if (apartBy) *apartBy = -overlap;
    return std::nullopt;
  }
  FclContact contact;
  contact.normal = normal;
  contact.depth = overlap;
  // Read only where neither feature gives a point (manifold_build.cpp, singlePoint).
  contact.point = 0.5 * (poseA.position + poseB.position);
  return contact;
}

// Two balls, in closed form: the normal along the line of centres, one point, the gap exact.
// It is FCL's own answer for a ball pair, without the call around it (a request, a result, a
// contact list) and the normal's refinement, which a pile of spheres pays thousands of times a
// step while it falls (docs/collision.md, "Narrowphase").
bool ballPair(double radiusA, const Pose& poseA, double radiusB, const Pose& poseB,
              const Vec3& centres, double distance, double margin, Manifold& m, double* apartBy) {
  const double depth = radiusA + radiusB - distance;
  if (-depth > margin) {
    if (apartBy) *apartBy = -depth;
    return false;
  }
  m.normal = centres / distance;
  tangentBasis(m.normal, m.tangent1, m.tangent2);
  m.pointCount = 1;
  ContactPoint& p = m.points[0];
  p = ContactPoint{};
  const Vec3 onA = poseA.position + radiusA * m.normal;
  const Vec3 onB = poseB.position - radiusB * m.normal;
  p.position = 0.5 * (onA + onB);
  // From the centres: the surface point less its centre would round away the radius's last bits.
  p.localA = poseA.orientation.conjugate() * (radiusA * m.normal);
  p.localB = poseB.orientation.conjugate() * (-radiusB * m.normal);
  p.depth = depth;
  return true;
}

}  // namespace

bool collideChecked(const Shape& a, const FclShape& fa, const Pose& poseA, const Shape& b,
                    const FclShape& fb, const Pose& poseB, double margin, Manifold& m,
                    double* apartBy, const Vec3* normalHintInA) {
  const BoundingVolume ballA = boundingVolume(a);
  const BoundingVolume ballB = boundingVolume(b);
  if (ballA.isBall && ballB.isBall) {
    const Vec3 centres = poseB.position - poseA.position;
    const double distance = centres.norm();
    // Concentric balls have no line of centres: FCL picks their normal.
    if (distance > 0.0) {
      return ballPair(ballA.halfExtents.x(), poseA, ballB.halfExtents.x(), poseB, centres, distance,
                      margin, m, apartBy);
    }
  }
  FclApart apart;
  std::optional<FclContact> contact = fclContact(fa, poseA, fb, poseB, margin, &apart);
  if (!contact && apart.found) {
    contact = checkApart(a, poseA, b, poseB, apart, margin, apartBy);
  }
  if (!contact) {
    return false;
  }
  contact = refineNormal(a, poseA, b, poseB, *contact, normalHintInA);
  std::array<SurfacePair, kMaxManifoldPoints> pairs;
  const std::size_t count = buildContactPoints(a, poseA, b, poseB, *contact, margin, pairs);
  m.normal = contact->normal;
  tangentBasis(m.normal, m.tangent1, m.tangent2);
  m.pointCount = count;
  for (std::size_t i = 0; i < count; ++i) {
    ContactPoint& p = m.points[i];
    p = ContactPoint{};
    p.position = 0.5 * (pairs[i].onA + pairs[i].onB);
    p.localA = poseA.inverseTransformPoint(pairs[i].onA);
    p.localB = poseB.inverseTransformPoint(pairs[i].onB);
    p.depth = pairs[i].depth;
  }
  return true;
}

}  // namespace detail

std::optional<Manifold> collide(const Shape& a, const Pose& poseA, const Shape& b,
                                const Pose& poseB, double margin) {
  validate(a, "a");
  validate(b, "b");
  const Pose checkedA = detail::checkedPose(poseA, "pose_a");
  const Pose checkedB = detail::checkedPose(poseB, "pose_b");
  detail::requireNonNegative(margin, "margin");
  const detail::FclShapePtr fa = detail::makeFclShape(a);
  const detail::FclShapePtr fb = detail::makeFclShape(b);
  Manifold m;
  if (!detail::collideChecked(a, *fa, checkedA, b, *fb, checkedB, margin, m)) return std::nullopt;
  return m;
}

}  // namespace tumble::collision
