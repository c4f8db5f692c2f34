#include "broadphase.h"

#include <algorithm>

namespace tumble::collision::detail {
namespace {

bool contains(const Aabb& outer, const Aabb& inner) {
  return (outer.min.array() <= inner.min.array()).all() &&
         (inner.max.array() <= outer.max.array()).all();
}

}  // namespace

void Broadphase::add(ColliderId id, const Collider* collider, const ProxyFilter& filter,
                     const Aabb& box) {
  std::uint32_t slot;
  if (m_free.empty()) {
    slot = static_cast<std::uint32_t>(m_proxies.size());
    m_proxies.emplace_back();  // not dirty
  } else {
    slot = m_free.back();
    m_free.pop_back();
  }
  // A slot emptied since the last update is still listed as dirty; it stays listed once.
  const bool listed = m_proxies[slot].dirty;
  m_proxies[slot] = {id, collider, filter, box, box.inflated(kFatAllowance), true, listed};
  m_index[id] = slot;
  markDirty(slot);
}

void Broadphase::remove(ColliderId id) {
  auto it = m_index.find(id);
  if (it == m_index.end()) {
    return;
  }
  m_proxies[it->second].alive = false;
  markDirty(it->second);  // its pairs go at the next update
  m_free.push_back(it->second);
  m_index.erase(it);
}

void Broadphase::move(ColliderId id, const Aabb& box) {
  auto it = m_index.find(id);
  if (it == m_index.end()) {
    return;
  }
  Proxy& p = m_proxies[it->second];
  p.box = box;
  if (!contains(p.fat, box)) {
    p.fat = box.inflated(kFatAllowance);
    markDirty(it->second);
  }
}

void Broadphase::markDirty(std::uint32_t slot) {
  if (!m_proxies[slot].dirty) {
    m_proxies[slot].dirty = true;
    m_dirty.push_back(slot);
  }
}

bool Broadphase::updateFatPairs(std::size_t limit) {
  // A pair of a dirty slot goes, as does one whose slot was emptied and filled again (its id
  // no longer matches).
  const auto stale = [&](const FatPair& f) {
    const Proxy& p = m_proxies[f.proxyA];
    const Proxy& q = m_proxies[f.proxyB];
    return p.dirty || q.dirty || !p.alive || !q.alive || p.id != f.a || q.id != f.b;
  };
  m_fatPairs.erase(std::remove_if(m_fatPairs.begin(), m_fatPairs.end(), stale), m_fatPairs.end());
  m_newPairs.clear();
  for (const std::uint32_t i : m_dirty) {
    const Proxy& p = m_proxies[i];
    if (!p.alive) {
      continue;
    }
    for (std::uint32_t j = 0; j < m_proxies.size(); ++j) {
      const Proxy& q = m_proxies[j];
      // Two dirty proxies meet once, from the lower slot.
      if (j == i || !q.alive || (q.dirty && j < i) || !p.fat.overlaps(q.fat) || !accepts(p, q)) {
        continue;
      }
      if (m_fatPairs.size() + m_newPairs.size() == limit) {
        return false;
      }
      if (p.id < q.id) {
        m_newPairs.push_back({p.id, q.id, i, j});
      } else {
        m_newPairs.push_back({q.id, p.id, j, i});
      }
    }
  }
  const auto byIds = [](const FatPair& x, const FatPair& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  };
  std::sort(m_newPairs.begin(), m_newPairs.end(), byIds);
  const auto middle = static_cast<std::ptrdiff_t>(m_fatPairs.size());
  m_fatPairs.insert(m_fatPairs.end(), m_newPairs.begin(), m_newPairs.end());
  std::inplace_merge(m_fatPairs.begin(), m_fatPairs.begin() + middle, m_fatPairs.end(), byIds);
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

bool Broadphase::sweep(bool useFat, std::size_t limit, std::vector<FatPair>& out) {
  out.clear();
  const auto boxOf = [&](std::uint32_t i) -> const Aabb& {
    return useFat ? m_proxies[i].fat : m_proxies[i].box;
  };
  m_order.clear();
  for (std::uint32_t i = 0; i < m_proxies.size(); ++i) {
    if (m_proxies[i].alive) {
      m_order.push_back(i);
    }
  }
  // Ties by id, so the order (and, at the limit, the pairs kept) depends on the boxes alone.
  std::sort(m_order.begin(), m_order.end(), [&](std::uint32_t x, std::uint32_t y) {
    const double mx = boxOf(x).min.x(), my = boxOf(y).min.x();
    return mx != my ? mx < my : m_proxies[x].id < m_proxies[y].id;
  });
  for (std::size_t i = 0; i < m_order.size(); ++i) {
    const Proxy& p = m_proxies[m_order[i]];
    const Aabb& pb = boxOf(m_order[i]);
    for (std::size_t j = i + 1; j < m_order.size(); ++j) {
      const Aabb& qb = boxOf(m_order[j]);
      if (qb.min.x() > pb.max.x()) {
        break;
      }
      const Proxy& q = m_proxies[m_order[j]];
      if (!pb.overlaps(qb) || !accepts(p, q)) {
        continue;
      }
      if (out.size() == limit) {
        return false;
      }
      if (p.id < q.id) {
        out.push_back({p.id, q.id, m_order[i], m_order[j]});
      } else {
        out.push_back({q.id, p.id, m_order[j], m_order[i]});
      }
    }
  }
  std::sort(out.begin(), out.end(),
            [](const FatPair& x, const FatPair& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return true;
}

bool Broadphase::pairs(std::size_t limit, std::vector<Pair>& out) {
  out.clear();
  if (!m_dirty.empty()) {
    // Each dirty proxy is tested against every other: past an eighth of them a sweep is cheaper.
    if (m_fatPairsValid && 8 * m_dirty.size() <= m_index.size()) {
      m_fatPairsValid = updateFatPairs(limit);
    } else {
      m_fatPairsValid = false;
    }
    for (const std::uint32_t i : m_dirty) {
      m_proxies[i].dirty = false;
    }
    m_dirty.clear();
  }
  if (!m_fatPairsValid) {
    // A fat set past the limit is not kept: the given boxes are swept directly until it fits.
    m_fatPairsValid = sweep(true, limit, m_fatPairs);
  }
  if (m_fatPairsValid) {
    for (const FatPair& f : m_fatPairs) {
      const Proxy& p = m_proxies[f.proxyA];
      const Proxy& q = m_proxies[f.proxyB];
      if (p.box.overlaps(q.box)) {
        out.push_back({f.a, f.b, p.collider, q.collider});
      }
    }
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
    out.push_back({f.a, f.b, m_proxies[f.proxyA].collider, m_proxies[f.proxyB].collider});
  }
  return !complete;
}

}  // namespace tumble::collision::detail
