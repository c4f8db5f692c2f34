#include "bullet_shapes.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bench {
namespace {

// Bullet's own default is 0.04 m, made for metre-sized game objects; a smaller one keeps the
// rounding of edges, rims and apexes small against the scenes' half-metre shapes.
constexpr double kMaxMargin = 0.01;
constexpr double kMarginPerSize = 0.05;

double coneSinHalfAngle(const BodySpec& cone) {
  return cone.radius / std::hypot(cone.radius, cone.height);
}

double smallestSize(const BodySpec& body) {
  switch (body.shape) {
    case ShapeKind::Sphere: return 2.0 * body.radius;
    case ShapeKind::Box: return 2.0 * body.halfExtents.minCoeff();
    case ShapeKind::Cone: return std::min(2.0 * body.radius, body.height);
  }
  return 0.0;
}

btVector3 toBullet(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

}  // namespace

double bulletMargin(const BodySpec& body) {
  if (body.shape == ShapeKind::Sphere) return body.radius;
  return std::min(kMaxMargin, kMarginPerSize * smallestSize(body));
}

BulletShape::BulletShape(const BodySpec& body) {
  const double margin = bulletMargin(body);
  Eigen::Vector3d offset = body.shapeOffset;
  switch (body.shape) {
    case ShapeKind::Sphere: primitive_ = std::make_unique<btSphereShape>(body.radius); break;
    case ShapeKind::Box: {
      // btBoxShape keeps its half extents including the margin; setMargin preserves them.
      auto box = std::make_unique<btBoxShape>(toBullet(body.halfExtents));
      box->setMargin(margin);
      primitive_ = std::move(box);
      break;
    }
    case ShapeKind::Cone: {
      // Moving the slanted side in by the margin moves the apex down by margin / sin(half angle);
      // the base moves up by the margin. The core keeps the spec's angle, so its inflation by the
      // margin has the spec's base plane and side.
      const double apexDrop = margin / coneSinHalfAngle(body);
      const double coreHeight = body.height - margin - apexDrop;
      if (coreHeight <= 0.0) {
        throw std::invalid_argument("bullet: cone '" + body.name + "' is too small for its margin");
      }
      const double coreRadius = body.radius * coreHeight / body.height;
      auto cone = std::make_unique<btConeShape>(coreRadius, coreHeight);
      cone->setMargin(margin);
      primitive_ = std::move(cone);
      offset.y() += 0.5 * (margin - apexDrop);
      break;
    }
  }
  if (!offset.isZero(0.0)) {
    // One child needs no bounding-volume tree of its own.
    compound_ = std::make_unique<btCompoundShape>(false, 1);
    btTransform childPose;
    childPose.setIdentity();
    childPose.setOrigin(toBullet(offset));
    compound_->addChildShape(childPose, primitive_.get());
  }
}

BulletShape::~BulletShape() = default;

btCollisionShape* BulletShape::root() const {
  if (compound_) return compound_.get();
  return primitive_.get();
}

double inscribedRadius(const BodySpec& body) {
  // The centre of mass in the shape's own frame.
  const Eigen::Vector3d centre = -body.shapeOffset;
  const double radial = std::hypot(centre.x(), centre.z());
  double radius = 0.0;
  switch (body.shape) {
    case ShapeKind::Sphere: radius = body.radius - centre.norm(); break;
    case ShapeKind::Box: radius = (body.halfExtents - centre.cwiseAbs()).minCoeff(); break;
    case ShapeKind::Cone: {
      const double toBase = centre.y() + 0.5 * body.height;
      const double toSide = (0.5 * body.height - centre.y()) * coneSinHalfAngle(body) - radial;
      radius = std::min(toBase, toSide);
      break;
    }
  }
  // A centre of mass outside its shape still needs a sphere to sweep.
  return std::max(radius, 0.05 * smallestSize(body));
}

}  // namespace bench
