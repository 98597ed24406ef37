// Grains and contacts named by id (mechanics/grain_ids.hpp): the contacts are renamed, then each section
// (grain pairs, wall contacts) is sorted unless it already is (a run that never sorted its grains, without
// rough walls).
#include "mechanics/grain_ids.hpp"

#include <algorithm>
#include <tuple>

namespace tpd::mechanics {

bool ids_in_order(const Particles& p) {
  for (std::size_t k = 0; k < p.id.size(); ++k)
    if (p.id[k] != k) return false;
  return true;
}

void contacts_by_id(const Particles& p, const ContactGraph& g, std::vector<std::pair<std::int64_t, std::int64_t>>& pair,
                    std::vector<double>& force) {
  struct Named {
    std::int64_t a, b;  // grain pairs: the lower id, the higher; wall contacts: the wall, the grain's id
    double f;           // [N]
    bool operator<(const Named& o) const { return std::tie(a, b, f) < std::tie(o.a, o.b, o.f); }
  };
  std::vector<Named> named(g.size());
  for (std::size_t k = 0; k < g.size(); ++k) {
    const std::int64_t i = p.id[g.i[k]];
    if (k < g.pairs) {
      const std::int64_t j = p.id[static_cast<std::size_t>(g.j[k])];
      named[k] = {std::min(i, j), std::max(i, j), g.normal_force[k]};
    } else {
      named[k] = {static_cast<std::int64_t>(wall_of_partner(g.j[k])), i, g.normal_force[k]};
    }
  }
  const auto walls_from = named.begin() + static_cast<std::ptrdiff_t>(g.pairs);
  if (!std::is_sorted(named.begin(), walls_from)) std::sort(named.begin(), walls_from);
  if (!std::is_sorted(walls_from, named.end())) std::sort(walls_from, named.end());
  pair.resize(named.size());
  force.resize(named.size());
  for (std::size_t k = 0; k < named.size(); ++k) {
    const Named& c = named[k];
    pair[k] = k < g.pairs ? std::make_pair(c.a, c.b) : std::make_pair(c.b, static_cast<std::int64_t>(wall_partner(static_cast<std::size_t>(c.a))));
    force[k] = c.f;
  }
}

}  // namespace tpd::mechanics
