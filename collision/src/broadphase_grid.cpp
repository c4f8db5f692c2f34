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

// A large box's range: no cell (it is tested against every proxy instead).
constexpr Broadphase::CellRange kNoCells{{1, 1, 1}, {0, 0, 0}};

std::uint64_t cellHash(std::int64_t x, std::int64_t y, std::int64_t z) {
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull;
  h ^= static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full;
  h ^= static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ull;
  return h ^ (h >> 29);
}

}  // namespace

// The cell's entry, made (empty) if it has none. The table is only ever looked up, never walked
// in its own order into any output, so which slot a cell hashes to cannot reach the pairs.
Broadphase::GridCell& Broadphase::gridCell(std::int64_t x, std::int64_t y, std::int64_t z) {
  const std::size_t mask = gridCells_.size() - 1;
  for (std::size_t i = cellHash(x, y, z) & mask;; i = (i + 1) & mask) {
    GridCell& cell = gridCells_[i];
    if (!cell.used) {
      cell = {x, y, z, 0, 0, 0, true};
      return cell;
    }
    if (cell.x == x && cell.y == y && cell.z == z) return cell;
  }
}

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

  // Each small box's cells, and how many entries the table will hold.
  gridRanges_.resize(proxies_.size());
  largeProxies_.clear();
  std::size_t entries = 0;
  for (const std::uint32_t slot : order_) {
    const Aabb& box = boxOf(slot);
    CellRange& r = gridRanges_[slot];
    if (largestExtent(box) > 4.0 * cell) {
      r = kNoCells;
      largeProxies_.push_back(slot);
      continue;
    }
    // Beyond this the cells' indices would no longer be exact: a grid that coarse for boxes
    // that far out is the sweep's job.
    if (!((box.min.cwiseAbs().maxCoeff() * inverse) < kMaxCellIndex &&
          (box.max.cwiseAbs().maxCoeff() * inverse) < kMaxCellIndex)) {
      return bySweep();
    }
    std::size_t cells = 1;
    for (int k = 0; k < 3; ++k) {
      r.lo[k] = cellOf(box.min[k]);
      r.hi[k] = cellOf(box.max[k]);
      cells *= static_cast<std::size_t>(r.hi[k] - r.lo[k] + 1);
    }
    entries += cells;
  }
  const auto isLarge = [&](std::uint32_t slot) {
    return gridRanges_[slot].lo[0] > gridRanges_[slot].hi[0];
  };
  const auto forEachCell = [](const CellRange& r, auto&& visit) {
    for (std::int64_t x = r.lo[0]; x <= r.hi[0]; ++x)
      for (std::int64_t y = r.lo[1]; y <= r.hi[1]; ++y)
        for (std::int64_t z = r.lo[2]; z <= r.hi[2]; ++z) visit(x, y, z);
  };
  // The table, at most half full: count each cell's proxies, give each cell its run of
  // gridEntries_, then fill the runs, in id order as the proxies come.
  std::size_t tableSize = 16;
  while (tableSize < 2 * entries) tableSize *= 2;
  gridCells_.assign(tableSize, GridCell{0, 0, 0, 0, 0, 0, false});
  for (const std::uint32_t slot : order_) {
    if (isLarge(slot)) continue;
    forEachCell(gridRanges_[slot], [&](auto x, auto y, auto z) { ++gridCell(x, y, z).count; });
  }
  std::uint32_t next = 0;
  for (GridCell& c : gridCells_) {
    c.first = next;
    next += c.count;
    c.count = 0;
  }
  gridEntries_.resize(entries);
  for (const std::uint32_t slot : order_) {
    if (isLarge(slot)) continue;
    forEachCell(gridRanges_[slot], [&](auto x, auto y, auto z) {
      GridCell& c = gridCell(x, y, z);
      gridEntries_[c.first + c.count++] = {boxOf(slot), slot};
    });
  }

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
    if (isLarge(p)) {
      for (const std::uint32_t q : order_) {
        if (makePair(p, q)) gridCandidates_.push_back(q);
      }
      if (!emit(p)) return false;
      continue;
    }
    for (const std::uint32_t q : largeProxies_) {
      if (makePair(p, q)) gridCandidates_.push_back(q);
    }
    const CellRange& r = gridRanges_[p];
    const Aabb& box = boxOf(p);
    forEachCell(r, [&](auto x, auto y, auto z) {
      // A cell lists its proxies in id order, and they come here in id order too: those after
      // p's own entry are the ones with higher ids.
      GridCell& c = gridCell(x, y, z);
      const std::uint32_t own = c.first + c.done++;
      for (std::uint32_t k = own + 1; k < c.first + c.count; ++k) {
        const GridEntry& entry = gridEntries_[k];
        const std::uint32_t q = entry.slot;
        if (!box.overlaps(entry.box) || !accepts(proxies_[p], proxies_[q])) continue;
        // Two boxes that overlap share every cell their overlap reaches into; the pair is taken
        // in the one that holds the overlap's lowest corner, and so only once. The cell of the
        // larger of two coordinates is the larger of their cells.
        const CellRange& other = gridRanges_[q];
        if (std::max(r.lo[0], other.lo[0]) == x && std::max(r.lo[1], other.lo[1]) == y &&
            std::max(r.lo[2], other.lo[2]) == z) {
          gridCandidates_.push_back(q);
        }
      }
    });
    if (!emit(p)) return false;
  }
  return true;
}

}  // namespace tumble::collision::detail
