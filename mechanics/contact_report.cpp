// Tangential forces from the springs (a pair's is found in grain i's sorted row of the neighbour list, a
// wall's at wall_history[w N + i]) and the contacts' lines.
#include "mechanics/contact_report.hpp"

#include <algorithm>
#include <cmath>

#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {
namespace {

// [m] the spring of the listed pair (i, j), i < j; zero when the pair is not listed.
Vec3 pair_spring(const NeighborList& nl, std::uint32_t i, std::uint32_t j) {
  if (nl.history.empty() || i + 1 >= nl.offset.size()) return Vec3{};
  const auto first = nl.partner.begin() + nl.offset[i], last = nl.partner.begin() + nl.offset[i + 1];
  const auto at = std::lower_bound(first, last, j);
  if (at == last || *at != j) return Vec3{};
  return nl.history[static_cast<std::size_t>(at - nl.partner.begin())];
}

}  // namespace

void report_contacts(const MechanicsSystem& s, const ContactGraph& g, ContactReport& out) {
  const Particles& p = s.particles;
  const std::size_t n = p.size();
  out.tangential_force.assign(g.size(), 0.0);
  out.end_i.resize(g.size());
  out.end_j.resize(g.size());
  for (std::size_t k = 0; k < g.size(); ++k) {
    const std::uint32_t i = g.i[k];
    out.end_i[k] = p.position[i];
    Vec3 spring{};
    const PairLaw* law = nullptr;
    if (k < g.pairs || k >= g.glued_from) {  // another grain: a moving one, or a wall's glued grain
      const auto j = k < g.pairs ? static_cast<std::uint32_t>(g.j[k]) : g.glued_grain[k - g.glued_from];
      out.end_j[k] = p.position[j];
      if (s.model.friction) spring = i < j ? pair_spring(s.neighbors, i, j) : pair_spring(s.neighbors, j, i);
      law = &s.laws(p.material[i], p.material[j]);
    } else {
      const std::size_t w = wall_of_partner(g.j[k]);
      const Walls::Touch t = s.walls.touch(w, p.position[i], p.radius[i]);
      out.end_j[k] = p.position[i] + (p.radius[i] - g.overlap[k]) * t.normal;
      if (s.model.friction && s.wall_history.size() == s.walls.count() * n) spring = s.wall_history[w * n + i];
      law = &s.laws(p.material[i], s.walls.law_index(w));
    }
    const double k_t = 8.0 * law->g_star * std::sqrt(g.r_star[k] * g.overlap[k]);  // [N/m]
    out.tangential_force[k] = std::min(k_t * norm(spring), law->friction * g.normal_force[k]);
  }
}

}  // namespace tpd::mechanics
