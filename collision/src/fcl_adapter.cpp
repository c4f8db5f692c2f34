// The one place Tumble talks to FCL. Each workaround below answers a measured fault of FCL 0.7
// (docs/collision.md, "FCL 0.7 caveats", lists them with what was measured):
//  - every request names GST_LIBCCD: GST_INDEP gives negative depths and local-frame normals for
//    any pair with a cone;
//  - FCL's cone runs along +z; Tumble's along +y, so the cone's FCL transform is turned by -90
//    degrees about x (both frames are centred on the bounding box, so nothing is translated);
//  - requests ask for 1 contact (0 reports nothing) with contact data on (otherwise the normal
//    is uninitialised), and every result is fresh, since FCL results accumulate across calls;
//  - FCL's normal already runs from its first object to its second, which is always A here;
//  - exact touching is reported inconsistently, so a pair collide() calls apart goes through
//    unsigned distance(), with a nudge past the gap when it is under 1 mm, where the nearest
//    points (good to GJK's 1e-6 m) give no usable direction;
//    signed distance() is never called: its libccd GJK loops forever on coincident spheres;
//  - an overlap with no usable normal (coincident sphere centres) falls back to the centres' line;
//  - no fcl::Halfspace anywhere: its cone contact is wrong and its distance() crashes.

#include "fcl_adapter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "shapes/shape_dispatch.h"

namespace tumble::collision::detail {

class FclShape {
public:
  FclShape(std::shared_ptr<fcl::CollisionGeometryd> geometry, bool isCone)
      : geometry(std::move(geometry)), isCone(isCone) {}

  /// The FCL transform for the shape's Tumble frame `pose`.
  fcl::Transform3d transform(const Pose& pose) const {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = pose.position;
    if (isCone) {
      // Turns FCL's +z onto Tumble's +y.
      static const Quat zToY(Eigen::AngleAxisd(-std::numbers::pi / 2.0, Vec3::UnitX()));
      tf.linear() = (pose.orientation * zToY).toRotationMatrix();
    } else {
      tf.linear() = pose.orientation.toRotationMatrix();
    }
    return tf;
  }

  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  bool isCone;
};

FclShapePtr makeFclShape(const FclGeometryKey& key) {
  const auto& p = key.parameters;
  switch (key.primitive) {
    case FclGeometryKey::Primitive::Sphere:
      return std::make_shared<FclShape>(std::make_shared<fcl::Sphered>(p[0]), false);
    case FclGeometryKey::Primitive::Box:
      return std::make_shared<FclShape>(std::make_shared<fcl::Boxd>(p[0], p[1], p[2]), false);
    case FclGeometryKey::Primitive::Cone:
      return std::make_shared<FclShape>(std::make_shared<fcl::Coned>(p[0], p[1]), true);
  }
  throw std::logic_error("makeFclShape: unknown FCL primitive");
}

FclShapePtr makeFclShape(const Shape& shape) { return makeFclShape(fclGeometryKey(shape)); }

FclShapePtr FclShapeCache::get(const Shape& shape) {
  const FclGeometryKey key = fclGeometryKey(shape);
  auto [it, inserted] = shapes_.try_emplace(key);
  if (inserted) {
    it->second = makeFclShape(key);
  }
  return it->second;
}

namespace {

/// Below this gap (m) the nearest points' difference is too short to give a direction.
constexpr double kReliableGap = 1e-3;
/// How far (m) past touching the normal probe pushes: deep enough for MPR's 1e-6 tolerance to
/// give the normal to 1e-2 rad or better, shallow enough to stay on the touching features.
constexpr double kProbeDepth = 1e-4;

/// The gap of two shapes collide() found apart, by FCL's unsigned distance with libccd (right
/// for every separated pair). Signed distance is not used: its GJK loops forever on coincident
/// sphere centres, and once collide() has said "apart" the sign carries no information. Should
/// distance() still report overlap (-1, exact touching that collide() missed), the pair is
/// treated as touching.
std::optional<FclContact> gapContact(const FclShape& a, const fcl::Transform3d& tfA,
                                     const FclShape& b, const fcl::Transform3d& tfB,
                                     const Pose& poseA, const Pose& poseB, double margin,
                                     FclApart* apart) {
  fcl::DistanceRequestd request(true, false);
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(a.geometry.get(), tfA, b.geometry.get(), tfB, request, result);
  if (!std::isfinite(result.min_distance) || result.min_distance > margin) {
    if (apart && std::isfinite(result.min_distance)) {
      const Vec3 delta = result.nearest_points[1] - result.nearest_points[0];
      apart->found = true;
      apart->direction =
          delta.allFinite() && delta.norm() > 0.0 ? delta.normalized() : Vec3::Zero();
    }
    return std::nullopt;
  }
  const double gap = std::max(0.0, result.min_distance);
  const Vec3 onA = result.nearest_points[0];
  const Vec3 onB = result.nearest_points[1];
  if (!onA.allFinite() || !onB.allFinite()) {
    return std::nullopt;
  }
  FclContact contact;
  contact.depth = -gap;
  contact.point = 0.5 * (onA + onB);
  const Vec3 delta = onB - onA;
  // GJK's nearest points are good to about its tolerance (1e-6 m), so their difference gives a
  // direction good to 1e-6 / gap rad: fine at a millimetre, useless for faces a few micrometres
  // apart (two cubes side by side in a stack got a normal 4 degrees off, hence a contact 7 cm
  // deep). Closer than that, the normal comes from an overlap: B is pushed into A, past the gap,
  // and collide() (SAT for box pairs, MPR for the rest) says which way out is shortest.
  if (gap >= kReliableGap && delta.allFinite()) {
    contact.normal = delta.normalized();
    return contact;
  }
  Vec3 approach = delta;
  if (!(gap > 1e-9 && approach.allFinite() && approach.norm() > 1e-9)) {
    approach = poseB.position - poseA.position;
  }
  if (!(approach.norm() > 1e-12)) {
    approach = Vec3::UnitY();
  }
  approach.normalize();
  const Vec3 push = -(gap + kProbeDepth) * approach;
  fcl::Transform3d pushedB = tfB;
  pushedB.translation() += push;
  fcl::CollisionRequestd probe(1, true);
  probe.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd probed;
  fcl::collide(a.geometry.get(), tfA, b.geometry.get(), pushedB, probe, probed);
  if (probed.numContacts() > 0 && probed.getContact(0).normal.allFinite() &&
      probed.getContact(0).normal.norm() > 0.5) {
    contact.normal = probed.getContact(0).normal.normalized();
  } else {
    contact.normal = approach;
  }
  if (!contact.point.allFinite()) {
    contact.point = 0.5 * (poseA.position + poseB.position);
  }
  return contact;
}

}  // namespace

std::optional<FclContact> fclContact(const FclShape& a, const Pose& poseA, const FclShape& b,
                                     const Pose& poseB, double margin, FclApart* apart) {
  const fcl::Transform3d tfA = a.transform(poseA);
  const fcl::Transform3d tfB = b.transform(poseB);

  // One contact is all Tumble reads (normal and depth; the points are its own), and with one
  // FCL keeps box-box's deepest.
  fcl::CollisionRequestd request(1, true);
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd result;
  fcl::collide(a.geometry.get(), tfA, b.geometry.get(), tfB, request, result);

  const fcl::Contactd* deepest = nullptr;
  for (std::size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& c = result.getContact(i);
    if (!c.normal.allFinite() || !(c.normal.norm() > 0.5) || !std::isfinite(c.penetration_depth) ||
        !c.pos.allFinite()) {
      continue;
    }
    if (deepest == nullptr || c.penetration_depth > deepest->penetration_depth) {
      deepest = &c;
    }
  }
  if (deepest != nullptr) {
    FclContact contact;
    contact.normal = deepest->normal.normalized();
    contact.depth = std::max(0.0, deepest->penetration_depth);
    contact.point = deepest->pos;
    return contact;
  }
  if (result.numContacts() > 0) {
    // Overlap without a usable normal: sphere-sphere with coincident centres divides by a zero
    // distance. The line of centres (or +y when there is none) is as good a way out as any.
    const fcl::Contactd& c = result.getContact(0);
    FclContact contact;
    const Vec3 centres = poseB.position - poseA.position;
    contact.normal = centres.norm() > 1e-12 ? centres.normalized() : Vec3::UnitY();
    contact.depth = std::isfinite(c.penetration_depth) ? std::max(0.0, c.penetration_depth) : 0.0;
    contact.point = c.pos.allFinite() ? Vec3(c.pos) : 0.5 * (poseA.position + poseB.position);
    return contact;
  }
  if (margin > 0.0) {
    return gapContact(a, tfA, b, tfB, poseA, poseB, margin, apart);
  }
  return std::nullopt;
}

}  // namespace tumble::collision::detail
