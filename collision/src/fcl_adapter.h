#pragma once
// The FCL adapter's FCL-free face. fcl_adapter.cpp is the only file that includes FCL; the rest
// of the library sees Tumble types only. Frames here are Tumble's (cone along +y).

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "shapes/shape_kind.h"

#include "tumble/collision/aabb.h"
#include "tumble/collision/manifold.h"
#include "tumble/collision/shape.h"

namespace tumble::collision::detail {

/// FCL's geometry for one Tumble shape (defined in fcl_adapter.cpp).
class FclShape;
using FclShapePtr = std::shared_ptr<const FclShape>;

/// FCL's geometry for the primitive `key` names (each shape's file gives its key).
FclShapePtr makeFclShape(const FclGeometryKey& key);
FclShapePtr makeFclShape(const Shape& shape);

/// Hands out one FCL geometry per distinct shape, so a thousand equal boxes share one.
class FclShapeCache {
public:
  FclShapePtr get(const Shape& shape);

private:
  std::map<FclGeometryKey, FclShapePtr> shapes_;
};

/// FCL's answer for one pair, turned into Tumble's convention.
struct FclContact {
  Vec3 normal = Vec3::UnitY();  ///< unit, world, from the first shape to the second
  double depth = 0.0;           ///< m, > 0 overlap, < 0 gap (speculative)
  Vec3 point = Vec3::Zero();    ///< m, world, midway between the surfaces
};

/// What FCL's distance said of a pair: whether it found it apart beyond the margin, and which
/// way. Its distance itself, an upper bound that GJK can leave millimetres high, is not kept.
struct FclApart {
  bool found = false;             ///< FCL measured the pair apart beyond the margin
  Vec3 direction = Vec3::Zero();  ///< unit, from A's nearest point to B's; zero if they give none
};

/// Overlap (FCL collide, GJK/MPR with libccd) or, failing that and with margin > 0, a gap up to
/// `margin` (FCL signed distance with libccd). `poseA`, `poseB` are the shapes' own frames.
/// When FCL measured the pair apart beyond the margin, `*apart` (if given) is set to what it said.
std::optional<FclContact> fclContact(const FclShape& a, const Pose& poseA, const FclShape& b,
                                     const Pose& poseB, double margin, FclApart* apart = nullptr);

}  // namespace tumble::collision::detail
