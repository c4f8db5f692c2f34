#pragma once
// What each shape's own file provides. A shape is a plain struct in tumble/collision/shape.h and a
// specialisation ShapeKind<T> in shapes/T_shape.h that holds everything the libraries compute
// from it; shapes/shape_dispatch.h reaches them from a Shape through visitShape. Adding a shape is
// its struct, its file, and its line in shape_dispatch.h (plus its mass properties and its keys in
// the scene and snapshot codecs, which the engine keeps).
//
// A specialisation has, for a shape `s` of type T (frames are the shape's own unless a pose is
// given; a direction `u` in the shape's frame need not be unit length where it says so):
//
//   kName                        "sphere", the key in scene files and error messages
//   validate(s, prefix)          throws tumble::Error naming `prefix.field` for a bad size
//   volume(s)                    m^3
//   centroid(s)                  m
//   aabb(s, pose)                the exact world box
//   boundingHalfExtents(s)       the box about the frame's origin that holds the shape
//   kIsBall                      a ball of radius boundingHalfExtents(s).x() (exact separation)
//   reach(s), size(s)            the farthest point from the origin; the least radius, half
//                                extent or half height (what the pair cache tolerates, m)
//   supportFeature(s, pose, n)   the world feature furthest along the unit world direction n
//   supportReach(s, u)           max over the shape of u . x
//   faceDirections(s, pose, out) the world directions of its flat faces, up to 3; how many
//   kPolishNormal                MPR's normal for a pair with this shape needs polishing
//   rayCast(s, o, d)             the first hit of o + t d, d unit
//   fclGeometry(s)               the FCL primitive it is built as (fcl_adapter.cpp builds it)

#include <array>
#include <compare>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>

#include "../support_feature.h"
#include "tumble/collision/aabb.h"
#include "tumble/collision/shape.h"

namespace tumble::collision::detail {

/// Specialised once per shape, in the shape's own file.
template <class T>
struct ShapeKind;

/// The kind of the alternative a visitShape handler was called with.
template <class T>
using KindOf = ShapeKind<std::remove_cvref_t<T>>;

/// Throws tumble::Error naming `field` unless `value` is a finite size in (0, kMaxShapeSize].
void requirePositiveSize(double value, const std::string& field);

/// A ray's first hit in the shape's frame.
struct LocalRayHit {
  double t = std::numeric_limits<double>::infinity();  ///< m along the unit direction
  Vec3 normal = Vec3::UnitY();                         ///< outward, in the shape's frame
  bool inside = false;                                 ///< the origin lies inside the shape
};

/// The discriminant of a tangent ray is zero only up to round-off in its terms; treat that much
/// below zero as grazing so that a ray along a tangent line counts as a hit.
inline double grazingClamp(double discriminant, double scale) {
  if (discriminant < 0.0 && discriminant > -1e-12 * scale) {
    return 0.0;
  }
  return discriminant;
}

/// The FCL primitive a shape is made of and its parameters in FCL's terms: equal keys share one
/// FCL geometry. FCL's own frames (its cone runs along +z) are fcl_adapter.cpp's business.
struct FclGeometryKey {
  enum class Primitive : std::uint8_t { Sphere, Box, Cone };
  Primitive primitive = Primitive::Sphere;
  /// sphere: radius; box: the full edge lengths; cone: radius, height; unused ones are 0.
  std::array<double, 3> parameters{};

  auto operator<=>(const FclGeometryKey&) const = default;
};

}  // namespace tumble::collision::detail
