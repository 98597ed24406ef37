// Grains and contacts named by id (mechanics/grain_ids.hpp): the contacts are renamed, then each section
// (grain pairs, wall contacts) is sorted unless it already is (a run that never sorted its grains, without
// rough walls).
#include "mechanics/grain_ids.hpp"

#include <algorithm>
#include <tuple>

namespace tpd::mechanics {

void slots_by_id(const Particles& p, std::vector<std::uint32_t>& slot) {
  std::uint32_t top = 0;
  for (std::uint32_t id : p.id) top = std::max(top, id);
  slot.assign(p.id.empty() ? 0 : std::size_t{top} + 1, ~std::uint32_t{0});
  for (std::size_t k = 0; k < p.id.size(); ++k) slot[p.id[k]] = static_cast<std::uint32_t>(k);
}

bool ids_in_order(const Particles& p) {
  for (std::size_t k = 0; k < p.id.size(); ++k)
    if (p.id[k] != k) return false;
  return true;
}

namespace {

// A contact's name: grain pairs (lower id, higher id), wall contacts (wall, grain's id).
std::pair<std::int64_t, std::int64_t> named(const Particles& p, const ContactGraph& g, std::size_t k) {
  const std::int64_t i = p.id[g.i[k]];
  if (k < g.pairs) {
    const std::int64_t j = p.id[static_cast<std::size_t>(g.j[k])];
    return {std::min(i, j), std::max(i, j)};
  }
  return {static_cast<std::int64_t>(wall_of_partner(g.j[k])), i};
}

}  // namespace

void canonical_contact_order(const Particles& p, const ContactGraph& g, std::vector<std::uint32_t>& order) {
  struct Named {
    std::int64_t a, b;  // see named()
    double f;           // [N]
    std::uint32_t k;    // the contact in g
    bool operator<(const Named& o) const { return std::tie(a, b, f, k) < std::tie(o.a, o.b, o.f, o.k); }
  };
  std::vector<Named> list(g.size());
  for (std::size_t k = 0; k < g.size(); ++k) {
    const auto [a, b] = named(p, g, k);
    list[k] = {a, b, g.normal_force[k], static_cast<std::uint32_t>(k)};
  }
  const auto walls_from = list.begin() + static_cast<std::ptrdiff_t>(g.pairs);
  if (!std::is_sorted(list.begin(), walls_from)) std::sort(list.begin(), walls_from);
  if (!std::is_sorted(walls_from, list.end())) std::sort(walls_from, list.end());
  order.resize(list.size());
  for (std::size_t k = 0; k < list.size(); ++k) order[k] = list[k].k;
}

void contacts_by_id(const Particles& p, const ContactGraph& g, std::vector<std::pair<std::int64_t, std::int64_t>>& pair,
                    std::vector<double>& force) {
  std::vector<std::uint32_t> order;
  canonical_contact_order(p, g, order);
  contacts_by_id(p, g, order, pair, force);
}

void contacts_by_id(const Particles& p, const ContactGraph& g, const std::vector<std::uint32_t>& order,
                    std::vector<std::pair<std::int64_t, std::int64_t>>& pair, std::vector<double>& force) {
  pair.resize(order.size());
  force.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto [a, b] = named(p, g, order[k]);
    pair[k] = order[k] < g.pairs ? std::make_pair(a, b) : std::make_pair(b, static_cast<std::int64_t>(wall_partner(static_cast<std::size_t>(a))));
    force[k] = g.normal_force[order[k]];
  }
}

}  // namespace tpd::mechanics
