#pragma once
// A BodySpec's shape as Bullet collision shapes, placed in the body's centre-of-mass frame.

#include <memory>

#include "bench_types.h"

class btCollisionShape;
class btCompoundShape;
class btConvexInternalShape;

namespace bench {

/// Bullet inflates convex shapes by a collision margin. The margin is kept (GJK needs it to stay
/// off its slower penetration-depth path) but the shapes are shrunk so that the inflated faces lie
/// where the spec puts them: only the edges, the cone's rim and its apex are rounded by the margin.
class BulletShape {
public:
  explicit BulletShape(const BodySpec& body);
  ~BulletShape();
  BulletShape(const BulletShape&) = delete;
  BulletShape& operator=(const BulletShape&) = delete;

  /// The shape to give the body: the primitive itself, or a compound that holds it off centre.
  btCollisionShape* root() const;

private:
  std::unique_ptr<btConvexInternalShape> primitive_;
  std::unique_ptr<btCompoundShape> compound_;
};

/// The margin used for `body`'s shape (the radius for a sphere, whose margin is the whole shape).
double bulletMargin(const BodySpec& body);

/// The radius of the largest sphere about the centre of mass that fits inside the shape: the size
/// of the swept sphere that continuous collision casts.
double inscribedRadius(const BodySpec& body);

}  // namespace bench
