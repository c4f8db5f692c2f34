#pragma once
// Pairs whose contact has a closed form: two balls, and a ball with a box. Their exact answer
// costs less than the pair cache's test of whether a stored one still holds, so the collision
// world asks it every update, and the narrowphase asks it before FCL.

#include <cstdint>

#include "tumble/collision/manifold.h"
#include "tumble/collision/shape.h"

namespace tumble::collision::detail {

/// The shapes that take part in a closed form.
enum class Solid : std::uint8_t { Other, Ball, Box };

/// A shape as a closed form reads it, and where it is.
struct PlacedSolid {
  Solid solid = Solid::Other;
  /// m: a ball's radius in x; a box's half extents.
  Vec3 size = Vec3::Zero();
  const Vec3* origin = nullptr;    ///< m, world: the shape frame's origin
  const Mat3* rotation = nullptr;  ///< the shape frame's rotation into the world
};

/// The kind and size a closed form reads of `shape`.
void describeSolid(const Shape& shape, Solid& solid, Vec3& size);

/// Whether a pair of these has a contact in closed form: a ball with a ball or a box.
inline bool hasClosedForm(Solid a, Solid b) {
  return (a == Solid::Ball && b != Solid::Other) || (b == Solid::Ball && a != Solid::Other);
}

enum class ClosedFormAnswer : std::uint8_t {
  Apart,     ///< beyond the margin; `*apartBy` has the gap
  Touching,  ///< `out` holds the contact
  Undecided  ///< two concentric balls, which have no line of centres: the narrowphase decides
};

/// The contact of a pair with hasClosedForm(): the normal from A to B, one point midway between
/// the surfaces, its depth (> 0 overlapping, down to -margin apart), and the anchors in the
/// shapes' own frames, each on its own surface to round-off. `out` gets its normal, tangents and
/// point (refreshedFrom kNotRefreshed) and nothing else. The tangents are copied from `last`
/// where its normal is the same, as tangentBasis would give them again.
ClosedFormAnswer closedFormContact(const PlacedSolid& a, const PlacedSolid& b, double margin,
                                   Manifold& out, double* apartBy = nullptr,
                                   const Manifold* last = nullptr);

}  // namespace tumble::collision::detail
