#pragma once
// Collision geometry. Shapes know their size, volume and centroid; nothing here knows about mass.
//
// Frames: every shape's own frame is centred on its bounding box. A cone's axis is local +y with
// the apex up at +height/2 and the base disc at -height/2, so its centroid is at -height/4.

#include <type_traits>
#include <utility>
#include <variant>

#include "tumble/math.h"

namespace tumble::collision {

/// A ball centred on its frame's origin.
struct Sphere {
  double radius = 0.5;  ///< m
};

/// A cuboid centred on its frame's origin, edges along the local axes.
struct Box {
  Vec3 halfExtents = Vec3::Constant(0.5);  ///< m, half the edge lengths along local x, y, z
};

/// A solid right circular cone about local +y, apex at +height/2 and base at -height/2.
struct Cone {
  double radius = 0.5;  ///< m, base radius
  double height = 1.0;  ///< m, base to apex along local +y
};

/// Any shape Tumble collides, held by value; sizes are checked by `validate`, not on assignment.
using Shape = std::variant<Sphere, Box, Cone>;

namespace detail {
/// One callable whose overloads are the handlers' call operators: what visitShape visits with.
template <class... Handlers>
struct Overloaded : Handlers... {
  using Handlers::operator()...;  ///< every handler's call operator, side by side
};
}  // namespace detail

/// Calls the handler that takes the shape's own alternative (`const Sphere&`, `const Box&` or
/// `const Cone&`) and returns what it returns; one generic handler (`const auto&`) may serve all.
/// It is the one way the libraries branch on a shape's kind, so that a new alternative is a
/// compile error wherever it is not yet handled.
template <class... Handlers>
decltype(auto) visitShape(const Shape& shape, Handlers&&... handlers) {
  return std::visit(
      detail::Overloaded<std::remove_cvref_t<Handlers>...>{std::forward<Handlers>(handlers)...},
      shape);
}

/// m: the largest accepted radius, height or half extent. libccd's penetration search stops
/// converging for shapes far larger than this (a 1e9 m cone misses plain overlaps).
inline constexpr double kMaxShapeSize = 1e5;

/// Throws tumble::Error naming `field` (e.g. "shape.box.half_extents[1]") if a size is not a
/// finite number in (0, kMaxShapeSize].
void validate(const Shape& shape, const char* field = "shape");

/// m^3
double volume(const Shape& shape);

/// The centroid of the solid in the shape's own frame, m. Zero except for the cone.
Vec3 centroid(const Shape& shape);

/// The local pose that puts a collider's body origin at the shape's centroid: translate(-centroid).
/// For a cone that is (0, +height/4, 0); for spheres and boxes the identity.
Pose centroidLocalPose(const Shape& shape);

/// "sphere", "box" or "cone".
const char* shapeName(const Shape& shape);

}  // namespace tumble::collision
