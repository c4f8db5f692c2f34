#pragma once
// A collision world's state as plain values, so that the engine can undo a refused step and save
// or restore a whole world. Everything a later update() reads is here; the broadphase is not, since
// it is rebuilt from the colliders and the sorted pair list does not depend on its shape.

#include <cstdint>
#include <vector>

#include "tumble/collision/manifold.h"
#include "tumble/collision/shape.h"
#include "tumble/math.h"

namespace tumble::collision {

/// Bits a collider belongs to or collides with when nothing narrower is given: all of them.
inline constexpr std::uint32_t kAllGroups = 0xFFFFFFFFu;

/// The most worker threads a collision world (and an engine world) accepts.
inline constexpr int kMaxThreads = 256;

/// Tuning that CollisionWorld::update() reads.
struct CollisionSettings {
  /// m. Pairs closer than this are reported with negative depth so that a solver can stop a fast
  /// body before it passes through a thin one; manifolds separating further are dropped.
  double speculativeMargin = 0.02;

  /// Every field equal.
  friend bool operator==(const CollisionSettings&, const CollisionSettings&) = default;
};

/// A pair of colliders (a candidate pair, or one an engine names in its contact events); a < b.
struct ContactPair {
  ColliderId a = 0;          ///< the lower collider id
  ColliderId b = 0;          ///< the higher collider id
  std::uint64_t ownerA = 0;  ///< the engine's body handle of a
  std::uint64_t ownerB = 0;  ///< the engine's body handle of b
  /// Orders by (a, b), then owners.
  auto operator<=>(const ContactPair&) const = default;
};

/// What one update() changes: the manifolds (with the poses they were built at, which the pair
/// cache reads) and the candidate pairs, plus the settings.
struct ContactState {
  CollisionSettings settings;           ///< m, as CollisionWorld::settings()
  std::vector<Manifold> manifolds;      ///< sorted by (a, b), as CollisionWorld::manifolds()
  std::vector<ContactPair> candidates;  ///< as CollisionWorld::candidatePairs()
};

/// One collider, with the pose it was last given.
struct ColliderRecord {
  ColliderId id = 0;       ///< its handle, kept so that manifolds and bodies still name it
  Shape shape = Sphere{};  ///< its geometry
  /// m and unit quaternion: the shape's frame in its body's frame
  Pose localPose;
  Pose worldPose;                   ///< m and unit quaternion: the shape's frame in the world
  std::uint64_t owner = 0;          ///< the engine's body handle
  bool isStatic = false;            ///< static-vs-static pairs are skipped
  std::uint32_t group = 1;          ///< the categories it belongs to (bits)
  std::uint32_t mask = kAllGroups;  ///< the categories it collides with (bits)
};

/// The whole collision world: colliders in ascending id order, the next id to hand out, and the
/// contact state.
struct CollisionState {
  ColliderId nextId = 1;                  ///< every id below it has been issued, none at or above
  std::vector<ColliderRecord> colliders;  ///< ascending id, each id once
  ContactState contacts;                  ///< manifolds, candidates and settings
};

/// Throws tumble::Error naming the field (e.g. "colliders[2].shape.cone.radius = -1: ...") for
/// a state that CollisionWorld::importState would refuse: ids out of order or at or past next_id,
/// a shape or pose out of range, manifolds and pair lists unsorted or naming a collider's owner
/// wrongly, non-finite contact values.
void validate(const CollisionState& state);

}  // namespace tumble::collision
