#pragma once
// The FCL adapter's FCL-free face. fcl_adapter.cpp is the only file that includes FCL; the rest
// of the library sees Tumble types only. Frames here are Tumble's (cone along +y).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <vector>

#include "tumble/collision/aabb.h"
#include "tumble/collision/manifold.h"
#include "tumble/collision/shape.h"

namespace tumble::collision::detail {

/// FCL's geometry for one Tumble shape (defined in fcl_adapter.cpp).
class FclShape;
using FclShapePtr = std::shared_ptr<const FclShape>;

FclShapePtr makeFclShape(const Shape& shape);

/// Hands out one FCL geometry per distinct shape, so a thousand equal boxes share one.
class FclShapeCache {
public:
  FclShapePtr get(const Shape& shape);

private:
  std::map<std::tuple<std::size_t, double, double, double>, FclShapePtr> m_shapes;
};

/// FCL's answer for one pair, turned into Tumble's convention.
struct FclContact {
  Vec3 normal = Vec3::UnitY();  ///< unit, world, from the first shape to the second
  double depth = 0.0;           ///< m, > 0 overlap, < 0 gap (speculative)
  Vec3 point = Vec3::Zero();    ///< m, world, midway between the surfaces
};

/// Overlap (FCL collide, GJK/MPR with libccd) or, failing that and with margin > 0, a gap up to
/// `margin` (FCL signed distance with libccd). `poseA`, `poseB` are the shapes' own frames.
std::optional<FclContact> fclContact(const FclShape& a, const Pose& poseA, const FclShape& b,
                                     const Pose& poseB, double margin);

/// FCL's dynamic AABB tree over the colliders. AABBs are given from outside (already inflated
/// by the margin), so the tree's pairs are exactly the pairs of overlapping given boxes.
class FclBroadphase {
public:
  FclBroadphase();
  ~FclBroadphase();
  FclBroadphase(const FclBroadphase&) = delete;
  FclBroadphase& operator=(const FclBroadphase&) = delete;

  void add(ColliderId id, const FclShapePtr& shape, const Pose& pose, const Aabb& box);
  void remove(ColliderId id);
  /// Writes the pose and box; the tree itself is refitted by update().
  void move(ColliderId id, const Pose& pose, const Aabb& box);
  /// One refit of the whole tree: FCL's per-object update is far slower.
  void update();
  /// Appends every pair of overlapping boxes that `accept` lets through, each once, a < b,
  /// in FCL's traversal order (the caller sorts), stopping after `limit` of them. Returns
  /// whether it stopped there (more pairs may exist). The traversal order depends only on the
  /// tree's history, so the pairs kept are the same on every run.
  bool collectPairs(const std::function<bool(ColliderId, ColliderId)>& accept, std::size_t limit,
                    std::vector<std::pair<ColliderId, ColliderId>>& out) const;

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace tumble::collision::detail
