// The forces of a packing brought to rest (mechanics/contact_forces.hpp: compute_rest_forces): the same
// contacts as the dynamic pass with every velocity zero (elastic normal force, the springs as they stand,
// capped by Coulomb), the springs read, not written, and each contact's elastic normal load and stiffness
// kn = 3/2 F_n / d tallied per grain and wall: the true net force the equilibrium tests judge.
#include <cstdint>

#include "mechanics/contact_forces.hpp"
#include "mechanics/wall_forces.hpp"

namespace tpd::mechanics {

using detail::RestTally;
using detail::body_forces;
using detail::wall_forces;

namespace {

// The at-rest pair forces of every row of the half list, added into force[] and torque[] (all N entries):
// every velocity zero (elastic normal force, the springs as they stand, capped), the springs left as they
// are, and each contact's elastic normal force added into the tally of both grains (of the grain and the
// wall, for a glued partner).
template <bool Friction>
void rest_pair_forces(MechanicsSystem& s, Vec3* force, Vec3* torque, RestTally* tally) {
  Particles& p = s.particles;
  NeighborList& nl = s.neighbors;
  const Vec3* x = p.position.data();
  const double* r = p.radius.data();
  const double* m = p.mass.data();
  const std::uint16_t* mat = p.material.data();
  const std::size_t mobile = p.mobile;  // partners j >= mobile are glued: part of a wall, of infinite mass
  const std::uint32_t* partner = nl.partner.data();
  const Vec3* history = Friction ? nl.history.data() : nullptr;
  const std::size_t rows = s.force_rows();  // on a rank: its own grains' rows (a ghost's row is another rank's)
  const std::uint32_t* id = p.id.data();
  const std::uint32_t* glued_wall = p.glued_wall.data();
  for (std::size_t i = 0; i < rows; ++i) {
    const Vec3 xi = x[i];
    const double ri = r[i];
    const double mi = m[i];
    const std::uint16_t mat_i = mat[i];
    Vec3 fi{}, ti{};
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const Vec3 d = x[j] - xi;
      const double sum = ri + r[j];
      const double dist2 = dot(d, d);
      if (dist2 >= sum * sum) continue;
      const double dist = std::sqrt(dist2);
      const Vec3 nrm = (1.0 / dist) * d;
      const double overlap = sum - dist;
      const double rj = r[j];
      const double ri_c = ri - 0.5 * overlap, rj_c = rj - 0.5 * overlap;  // [m] centre to contact point
      const double mj = m[j];
      const double r_star = ri * rj / sum;
      const double m_star = j < mobile ? mi * mj / (mi + mj) : mi;
      Vec3 spring{};
      if constexpr (Friction) spring = history[k];
      const ContactForce c = hertz_mindlin<Friction>(s.laws(mat_i, mat[j]), overlap, r_star, m_star, nrm, Vec3{}, s.dt,
                                                     Friction ? &spring : nullptr);
      // A pair with a ghost is evaluated by both owners; the one with the smaller id tallies it. A glued
      // grain's contact is its wall's (wall_stiffness: a load-driven rough lid's mass scaling needs it).
      const std::int64_t other = j < mobile ? std::int64_t{j} : -1 - std::int64_t{glued_wall[j - mobile]};
      tally->add(i, other, c.normal_elastic, 1.5 * c.normal_elastic / overlap, j < rows || j >= mobile || id[i] < id[j]);
      fi += c.on_i;
      force[j] -= c.on_i;
      if constexpr (Friction) {
        ti += cross(ri_c * nrm, c.tangential_on_i);
        torque[j] += cross(rj_c * nrm, c.tangential_on_i);
      }
    }
    force[i] += fi;
    torque[i] += ti;
  }
}

template <bool Friction>
void rest_forces(MechanicsSystem& s, RestForces& out) {
  Particles& p = s.particles;
  const std::size_t n = p.size();
  out.force.assign(n, Vec3{});
  out.torque.assign(n, Vec3{});
  out.contact_load.assign(n, 0.0);
  out.contact_stiffness.assign(n, 0.0);
  out.wall_force.assign(s.walls.count(), Vec3{});
  out.wall_stiffness.assign(s.walls.count(), 0.0);
  RestTally tally{out.contact_load.data(), out.contact_stiffness.data(), out.wall_stiffness.data()};
  rest_pair_forces<Friction>(s, out.force.data(), out.torque.data(), &tally);
  wall_forces<Friction, true>(s, 0, s.force_rows(), out.wall_force.data(), out.force.data(), out.torque.data(), &tally);
  if (s.model.gravity)
    for (std::size_t i = 0; i < p.mobile; ++i) out.force[i] += p.mass[i] * s.gravity;
  for (std::size_t g = 0; g < p.glued(); ++g) out.wall_force[p.glued_wall[g]] += out.force[p.mobile + g];
  if (s.model.dimension == 2) {
    for (std::size_t i = 0; i < n; ++i) {
      out.force[i].z = 0.0;
      out.torque[i].x = 0.0;
      out.torque[i].y = 0.0;
    }
  }
  out.normal_force_sum = tally.normal_sum;
  out.contacts = tally.contacts;
}

}  // namespace

void compute_rest_forces(MechanicsSystem& s, RestForces& out) {
  if (!s.model.contact) {
    body_forces(s, out.force, out.torque);
    out.contact_load.assign(s.particles.size(), 0.0);
    out.contact_stiffness.assign(s.particles.size(), 0.0);
    out.wall_force.assign(s.walls.count(), Vec3{});
    out.wall_stiffness.assign(s.walls.count(), 0.0);
    out.normal_force_sum = 0.0;
    out.contacts = 0;
    return;
  }
  refresh_contact_lists(s);
  if (s.model.friction) {
    rest_forces<true>(s, out);
  } else {
    rest_forces<false>(s, out);
  }
}

}  // namespace tpd::mechanics

