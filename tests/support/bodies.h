#pragma once
// Small builders for the solver tests: a ground slab, cubes, spheres, tilted slopes.

#include <cmath>
#include <numbers>

#include "tumble/world.h"

namespace tumble::testing {

/// A static slab 40 m wide with its top face at y = 0 (the ground is a box, never a plane).
inline BodyDef groundSlab(double friction = 0.5, double restitution = 0.0) {
  BodyDef def;
  def.name = "ground";
  def.type = BodyType::Static;
  def.shape = collision::Box{Vec3(20.0, 0.5, 20.0)};
  def.position = Vec3(0.0, -0.5, 0.0);
  def.friction = friction;
  def.restitution = restitution;
  return def;
}

/// A static box, for the walls and floors of bins and boxes.
inline BodyDef staticBox(const Vec3& halfExtents, const Vec3& position) {
  BodyDef def;
  def.type = BodyType::Static;
  def.shape = collision::Box{halfExtents};
  def.position = position;
  return def;
}

inline BodyDef cube(const Vec3& position, double halfSide = 0.5, double mass = 1.0) {
  BodyDef def;
  def.name = "cube";
  def.shape = collision::Box{Vec3::Constant(halfSide)};
  def.mass = mass;
  def.position = position;
  return def;
}

inline BodyDef ball(const Vec3& position, double radius = 0.5, double mass = 1.0) {
  BodyDef def;
  def.name = "ball";
  def.shape = collision::Sphere{radius};
  def.mass = mass;
  def.position = position;
  return def;
}

/// A named cube of half side 0.25 m (1 kg when dynamic) of any type: the small
/// worlds the snapshot tests take apart.
inline BodyDef namedCube(const char* name, const Vec3& position,
                         BodyType type = BodyType::Dynamic) {
  BodyDef def;
  def.name = name;
  def.type = type;
  def.shape = collision::Box{Vec3(0.25, 0.25, 0.25)};
  def.position = position;
  return def;
}

inline double degrees(double d) { return d * std::numbers::pi / 180.0; }

}  // namespace tumble::testing
