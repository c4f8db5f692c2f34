#pragma once
// The supporting feature of a shape along a direction: the vertex, edge or face (as a convex
// polygon) that lies furthest that way. Manifolds are built by clipping two of these; each shape's
// own file (shapes/*_shape.h) finds its features.

#include <array>
#include <cmath>
#include <cstddef>

#include "tumble/math.h"

namespace tumble::collision::detail {

/// The most vertices a feature has: the cone's base disc (shapes/cone_shape.h).
inline constexpr std::size_t kMaxFeatureVertices = 16;

/// Directions within this angle of a face normal, an edge's normal plane or the cone's slant
/// normal select the face or edge rather than a vertex. Large enough that a resting body which
/// wobbles by round-off keeps its whole footprint; points the tilt lifts beyond the margin are
/// dropped later by their own depth.
inline constexpr double kFeatureAngle = 0.05;  // rad
inline const double kSinFeature = std::sin(kFeatureAngle);
inline const double kCosFeature = std::cos(kFeatureAngle);

struct Feature {
  std::array<Vec3, kMaxFeatureVertices> vertices{};  ///< world; a convex polygon in order when >= 3
  std::size_t count = 0;                             ///< 1 point, 2 segment, >= 3 polygon
  Vec3 faceNormal = Vec3::Zero();                    ///< world outward normal when count >= 3
  /// A sphere's point: exact only as far as the normal it came from is, unlike a vertex.
  bool fromNormal = false;
};

}  // namespace tumble::collision::detail
