#include "closed_form.h"

#include <cmath>

namespace tumble::collision::detail {

void describeSolid(const Shape& shape, Solid& solid, Vec3& size) {
  visitShape(
      shape,
      [&](const Sphere& s) {
        solid = Solid::Ball;
        size = Vec3(s.radius, s.radius, s.radius);
      },
      [&](const Box& b) {
        solid = Solid::Box;
        size = b.halfExtents;
      },
      [&](const Cone&) {
        solid = Solid::Other;
        size = Vec3::Zero();
      });
}

namespace {

// The contact between a box and a ball, seen from the box: its normal points to the ball.
struct BoxBallContact {
  Vec3 normal;      // unit, world
  double depth;     // m
  Vec3 onBoxLocal;  // m, in the box's frame
  Vec3 onBox;       // m, world
  Vec3 onBall;      // m, world
};

// The nearest point of the box to the ball's centre gives the contact; a centre inside the box
// leaves through the nearest face (FCL's answer for the pair, docs/collision.md).
BoxBallContact boxBall(const PlacedSolid& box, double radius, const Vec3& centre) {
  const Mat3& rotation = *box.rotation;
  const Vec3& half = box.size;
  const Vec3 local = rotation.transpose() * (centre - *box.origin);
  Vec3 nearest = local.cwiseMax(-half).cwiseMin(half);
  const Vec3 outside = local - nearest;
  const double distanceSq = outside.squaredNorm();
  BoxBallContact c;
  Vec3 normalLocal;
  if (distanceSq > 0.0) {
    const double distance = std::sqrt(distanceSq);
    normalLocal = outside / distance;
    c.depth = radius - distance;
  } else {
    // Ties go to the lowest axis, so the face depends on the position alone.
    const Vec3 toFace = half - local.cwiseAbs();
    int axis = 0;
    if (toFace.y() < toFace[axis]) axis = 1;
    if (toFace.z() < toFace[axis]) axis = 2;
    const double side = local[axis] < 0.0 ? -1.0 : 1.0;
    normalLocal = Vec3::Zero();
    normalLocal[axis] = side;
    nearest[axis] = side * half[axis];
    c.depth = radius + toFace[axis];
  }
  c.normal = rotation * normalLocal;
  c.onBoxLocal = nearest;
  c.onBox = rotation * nearest + *box.origin;
  c.onBall = centre - radius * c.normal;
  return c;
}

void finish(const Manifold* last, Manifold& out) {
  if (last && last->normal == out.normal) {
    out.tangent1 = last->tangent1;
    out.tangent2 = last->tangent2;
  } else {
    tangentBasis(out.normal, out.tangent1, out.tangent2);
  }
  out.pointCount = 1;
}

}  // namespace

ClosedFormAnswer closedFormContact(const PlacedSolid& a, const PlacedSolid& b, double margin,
                                   Manifold& out, double* apartBy, const Manifold* last) {
  ContactPoint& p = out.points[0];
  if (a.solid == Solid::Ball && b.solid == Solid::Ball) {
    const double radiusA = a.size.x(), radiusB = b.size.x();
    const Vec3 centres = *b.origin - *a.origin;
    const double distance = centres.norm();
    if (!(distance > 0.0)) return ClosedFormAnswer::Undecided;
    const double depth = radiusA + radiusB - distance;
    if (-depth > margin) {
      if (apartBy) *apartBy = -depth;
      return ClosedFormAnswer::Apart;
    }
    out.normal = centres / distance;
    p = ContactPoint{};
    p.position = 0.5 * ((*a.origin + radiusA * out.normal) + (*b.origin - radiusB * out.normal));
    // From the centres: the surface point less its centre would round away the radius's last bits.
    p.localA = a.rotation->transpose() * (radiusA * out.normal);
    p.localB = b.rotation->transpose() * (-radiusB * out.normal);
    p.depth = depth;
    finish(last, out);
    return ClosedFormAnswer::Touching;
  }
  const bool ballIsB = b.solid == Solid::Ball;
  const PlacedSolid& box = ballIsB ? a : b;
  const PlacedSolid& ball = ballIsB ? b : a;
  const double radius = ball.size.x();
  const BoxBallContact c = boxBall(box, radius, *ball.origin);
  if (-c.depth > margin) {
    if (apartBy) *apartBy = -c.depth;
    return ClosedFormAnswer::Apart;
  }
  out.normal = ballIsB ? c.normal : Vec3(-c.normal);
  p = ContactPoint{};
  p.position = 0.5 * (c.onBox + c.onBall);
  const Vec3 onBallLocal = ball.rotation->transpose() * (-radius * c.normal);
  p.localA = ballIsB ? c.onBoxLocal : onBallLocal;
  p.localB = ballIsB ? onBallLocal : c.onBoxLocal;
  p.depth = c.depth;
  finish(last, out);
  return ClosedFormAnswer::Touching;
}

}  // namespace tumble::collision::detail
