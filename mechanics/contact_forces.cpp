// Pair and wall contact forces (physics.md section 2). Each contact: overlap d = r_i + r_j - |x_j - x_i|,
// normal n = (x_j - x_i)/|x_j - x_i|, contact-point velocity of j relative to i
// v_rel = v_j - v_i + w_j x (-r_j' n) - w_i x (r_i' n) with r' = r - d/2; torque on i: (r_i' n) x F_t.
// The model variant (friction, gravity, dimension) is resolved once outside the loops.
#include "mechanics/contact_forces.hpp"

namespace tpd::mechanics {
namespace {

template <bool Friction>
void pair_forces(MechanicsSystem& s) {
  Particles& p = s.particles;
  NeighborList& nl = s.neighbors;
  const std::size_t n = p.size();
  const double dt = s.dt;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = p.position[i];
    const double ri = p.radius[i];
    const double mi = p.mass[i];
    const std::uint16_t mat_i = p.material[i];
    Vec3 fi{}, ti{};
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      const Vec3 d = p.position[j] - xi;
      const double sum = ri + p.radius[j];
      const double dist2 = dot(d, d);
      if (dist2 >= sum * sum) {
        if constexpr (Friction) nl.history[k] = Vec3{};
        continue;
      }
      const double dist = std::sqrt(dist2);
      const Vec3 nrm = (1.0 / dist) * d;
      const double overlap = sum - dist;
      const double rj = p.radius[j];
      const double ri_c = ri - 0.5 * overlap, rj_c = rj - 0.5 * overlap;  // [m] centre to contact point
      Vec3 v_rel = p.velocity[j] - p.velocity[i];
      if constexpr (Friction) {
        v_rel += cross(p.angular_velocity[j], -rj_c * nrm) - cross(p.angular_velocity[i], ri_c * nrm);
      }
      const double mj = p.mass[j];
      const double r_star = ri * rj / sum;
      const double m_star = mi * mj / (mi + mj);
      const ContactForce c = hertz_mindlin<Friction>(s.laws(mat_i, p.material[j]), overlap, r_star, m_star,
                                                     nrm, v_rel, dt, Friction ? &nl.history[k] : nullptr);
      fi += c.on_i;
      p.force[j] -= c.on_i;
      if constexpr (Friction) {
        ti += cross(ri_c * nrm, c.tangential_on_i);
        p.torque[j] += cross(rj_c * nrm, c.tangential_on_i);
      }
    }
    p.force[i] += fi;
    p.torque[i] += ti;
  }
}

// Contact of particle i with a wall whose contact normal (particle -> wall) is nrm.
template <bool Friction>
inline Vec3 wall_contact(MechanicsSystem& s, std::size_t i, const PairLaw& law, double overlap, const Vec3& nrm,
                         const Vec3& wall_velocity, Vec3* history) {
  Particles& p = s.particles;
  const double r_c = p.radius[i] - 0.5 * overlap;
  Vec3 v_rel = wall_velocity - p.velocity[i];
  if constexpr (Friction) v_rel -= cross(p.angular_velocity[i], r_c * nrm);
  const ContactForce c =
      hertz_mindlin<Friction>(law, overlap, p.radius[i], p.mass[i], nrm, v_rel, s.dt, history);
  p.force[i] += c.on_i;
  if constexpr (Friction) p.torque[i] += cross(r_c * nrm, c.tangential_on_i);
  return c.on_i;
}

template <bool Friction>
void wall_forces(MechanicsSystem& s) {
  Particles& p = s.particles;
  const std::size_t n = p.size();
  std::size_t w = 0;
  for (PlaneWall& wall : s.walls.planes) {
    Vec3 on_wall{};
    const Vec3 wall_velocity = wall.normal_velocity * wall.normal;
    const Vec3 nrm = -wall.normal;
    Vec3* hist = Friction ? s.wall_history.data() + w * n : nullptr;
    for (std::size_t i = 0; i < n; ++i) {
      const double h = dot(p.position[i] - wall.point, wall.normal);
      const double overlap = p.radius[i] - h;
      if (overlap <= 0.0) {
        if constexpr (Friction) hist[i] = Vec3{};
        continue;
      }
      const PairLaw& law = s.laws(p.material[i], wall.law_index);
      on_wall -= wall_contact<Friction>(s, i, law, overlap, nrm, wall_velocity, Friction ? hist + i : nullptr);
    }
    wall.force = on_wall;
    ++w;
  }
  for (CylinderWall& wall : s.walls.cylinders) {
    Vec3 on_wall{};
    Vec3* hist = Friction ? s.wall_history.data() + w * n : nullptr;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 rho{p.position[i].x - wall.axis_x, p.position[i].y - wall.axis_y, 0.0};
      const double rho_len = norm(rho);
      const double overlap = rho_len + p.radius[i] - wall.radius;
      if (overlap <= 0.0 || rho_len == 0.0) {
        if constexpr (Friction) hist[i] = Vec3{};
        continue;
      }
      const PairLaw& law = s.laws(p.material[i], wall.law_index);
      on_wall -= wall_contact<Friction>(s, i, law, overlap, (1.0 / rho_len) * rho, Vec3{},
                                        Friction ? hist + i : nullptr);
    }
    wall.force = on_wall;
    ++w;
  }
}

}  // namespace

void compute_forces(MechanicsSystem& s) {
  Particles& p = s.particles;
  const std::size_t n = p.size();
  s.neighbors.update(p);
  std::fill(p.force.begin(), p.force.end(), Vec3{});
  std::fill(p.torque.begin(), p.torque.end(), Vec3{});
  if (s.model.friction) {
    if (s.wall_history.size() != s.walls.count() * n) s.wall_history.assign(s.walls.count() * n, Vec3{});
    pair_forces<true>(s);
    wall_forces<true>(s);
  } else {
    pair_forces<false>(s);
    wall_forces<false>(s);
  }
  if (s.model.gravity) {
    for (std::size_t i = 0; i < n; ++i) p.force[i] += p.mass[i] * s.gravity;
  }
  if (s.model.dimension == 2) {
    for (std::size_t i = 0; i < n; ++i) {
      p.force[i].z = 0.0;
      p.torque[i].x = 0.0;
      p.torque[i].y = 0.0;
    }
  }
  s.forces_valid = true;
}

}  // namespace tpd::mechanics
