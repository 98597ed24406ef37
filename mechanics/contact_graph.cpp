// The contact list from the neighbour list (pairs) and the walls' candidate lists (walls); R* and the
// Hertz force F_n = 4/3 E* sqrt(R*) d^(3/2) of each contact.
#include "mechanics/contact_graph.hpp"

#include <cmath>

#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {
namespace {

double hertz_force(const PairLaw& law, double r_star, double overlap) {
  return (4.0 / 3.0) * law.e_star * std::sqrt(r_star) * overlap * std::sqrt(overlap);
}

void push(ContactGraph& g, std::uint32_t i, std::int32_t j, double overlap, double r_star, double force) {
  g.i.push_back(i);
  g.j.push_back(j);
  g.overlap.push_back(overlap);
  g.r_star.push_back(r_star);
  g.normal_force.push_back(force);
}

// Wall w's contact with grain i, if they overlap.
void wall_contact(const MechanicsSystem& s, std::size_t w, std::size_t i, ContactGraph& g) {
  const Particles& p = s.particles;
  const double overlap = s.walls.overlap(w, p.position[i], p.radius[i]);
  if (overlap > 0.0)
    push(g, static_cast<std::uint32_t>(i), wall_partner(w), overlap, p.radius[i],
         hertz_force(s.laws(p.material[i], s.walls.law_index(w)), p.radius[i], overlap));
}

}  // namespace

std::size_t ContactGraph::bytes() const {
  return (i.capacity() + glued_grain.capacity()) * sizeof(std::uint32_t) + j.capacity() * sizeof(std::int32_t) +
         (overlap.capacity() + r_star.capacity() + normal_force.capacity()) * sizeof(double);
}

void build_contact_graph(const MechanicsSystem& s, ContactGraph& g) {
  const Particles& p = s.particles;
  const NeighborList& nl = s.neighbors;
  g.i.clear();
  g.j.clear();
  g.overlap.clear();
  g.r_star.clear();
  g.normal_force.clear();
  g.glued_grain.clear();
  g.particles = p.size();
  g.mobile = p.mobile;
  g.walls = s.walls.count();
  g.pairs = 0;
  g.glued_from = 0;
  if (!s.model.contact) return;  // nothing touches anything
  const bool listed = nl.offset.size() == p.size() + 1;
  if (listed) {
    for (std::size_t i = 0; i < p.mobile; ++i) {
      for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
        const std::uint32_t j = nl.partner[k];
        if (j >= p.mobile) break;  // rows are sorted: the glued partners come last (listed below)
        const double sum = p.radius[i] + p.radius[j];
        const double overlap = sum - norm(p.position[j] - p.position[i]);
        if (overlap <= 0.0) continue;
        const double r_star = p.radius[i] * p.radius[j] / sum;
        push(g, static_cast<std::uint32_t>(i), static_cast<std::int32_t>(j), overlap, r_star,
             hertz_force(s.laws(p.material[i], p.material[j]), r_star, overlap));
      }
    }
  }
  g.pairs = g.size();
  const WallNeighbors& near = s.wall_neighbors;
  // Only lists of the current neighbour list (a restored checkpoint brings a new one, whose wall lists
  // the next force evaluation makes): stale candidates would miss the grains that moved to a wall since.
  const bool candidates = s.forces_valid && near.offset.size() == g.walls + 1 &&
                          near.valid(p, s.walls, s.neighbors.skin(), s.neighbors.stamp());
  for (std::size_t w = 0; w < g.walls; ++w) {
    if (candidates) {
      for (std::uint32_t k = near.offset[w]; k < near.offset[w + 1]; ++k) wall_contact(s, w, near.candidate[k], g);
    } else {
      for (std::size_t i = 0; i < p.mobile; ++i) wall_contact(s, w, i, g);  // glued grains are the walls'
    }
  }
  g.glued_from = g.size();
  if (!listed || p.glued() == 0) return;
  for (std::size_t i = 0; i < p.mobile; ++i) {
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      if (j < p.mobile) continue;
      const double sum = p.radius[i] + p.radius[j];
      const double overlap = sum - norm(p.position[j] - p.position[i]);
      if (overlap <= 0.0) continue;
      const double r_star = p.radius[i] * p.radius[j] / sum;
      push(g, static_cast<std::uint32_t>(i), wall_partner(p.glued_wall[j - p.mobile]), overlap, r_star,
           hertz_force(s.laws(p.material[i], p.material[j]), r_star, overlap));
      g.glued_grain.push_back(j);
    }
  }
}

ContactGraph build_contact_graph(const MechanicsSystem& s) {
  ContactGraph g;
  build_contact_graph(s, g);
  return g;
}

const ContactGraph& current_contacts(const MechanicsSystem& s) {
  if (!s.forces_valid || s.contacts_at != s.state_revision) {
    build_contact_graph(s, s.contacts);
    // Without valid forces the state may change without a force evaluation: do not keep this one.
    s.contacts_at = s.forces_valid ? s.state_revision : ~std::uint64_t{0};
  }
  return s.contacts;
}

}  // namespace tpd::mechanics
