// Spatial order of the grains (mechanics/spatial_sort.hpp): the key of a grain is its cell's (z, y, x) in
// row-major order (21 bits each); grains sort by key, ties by their present slot, so the order is
// deterministic. The permutation is applied field by field; the neighbour list is renumbered with it.
// A Morton (Z-order) key was measured 1.35x slower than this on the 1e5-grain bench bed (116 against
// 86 ns per particle-step, interleaved): its jumps defeat the streaming prefetch of the row sweep.
#include "mechanics/spatial_sort.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "mechanics/contact_forces.hpp"

namespace tpd::mechanics {
namespace {

template <class T>
void permute(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  if (v.size() != order.size()) return;
  std::vector<T> out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}

}  // namespace

std::vector<std::uint32_t> spatial_order(const Particles& p, double cell_edge) {
  const std::size_t n = p.size();
  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  for (const Vec3& x : p.position)
    if (std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z))
      lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
  auto cell = [&](double v, double from) -> std::uint64_t {
    if (!std::isfinite(v) || !(cell_edge > 0.0)) return 0x1fffff;  // a diverged grain goes last
    return static_cast<std::uint64_t>(std::clamp((v - from) / cell_edge, 0.0, 2097151.0));
  };
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    key[i] = cell(x.z, lo.z) << 42 | cell(x.y, lo.y) << 21 | cell(x.x, lo.x);
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  auto by_key = [&](std::uint32_t a, std::uint32_t b) { return key[a] != key[b] ? key[a] < key[b] : a < b; };
  std::sort(order.begin(), order.begin() + static_cast<long>(p.mobile), by_key);
  std::sort(order.begin() + static_cast<long>(p.mobile), order.end(), by_key);
  return order;
}

void apply_order(MechanicsSystem& s, const std::vector<std::uint32_t>& order) {
  Particles& p = s.particles;
  const std::size_t n = p.size();
  permute(p.position, order);
  permute(p.velocity, order);
  permute(p.angular_velocity, order);
  permute(p.force, order);
  permute(p.torque, order);
  permute(p.radius, order);
  permute(p.reference_radius, order);
  permute(p.mass, order);
  permute(p.inv_mass, order);
  permute(p.inv_inertia, order);
  permute(p.material, order);
  permute(p.id, order);
  if (!p.glued_wall.empty()) {
    std::vector<std::uint32_t> glued(p.glued_wall.size());
    for (std::size_t k = p.mobile; k < n; ++k) glued[k - p.mobile] = p.glued_wall[order[k] - p.mobile];
    p.glued_wall.swap(glued);
  }
  const std::size_t walls = n == 0 ? 0 : s.wall_history.size() / n;
  if (walls * n == s.wall_history.size() && !s.wall_history.empty()) {
    std::vector<Vec3> h(s.wall_history.size());
    for (std::size_t w = 0; w < walls; ++w)
      for (std::size_t k = 0; k < n; ++k) h[w * n + k] = s.wall_history[w * n + order[k]];
    s.wall_history.swap(h);
  }
  // The lists keep their pairs and candidates under the new numbers (a new stamp: the pair constants
  // rebuild from it); a rebuild instead would cost a full neighbour search per sort (on a falling 2e4-grain
  // column, 41 searches in place of 3 over 45000 steps).
  const std::uint64_t before = s.neighbors.stamp();
  s.neighbors.renumber(order);
  std::vector<std::uint32_t> slot_of(n);
  for (std::size_t k = 0; k < n; ++k) slot_of[order[k]] = static_cast<std::uint32_t>(k);
  s.wall_neighbors.renumber(slot_of, before, s.neighbors.stamp());
  s.contacts_at = ~std::uint64_t{0};
  ++s.state_revision;
  if (s.model.contact) refresh_contact_lists(s);  // the pair constants now, so nothing reads them stale
}

std::vector<std::uint32_t> spatial_order(const MechanicsSystem& s) {
  const Particles& p = s.particles;
  double r_max = 0.0;  // [m]
  for (double r : p.radius)
    if (std::isfinite(r)) r_max = std::max(r_max, r);
  // Bins of half the neighbour cell, as LAMMPS's default (half the neighbour cutoff): on the 1e4-grain bench
  // bed 60 against 67-74 ns per particle-step with whole cells, interleaved (quarter cells: 58-63).
  return spatial_order(p, 0.5 * (2.0 * r_max + s.neighbors.skin()));
}

bool is_identity(const std::vector<std::uint32_t>& order) {
  for (std::size_t k = 0; k < order.size(); ++k)
    if (order[k] != k) return false;
  return true;
}

void sort_spatially(MechanicsSystem& s) { apply_order(s, spatial_order(s)); }

}  // namespace tpd::mechanics
