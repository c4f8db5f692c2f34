#pragma once
// Colliders for tests that drive a CollisionWorld by hand: a static floor and a moving body.

#include <cstdint>

#include "geometry_oracle.h"
#include "tumble/collision/collision_world.h"

namespace tumble::collision::test {

/// A 10 x 1 x 10 m static box whose top face is the plane y = 0, owned by body 100.
inline ColliderDef ground() {
  ColliderDef def;
  def.shape = Box{Vec3(5.0, 0.5, 5.0)};
  def.bodyPose = at(Vec3(0.0, -0.5, 0.0));
  def.isStatic = true;
  def.owner = 100;
  return def;
}

/// A moving collider of `shape` at `pose`, owned by `owner`.
inline ColliderDef body(const Shape& shape, const Pose& pose, std::uint64_t owner) {
  ColliderDef def;
  def.shape = shape;
  def.bodyPose = pose;
  def.owner = owner;
  return def;
}

}  // namespace tumble::collision::test
