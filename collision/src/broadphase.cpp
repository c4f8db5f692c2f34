#include "broadphase.h"

#include <algorithm>

#include "tumble/internal/assert.h"

namespace tumble::collision::detail {
namespace {

// Dirty proxies that updateFatPairs takes on; more go to a rebuild. Each is tested against every
// proxy, about 1.5 ns a test, where the grid's rebuild takes about 0.3 us a proxy (measured on
// a 100,000-sphere pile): they cost the same at about 200.
constexpr std::size_t kMostDirtyForUpdate = 192;

bool contains(const Aabb& outer, const Aabb& inner) {
  return (outer.min.array() <= inner.min.array()).all() &&
         (inner.max.array() <= outer.max.array()).all();
}

}  // namespace

std::uint32_t Broadphase::add(ColliderId id, const Collider* collider, const ProxyFilter& filter,
                              const Aabb& box) {
  std::uint32_t slot;
  if (free_.empty()) {
    slot = static_cast<std::uint32_t>(proxies_.size());
    proxies_.emplace_back();  // not dirty
    boxes_.emplace_back();
  } else {
    slot = free_.back();
    free_.pop_back();
  }
  // A slot emptied since the last update is still listed as dirty; it stays listed once.
  const bool listed = proxies_[slot].dirty;
  proxies_[slot] = {id, collider, filter, box.inflated(kFatAllowance), true, listed};
  boxes_[slot] = box;
  ++liveCount_;
  markDirty(slot);
  return slot;
}

void Broadphase::remove(std::uint32_t slot) {
  TUMBLE_ASSERT(slot < proxies_.size() && proxies_[slot].alive);
  proxies_[slot].alive = false;
  markDirty(slot);  // its pairs go at the next update
  free_.push_back(slot);
  --liveCount_;
}

void Broadphase::move(std::uint32_t slot, const Aabb& box, const Vec3& travel) {
  TUMBLE_ASSERT(slot < proxies_.size() && proxies_[slot].alive);
  Proxy& p = proxies_[slot];
  boxes_[slot] = box;
  const Vec3 ahead = kFatTravelSteps * travel;
  // A fat box made while its body fell reaches a few steps' fall below it, and would keep the
  // body paired with every neighbour down there once it rests inside it: one much wider than a
  // new one would be is made again (Box2D's rule for its tree's boxes).
  const auto oversized = [&] {
    const Vec3 newWidth = (box.max - box.min).array() + 2.0 * kFatAllowance + ahead.array().abs();
    return ((p.fat.max - p.fat.min) - newWidth).maxCoeff() > kFatOversize;
  };
  if (!contains(p.fat, box) || oversized()) {
    p.fat = box.inflated(kFatAllowance);
    p.fat.min += ahead.cwiseMin(0.0);
    p.fat.max += ahead.cwiseMax(0.0);
    markDirty(slot);
  }
}

void Broadphase::markDirty(std::uint32_t slot) {
  if (!proxies_[slot].dirty) {
    proxies_[slot].dirty = true;
    dirty_.push_back(slot);
  }
}

bool Broadphase::updateFatPairs(std::size_t limit) {
  // A pair of a dirty slot goes, as does one whose slot was emptied and filled again (its id
  // no longer matches).
  const auto stale = [&](const FatPair& f) {
    const Proxy& p = proxies_[f.proxyA];
    const Proxy& q = proxies_[f.proxyB];
    return p.dirty || q.dirty || !p.alive || !q.alive || p.id != f.a || q.id != f.b;
  };
  fatPairs_.erase(std::remove_if(fatPairs_.begin(), fatPairs_.end(), stale), fatPairs_.end());
  newPairs_.clear();
  for (const std::uint32_t i : dirty_) {
    const Proxy& p = proxies_[i];
    if (!p.alive) {
      continue;
    }
    for (std::uint32_t j = 0; j < proxies_.size(); ++j) {
      const Proxy& q = proxies_[j];
      // Two dirty proxies meet once, from the lower slot.
      if (j == i || !q.alive || (q.dirty && j < i) || !p.fat.overlaps(q.fat) || !accepts(p, q)) {
        continue;
      }
      if (fatPairs_.size() + newPairs_.size() == limit) {
        return false;
      }
      if (p.id < q.id) {
        newPairs_.push_back({p.id, q.id, i, j});
      } else {
        newPairs_.push_back({q.id, p.id, j, i});
      }
    }
  }
  const auto byIds = [](const FatPair& x, const FatPair& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  };
  std::sort(newPairs_.begin(), newPairs_.end(), byIds);
  const auto middle = static_cast<std::ptrdiff_t>(fatPairs_.size());
  fatPairs_.insert(fatPairs_.end(), newPairs_.begin(), newPairs_.end());
  std::inplace_merge(fatPairs_.begin(), fatPairs_.begin() + middle, fatPairs_.end(), byIds);
  return true;
}

bool Broadphase::accepts(const Proxy& x, const Proxy& y) const {
  if (x.filter.isStatic && y.filter.isStatic) {
    return false;
  }
  if (x.filter.owner == y.filter.owner) {
    return false;
  }
  return (x.filter.group & y.filter.mask) != 0 && (y.filter.group & x.filter.mask) != 0;
}

void Broadphase::listLiveProxies() {
  order_.clear();
  for (std::uint32_t i = 0; i < proxies_.size(); ++i) {
    if (proxies_[i].alive) {
      order_.push_back(i);
    }
  }
}

bool Broadphase::sweep(bool useFat, std::size_t limit, std::vector<FatPair>& out) {
  out.clear();
  const auto boxOf = [&](std::uint32_t i) -> const Aabb& { return this->boxOf(i, useFat); };
  listLiveProxies();
  // Ties by id, so the order (and, at the limit, the pairs kept) depends on the boxes alone.
  std::sort(order_.begin(), order_.end(), [&](std::uint32_t x, std::uint32_t y) {
    const double mx = boxOf(x).min.x(), my = boxOf(y).min.x();
    return mx != my ? mx < my : proxies_[x].id < proxies_[y].id;
  });
  for (std::size_t i = 0; i < order_.size(); ++i) {
    const Proxy& p = proxies_[order_[i]];
    const Aabb& pb = boxOf(order_[i]);
    for (std::size_t j = i + 1; j < order_.size(); ++j) {
      const Aabb& qb = boxOf(order_[j]);
      if (qb.min.x() > pb.max.x()) {
        break;
      }
      const Proxy& q = proxies_[order_[j]];
      if (!pb.overlaps(qb) || !accepts(p, q)) {
        continue;
      }
      if (out.size() == limit) {
        return false;
      }
      if (p.id < q.id) {
        out.push_back({p.id, q.id, order_[i], order_[j]});
      } else {
        out.push_back({q.id, p.id, order_[j], order_[i]});
      }
    }
  }
  std::sort(out.begin(), out.end(),
            [](const FatPair& x, const FatPair& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return true;
}

bool Broadphase::pairs(std::size_t limit, std::vector<Pair>& out) {
  out.clear();
  if (!dirty_.empty()) {
    // Each dirty proxy is tested against every other: past an eighth of them, or past
    // kMostDirtyForUpdate, a rebuild is cheaper.
    if (fatPairsValid_ && dirty_.size() <= kMostDirtyForUpdate && 8 * dirty_.size() <= liveCount_) {
      fatPairsValid_ = updateFatPairs(limit);
    } else {
      fatPairsValid_ = false;
    }
    for (const std::uint32_t i : dirty_) {
      proxies_[i].dirty = false;
    }
    dirty_.clear();
  }
  if (!fatPairsValid_) {
    // A fat set past the limit is not kept: the given boxes are swept directly until it fits.
    fatPairsValid_ = gridPairs(true, limit, fatPairs_);
  }
  if (fatPairsValid_) {
    // Every kept pair is written and only the overlapping ones are counted: in a resting pile
    // about half the kept pairs overlap, a branch on each that the processor could not foresee.
    out.resize(fatPairs_.size());
    std::size_t found = 0;
    for (const FatPair& f : fatPairs_) {
      const Aabb& x = boxes_[f.proxyA];
      const Aabb& y = boxes_[f.proxyB];
      const bool overlap = (x.min.x() <= y.max.x()) & (y.min.x() <= x.max.x()) &
                           (x.min.y() <= y.max.y()) & (y.min.y() <= x.max.y()) &
                           (x.min.z() <= y.max.z()) & (y.min.z() <= x.max.z());
      out[found] = {f.a, f.b, proxies_[f.proxyA].collider, proxies_[f.proxyB].collider};
      found += overlap ? 1 : 0;
    }
    out.resize(found);
    // The fat pairs number at most `limit`, so the given ones do too.
    return false;
  }
  std::vector<FatPair> tight;
  const bool complete = sweep(false, limit, tight);
  if (!complete) {
    std::sort(tight.begin(), tight.end(), [](const FatPair& x, const FatPair& y) {
      return x.a != y.a ? x.a < y.a : x.b < y.b;
    });
  }
  for (const FatPair& f : tight) {
    out.push_back({f.a, f.b, proxies_[f.proxyA].collider, proxies_[f.proxyB].collider});
  }
  return !complete;
}

}  // namespace tumble::collision::detail
