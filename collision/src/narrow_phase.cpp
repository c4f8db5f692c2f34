#include "tumble/collision/narrow_phase.h"

#include "closed_form.h"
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

}  // namespace

bool collideChecked(const Shape& a, const FclShape& fa, const Pose& poseA, const Shape& b,
                    const FclShape& fb, const Pose& poseB, double margin, Manifold& m,
                    double* apartBy, const Vec3* normalHintInA) {
  PlacedSolid solidA, solidB;
  describeSolid(a, solidA.solid, solidA.size);
  describeSolid(b, solidB.solid, solidB.size);
  if (hasClosedForm(solidA.solid, solidB.solid)) {
    const Mat3 rotationA = poseA.orientation.toRotationMatrix();
    const Mat3 rotationB = poseB.orientation.toRotationMatrix();
    solidA.origin = &poseA.position;
    solidA.rotation = &rotationA;
    solidB.origin = &poseB.position;
    solidB.rotation = &rotationB;
    const ClosedFormAnswer answer = closedFormContact(solidA, solidB, margin, m, apartBy);
    if (answer != ClosedFormAnswer::Undecided) return answer == ClosedFormAnswer::Touching;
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
