// Internal to mechanics/: what the dynamic force pass (contact_forces.cpp) and the at-rest pass
// (rest_forces.cpp) share: the contact of a grain with a wall, the wall loops over the walls' candidate
// lists (hertz_mindlin per contact, physics.md section 2), the at-rest pass's tally of normal loads, and
// the body force of a scene without effect contact.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "mechanics/contact_forces.hpp"
#include "mechanics/contact_law.hpp"

namespace tpd::mechanics::detail {

// What the at-rest pass adds up besides the forces: each grain's elastic normal contact load.
struct RestTally {
  double* load;       // [N] per grain
  double* stiffness;  // [N/m] per grain
  double* wall_stiffness;  // [N/m] per wall
  double normal_sum = 0.0;  // [N] over all contacts
  std::size_t contacts = 0;
  // fn: elastic normal force [N], kn = dF_n/dd = 3/2 F_n / d [N/m]; j < 0: wall -(j + 1). counted: into
  // normal_sum and contacts (a pair across the cut of a decomposed bed is tallied there by one of its ranks).
  void add(std::size_t i, std::int64_t j, double fn, double kn, bool counted = true) {
    load[i] += fn;
    stiffness[i] += kn;
    if (j >= 0) {
      load[static_cast<std::size_t>(j)] += fn;
      stiffness[static_cast<std::size_t>(j)] += kn;
    } else {
      wall_stiffness[static_cast<std::size_t>(-(j + 1))] += kn;
    }
    if (!counted) return;
    normal_sum += fn;
    ++contacts;
  }
};

// Contact of particle i with a wall whose contact normal (particle -> wall) is nrm.
template <bool Friction, bool AtRest>
inline Vec3 wall_contact(MechanicsSystem& s, std::size_t i, const PairLaw& law, double overlap, const Vec3& nrm,
                         const Vec3& wall_velocity, Vec3* history, Vec3* force, Vec3* torque, RestTally* tally,
                         std::size_t wall) {
  Particles& p = s.particles;
  const double r_c = p.radius[i] - 0.5 * overlap;
  Vec3 v_rel{};
  if constexpr (!AtRest) {
    v_rel = wall_velocity - p.velocity[i];
    if constexpr (Friction) v_rel -= cross(p.angular_velocity[i], r_c * nrm);
  }
  Vec3 spring{};
  if constexpr (Friction && AtRest) spring = *history;
  const ContactForce c = hertz_mindlin<Friction>(law, overlap, p.radius[i], p.mass[i], nrm, v_rel, s.dt,
                                                 !Friction ? nullptr : AtRest ? &spring : history);
  force[i] += c.on_i;
  if constexpr (Friction) torque[i] += cross(r_c * nrm, c.tangential_on_i);
  if constexpr (AtRest) tally->add(i, -1 - static_cast<std::int64_t>(wall), c.normal_elastic, 1.5 * c.normal_elastic / overlap);
  return c.on_i;
}

// Wall forces on the particles i0 <= i < i1 (of each wall's candidates, those in that range), added into
// force[] and torque[]; on_wall[w] gets the force of these particles on wall w.
template <bool Friction, bool AtRest = false>
void wall_forces(MechanicsSystem& s, std::size_t i0, std::size_t i1, Vec3* on_wall, Vec3* force, Vec3* torque,
                 RestTally* tally = nullptr) {
  Particles& p = s.particles;
  const std::size_t n = p.size();
  const WallNeighbors& near = s.wall_neighbors;
  auto candidates = [&](std::size_t w) {
    const auto begin = near.candidate.begin() + near.offset[w], end = near.candidate.begin() + near.offset[w + 1];
    return std::pair{std::lower_bound(begin, end, static_cast<std::uint32_t>(i0)),
                     std::lower_bound(begin, end, static_cast<std::uint32_t>(i1))};
  };
  std::size_t w = 0;
  for (const PlaneWall& wall : s.walls.planes) {
    Vec3 sum{};
    const Vec3 wall_velocity = wall.normal_velocity * wall.normal;
    const Vec3 nrm = -wall.normal;
    Vec3* hist = Friction ? s.wall_history.data() + w * n : nullptr;
    const auto [first, last] = candidates(w);
    for (auto it = first; it != last; ++it) {
      const std::size_t i = *it;
      const double h = dot(p.position[i] - wall.point, wall.normal);
      const double overlap = p.radius[i] - h;
      if (overlap <= 0.0) {
        if constexpr (Friction && !AtRest) hist[i] = Vec3{};
        continue;
      }
      const PairLaw& law = s.laws(p.material[i], wall.law_index);
      sum -= wall_contact<Friction, AtRest>(s, i, law, overlap, nrm, wall_velocity, Friction ? hist + i : nullptr, force,
                                            torque, tally, w);
    }
    on_wall[w++] = sum;
  }
  for (const CylinderWall& wall : s.walls.cylinders) {
    Vec3 sum{};
    Vec3* hist = Friction ? s.wall_history.data() + w * n : nullptr;
    const auto [first, last] = candidates(w);
    for (auto it = first; it != last; ++it) {
      const std::size_t i = *it;
      const Vec3 rho{p.position[i].x - wall.axis_x, p.position[i].y - wall.axis_y, 0.0};
      const double rho_len = norm(rho);
      const double overlap = rho_len + p.radius[i] - wall.radius;
      if (overlap <= 0.0 || rho_len == 0.0) {
        if constexpr (Friction && !AtRest) hist[i] = Vec3{};
        continue;
      }
      const PairLaw& law = s.laws(p.material[i], wall.law_index);
      sum -= wall_contact<Friction, AtRest>(s, i, law, overlap, (1.0 / rho_len) * rho, Vec3{},
                                            Friction ? hist + i : nullptr, force, torque, tally, w);
    }
    on_wall[w++] = sum;
  }
}

// Without effect contact: the body force alone, and no lists at all.
inline void body_forces(MechanicsSystem& s, std::vector<Vec3>& force, std::vector<Vec3>& torque) {
  const Particles& p = s.particles;
  force.assign(p.size(), Vec3{});
  torque.assign(p.size(), Vec3{});
  if (s.model.gravity)
    for (std::size_t i = 0; i < p.size(); ++i) force[i] = p.mass[i] * s.gravity;
  if (s.model.dimension == 2)
    for (Vec3& f : force) f.z = 0.0;
}

}  // namespace tpd::mechanics::detail
