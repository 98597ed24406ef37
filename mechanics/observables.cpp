// Kinetic energy and the contact list, evaluated from the state alone (no forces needed).
#include "mechanics/observables.hpp"

#include <cmath>

namespace tpd::mechanics {

double kinetic_energy(const MechanicsSystem& s) {
  const Particles& p = s.particles;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e += 0.5 * p.mass[i] * dot(p.velocity[i], p.velocity[i]) +
         0.5 / p.inv_inertia[i] * dot(p.angular_velocity[i], p.angular_velocity[i]);
  }
  return e;
}

namespace {
double hertz_force(const PairLaw& law, double r_star, double overlap) {
  return (4.0 / 3.0) * law.e_star * std::sqrt(r_star) * overlap * std::sqrt(overlap);
}
}  // namespace

std::vector<ContactRecord> collect_contacts(const MechanicsSystem& s) {
  const Particles& p = s.particles;
  const NeighborList& nl = s.neighbors;
  std::vector<ContactRecord> out;
  if (nl.offset.size() == p.size() + 1) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
        const std::uint32_t j = nl.partner[k];
        const double sum = p.radius[i] + p.radius[j];
        const double overlap = sum - norm(p.position[j] - p.position[i]);
        if (overlap <= 0.0) continue;
        const double r_star = p.radius[i] * p.radius[j] / sum;
        out.push_back({static_cast<std::uint32_t>(i), static_cast<std::int32_t>(j), overlap,
                       hertz_force(s.laws(p.material[i], p.material[j]), r_star, overlap)});
      }
    }
  }
  std::int32_t w = 0;
  for (const PlaneWall& wall : s.walls.planes) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double overlap = p.radius[i] - dot(p.position[i] - wall.point, wall.normal);
      if (overlap > 0.0)
        out.push_back({static_cast<std::uint32_t>(i), -(1 + w), overlap,
                       hertz_force(s.laws(p.material[i], wall.law_index), p.radius[i], overlap)});
    }
    ++w;
  }
  for (const CylinderWall& wall : s.walls.cylinders) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double rho = std::hypot(p.position[i].x - wall.axis_x, p.position[i].y - wall.axis_y);
      const double overlap = rho + p.radius[i] - wall.radius;
      if (overlap > 0.0)
        out.push_back({static_cast<std::uint32_t>(i), -(1 + w), overlap,
                       hertz_force(s.laws(p.material[i], wall.law_index), p.radius[i], overlap)});
    }
    ++w;
  }
  return out;
}

ContactCounts count_contacts(const std::vector<ContactRecord>& contacts, std::size_t particle_count) {
  ContactCounts c;
  for (const ContactRecord& r : contacts) (r.j >= 0 ? c.particle_pairs : c.wall_contacts)++;
  c.mean_coordination = particle_count ? 2.0 * static_cast<double>(c.particle_pairs) / particle_count : 0.0;
  return c;
}

}  // namespace tpd::mechanics
