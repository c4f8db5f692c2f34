#pragma once
// The broadphase: every pair of colliders whose margin-grown boxes overlap, sorted by id.
//
// Each proxy keeps, besides the box it was last given, a fat box grown by a motion allowance.
// The fat boxes' overlapping pairs are kept from update to update; only the pairs of a proxy
// whose box left its fat box, or whose fat box has grown much wider than a new one would be (or
// which came or went), are found again, against every other proxy, and when many did, all are
// swept again. Each update filters the kept pairs with the given boxes,
// so the pairs reported are exactly the pairs of overlapping given boxes, while a resting pile
// costs one box test per kept pair.

#include <cstdint>
#include <utility>
#include <vector>

#include "tumble/collision/aabb.h"
#include "tumble/collision/manifold.h"

namespace tumble::collision::detail {

struct Collider;

/// m: how far a box may move past where its fat box was made before the fat box is made again.
inline constexpr double kFatAllowance = 0.02;
/// A new fat box also reaches this many steps' travel ahead of its box, so that a body that
/// falls or flies leaves it every few steps instead of every step: a falling pile otherwise
/// rebuilds the whole grid each step. Only the cost depends on it: the pairs reported are those of
/// the given boxes.
inline constexpr double kFatTravelSteps = 4.0;
/// m: how much wider than a new one, along some axis, a fat box may be before it is made again.
/// A fat box shrinks only when it is this much too wide, so a body slowing down remakes it a few
/// times, not at every step.
inline constexpr double kFatOversize = 4.0 * kFatAllowance;

/// Which pairs the broadphase never reports: static with static, one owner, groups and masks.
struct ProxyFilter {
  std::uint64_t owner = 0;
  bool isStatic = false;
  std::uint32_t group = 1;
  std::uint32_t mask = 0xFFFFFFFFu;
};

class Broadphase {
public:
  struct Pair {
    ColliderId a;  ///< the lower id
    ColliderId b;
    const Collider* colliderA;
    const Collider* colliderB;
  };

  /// The grid cells a box reaches into, per axis (broadphase_grid.cpp).
  struct CellRange {
    std::int64_t lo[3], hi[3];
  };

  /// Adds a proxy and returns its slot, by which it is moved and removed. `collider` is handed
  /// back with the pairs; it must outlive the proxy.
  std::uint32_t add(ColliderId id, const Collider* collider, const ProxyFilter& filter,
                    const Aabb& box);
  void remove(std::uint32_t slot);
  /// The proxy's box becomes `box`; its fat box only when `box` left it or it grew much larger
  /// than a new one. `travel` (m) is how far the proxy is expected to move over the coming step,
  /// which the new fat box reaches ahead.
  void move(std::uint32_t slot, const Aabb& box, const Vec3& travel = Vec3::Zero());

  /// Replaces `out` with every pair of overlapping boxes the filters let through, sorted by
  /// (a, b), each once, stopping at `limit` of them. Returns whether it stopped there (more
  /// pairs may exist); which pairs are kept then depends only on the boxes.
  bool pairs(std::size_t limit, std::vector<Pair>& out);

private:
  struct Proxy {
    ColliderId id = 0;
    const Collider* collider = nullptr;
    ProxyFilter filter;
    Aabb fat;
    bool alive = false;
    // Its fat box was made (or it came) since the pairs were last brought up to date.
    bool dirty = false;
  };
  struct FatPair {
    ColliderId a;
    ColliderId b;
    std::uint32_t proxyA;
    std::uint32_t proxyB;
  };

  /// Sweeps all proxies' fat boxes (or given boxes, with `useFat` false) along x; false when
  /// more than `limit` pairs were found (`out` then holds `limit`, the first in sweep order).
  bool sweep(bool useFat, std::size_t limit, std::vector<FatPair>& out);
  /// The same pairs as sweep(), sorted by (a, b), found through a uniform grid
  /// (broadphase_grid.cpp); false when there are more than `limit` (`out` is then of no use).
  bool gridPairs(bool useFat, std::size_t limit, std::vector<FatPair>& out);
  bool accepts(const Proxy& x, const Proxy& y) const;
  const Aabb& boxOf(std::uint32_t slot, bool useFat) const {
    return useFat ? proxies_[slot].fat : boxes_[slot];
  }
  /// order_ becomes the live proxies' slots, in slot order.
  void listLiveProxies();
  void markDirty(std::uint32_t slot);
  /// Brings the kept fat pairs up to date for the dirty proxies alone; false (nothing kept)
  /// when that would pass `limit`.
  bool updateFatPairs(std::size_t limit);

  std::vector<Proxy> proxies_;
  // Each proxy's box, by slot, apart from the rest of it: every update tests each kept pair's two
  // boxes, and side by side they stay in the nearest cache.
  std::vector<Aabb> boxes_;
  std::vector<std::uint32_t> free_;
  std::size_t liveCount_ = 0;
  std::vector<std::uint32_t> order_;  // live proxies by fat box min x, reused between sweeps
  std::vector<FatPair> fatPairs_;     // sorted by (a, b)
  std::vector<FatPair> newPairs_;     // scratch for updateFatPairs
  std::vector<std::uint32_t> dirty_;  // slots with `dirty` set
  // gridPairs' workspace, kept so that its room is reused.
  struct GridCell {
    std::int64_t x, y, z;
    std::uint32_t first;  // its proxies, in gridEntries_
    std::uint32_t count;
    std::uint32_t done;  // of them, those whose pairs have been found
    bool used;
  };
  struct GridEntry {
    Aabb box;  // a copy, so that a cell's boxes lie side by side
    std::uint32_t slot;
  };
  std::vector<CellRange> gridRanges_;  // by slot
  std::vector<GridCell> gridCells_;    // an open-addressing table, a power of two long
  std::vector<GridEntry> gridEntries_;
  std::vector<std::uint32_t> largeProxies_, gridCandidates_;
  std::vector<double> gridExtents_;
  GridCell& gridCell(std::int64_t x, std::int64_t y, std::int64_t z);
  bool fatPairsValid_ = false;
};

}  // namespace tumble::collision::detail
