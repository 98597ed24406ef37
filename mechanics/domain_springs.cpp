// Springs keyed by grain id (mechanics/domain_springs.hpp): placed into a rebuilt list through the id -> slot
// table and a binary search in the pair's row (rows are sorted), a wall's into the wall history.
#include "mechanics/domain_springs.hpp"

#include <algorithm>

#include "mechanics/grain_ids.hpp"

namespace tpd::mechanics {

void install_springs(MechanicsSystem& s, std::size_t rows, const std::vector<KeyedSpring>& pairs,
                     const std::vector<KeyedSpring>& walls, std::vector<std::uint32_t>& slot_of) {
  Particles& p = s.particles;
  s.neighbors.rebuild(p);
  s.wall_neighbors.build(p, s.walls, s.neighbors.skin(), s.neighbors.stamp());
  if (!s.model.friction) return;
  const std::size_t n = p.size();
  slots_by_id(p, slot_of);
  auto slot = [&](std::uint64_t id) { return id < slot_of.size() ? slot_of[id] : ~std::uint32_t{0}; };
  NeighborList& nl = s.neighbors;
  std::fill(nl.history.begin(), nl.history.end(), Vec3{});
  std::vector<bool> set(nl.history.size(), false);
  for (const KeyedSpring& sp : pairs) {
    const std::uint32_t a = slot(sp.key >> 32), b = slot(sp.key & 0xffffffffu);
    if (a == ~std::uint32_t{0} || b == ~std::uint32_t{0}) continue;  // a grain this system does not hold
    const std::uint32_t i = std::min(a, b), j = std::max(a, b);
    if (i >= rows) continue;
    const auto first = nl.partner.begin() + nl.offset[i], last = nl.partner.begin() + nl.offset[i + 1];
    const auto at = std::lower_bound(first, last, j);
    if (at == last || *at != j) continue;  // not listed: out of reach, so not touching
    const std::size_t k = static_cast<std::size_t>(at - nl.partner.begin());
    if (set[k]) continue;
    set[k] = true;
    nl.history[k] = p.id[i] < p.id[j] ? sp.spring : -sp.spring;
  }
  s.wall_history.assign(s.walls.count() * n, Vec3{});
  for (const KeyedSpring& w : walls) {
    const std::uint32_t i = slot(w.key & 0xffffffffu);
    const std::size_t wall = static_cast<std::size_t>(w.key >> 32);
    if (i < rows && wall < s.walls.count()) s.wall_history[wall * n + i] = w.spring;
  }
}

}  // namespace tpd::mechanics
