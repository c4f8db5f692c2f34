// The broadphase's full rebuild through a uniform grid. A sweep along one axis tests every pair
// whose boxes overlap along that axis: about n^(5/3) tests for a pile as deep as it is wide,
// n^(3/2) for one of a fixed depth, so that a 100,000-sphere pile's collide stage took up to
// 1.5 s a step. A grid tests only boxes that share a cell, so the work grows with n. The pairs
// are exactly the sweep's, in the same (a, b) order: the choice between them is one of speed
// only.

#include <algorithm>
#include <cmath>

#include "broadphase.h"

namespace tumble::collision::detail {
namespace {

double largestExtent(const Aabb& box) { return (box.max - box.min).maxCoeff(); }

// Cell coordinates stay exact integers in a double, and in an int64, this far out.
constexpr double kMaxCellIndex = 0x1p52;

struct CellRange {
  std::int64_t lo[3], hi[3];
};

}  // namespace

bool Broadphase::gridPairs(bool useFat, std::size_t limit, std::vector<FatPair>& out) {
  out.clear();
  const auto boxOf = [&](std::uint32_t i) -> const Aabb& { return this->boxOf(i, useFat); };
  // The live proxies by id: each proxy's pairs with higher ids are found in turn, so the pairs
  // come out sorted by (a, b) without sorting them.
  listLiveProxies();
  if (order_.size() < 2) return true;
  const auto bySweep = [&] {
    if (sweep(useFat, limit, out)) return true;
    out.clear();
    return false;
  };
  std::sort(order_.begin(), order_.end(),
            [&](std::uint32_t x, std::uint32_t y) { return proxies_[x].id < proxies_[y].id; });

  // Cells twice the median box: a typical box reaches into one or two cells along each axis.
  // Boxes more than four cells across (floors, walls) are tested against every proxy instead.
  gridExtents_.clear();
  for (const std::uint32_t slot : order_) gridExtents_.push_back(largestExtent(boxOf(slot)));
  const auto median = gridExtents_.begin() + static_cast<std::ptrdiff_t>(gridExtents_.size() / 2);
  std::nth_element(gridExtents_.begin(), median, gridExtents_.end());
  const double cell = 2.0 * *median;
  if (!(cell > 0.0) || !std::isfinite(cell)) return bySweep();
  const double inverse = 1.0 / cell;
  const auto cellOf = [&](double coordinate) {
    return static_cast<std::int64_t>(std::floor(coordinate * inverse));
  };
  const auto rangeOf = [&](const Aabb& box) {
    CellRange r;
    for (int k = 0; k < 3; ++k) {
      r.lo[k] = cellOf(box.min[k]);
      r.hi[k] = cellOf(box.max[k]);
    }
    return r;
  };

  gridEntries_.clear();
  largeProxies_.clear();
  for (const std::uint32_t slot : order_) {
    const Aabb& box = boxOf(slot);
    if (largestExtent(box) > 4.0 * cell) {
      largeProxies_.push_back(slot);
      continue;
    }
    // Beyond this the cells' indices would no longer be exact: a grid that coarse for boxes
    // that far out is the sweep's job.
    if (!((box.min.cwiseAbs().maxCoeff() * inverse) < kMaxCellIndex &&
          (box.max.cwiseAbs().maxCoeff() * inverse) < kMaxCellIndex)) {
      return bySweep();
    }
    const CellRange r = rangeOf(box);
    for (std::int64_t x = r.lo[0]; x <= r.hi[0]; ++x)
      for (std::int64_t y = r.lo[1]; y <= r.hi[1]; ++y)
        for (std::int64_t z = r.lo[2]; z <= r.hi[2]; ++z) gridEntries_.push_back({x, y, z, slot});
  }
  const auto byCell = [](const GridEntry& e, const GridEntry& f) {
    if (e.x != f.x) return e.x < f.x;
    if (e.y != f.y) return e.y < f.y;
    if (e.z != f.z) return e.z < f.z;
    return e.slot < f.slot;
  };
  std::sort(gridEntries_.begin(), gridEntries_.end(), byCell);

  const auto emit = [&](std::uint32_t slot) {
    // The proxy's pairs, by the other proxy's id.
    std::sort(gridCandidates_.begin(), gridCandidates_.end(),
              [&](std::uint32_t x, std::uint32_t y) { return proxies_[x].id < proxies_[y].id; });
    for (const std::uint32_t other : gridCandidates_) {
      if (out.size() == limit) return false;
      out.push_back({proxies_[slot].id, proxies_[other].id, slot, other});
    }
    return true;
  };
  const auto makePair = [&](std::uint32_t p, std::uint32_t q) {
    return proxies_[q].id > proxies_[p].id && boxOf(p).overlaps(boxOf(q)) &&
           accepts(proxies_[p], proxies_[q]);
  };
  for (const std::uint32_t p : order_) {
    gridCandidates_.clear();
    const Aabb& box = boxOf(p);
    if (largestExtent(box) > 4.0 * cell) {
      for (const std::uint32_t q : order_) {
        if (makePair(p, q)) gridCandidates_.push_back(q);
      }
      if (!emit(p)) return false;
      continue;
    }
    for (const std::uint32_t q : largeProxies_) {
      if (makePair(p, q)) gridCandidates_.push_back(q);
    }
    const CellRange r = rangeOf(box);
    for (std::int64_t x = r.lo[0]; x <= r.hi[0]; ++x) {
      for (std::int64_t y = r.lo[1]; y <= r.hi[1]; ++y) {
        for (std::int64_t z = r.lo[2]; z <= r.hi[2]; ++z) {
          auto it = std::lower_bound(gridEntries_.begin(), gridEntries_.end(),
                                     GridEntry{x, y, z, 0}, byCell);
          for (; it != gridEntries_.end() && it->x == x && it->y == y && it->z == z; ++it) {
            const std::uint32_t q = it->slot;
            if (!makePair(p, q)) continue;
            // Two boxes that overlap share every cell their overlap reaches into; the pair is
            // taken in the one that holds the overlap's lowest corner, and so only once.
            const Aabb& other = boxOf(q);
            if (cellOf(std::max(box.min.x(), other.min.x())) == x &&
                cellOf(std::max(box.min.y(), other.min.y())) == y &&
                cellOf(std::max(box.min.z(), other.min.z())) == z) {
              gridCandidates_.push_back(q);
            }
          }
        }
      }
    }
    if (!emit(p)) return false;
  }
  return true;
}

}  // namespace tumble::collision::detail
