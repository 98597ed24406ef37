// The ranks' parts gathered back into the whole bed on every rank (mechanics/domain_mechanics.hpp): every
// grain's state and springs (gather), or only its motion (gather_motion), or the clock and walls alone
// (gather_clock); and the kinetic energy summed over the ranks in rank order.
#include <stdexcept>
#include <string>
#include <vector>

#include "mechanics/contact_forces.hpp"
#include "mechanics/domain_mechanics.hpp"
#include "mechanics/domain_springs.hpp"
#include "mechanics/grain_ids.hpp"
#include "mechanics/observables.hpp"
#include "numerics/rank_collectives.hpp"

namespace tpd::mechanics {

using numerics::all_gather;
using numerics::all_gather_equal;

void DomainMechanics::gather(MechanicsSystem& whole) const {
  struct State {
    Grain grain;
    Vec3 force, torque;  // [N], [N m]
  };
  Particles& p = whole.particles;
  if (p.size() - p.mobile != glued_.size())
    throw std::logic_error("DomainMechanics::gather: not the system it was made from");
  std::vector<State> mine;
  const Particles& lp = local_.particles;
  mine.reserve(local_.owned);
  for (std::size_t i = 0; i < local_.owned; ++i) mine.push_back({Grain::of(lp, i), lp.force[i], lp.torque[i]});
  std::vector<Spring> springs, wall_springs;
  owned_springs(springs, wall_springs);
  // A glued grain's force and torque: every rank's share, summed in rank order.
  std::vector<Vec3> glued_load(lp.force.begin() + static_cast<long>(lp.mobile), lp.force.end());
  glued_load.insert(glued_load.end(), lp.torque.begin() + static_cast<long>(lp.mobile), lp.torque.end());
  std::vector<std::uint32_t>& slot = slot_of_;  // id -> the whole's slot
  slots_by_id(p, slot);
  std::size_t received = 0;
  for (const State& st : all_gather(mine, ranks_)) {
    const std::uint32_t i = slot.at(st.grain.id);
    p.position[i] = st.grain.position;
    p.velocity[i] = st.grain.velocity;
    p.angular_velocity[i] = st.grain.angular_velocity;
    p.radius[i] = st.grain.radius;
    p.inv_mass[i] = st.grain.inv_mass;
    p.inv_inertia[i] = st.grain.inv_inertia;
    p.force[i] = st.force;
    p.torque[i] = st.torque;
    ++received;
  }
  if (received != p.mobile) throw std::logic_error("DomainMechanics::gather: the ranks hold " + std::to_string(received) +
                                                   " moving grains, the whole bed " + std::to_string(p.mobile));
  for (std::size_t g = p.mobile; g < p.size(); ++g) p.force[g] = Vec3{}, p.torque[g] = Vec3{};
  const std::size_t glued = lp.size() - lp.mobile;
  const std::vector<Vec3> loads = all_gather_equal(glued_load, ranks_);  // rank q's: [2 q glued, 2 (q + 1) glued)
  for (std::size_t q = 0; q < static_cast<std::size_t>(ranks_); ++q)
    for (std::size_t g = 0; g < glued; ++g) {
      const std::uint32_t i = slot.at(lp.id[lp.mobile + g]);
      p.force[i] += loads[2 * q * glued + g];
      p.torque[i] += loads[2 * q * glued + glued + g];
    }
  const std::vector<Spring> all_springs = all_gather(springs, ranks_), all_walls = all_gather(wall_springs, ranks_);
  whole.walls = local_.walls;
  whole.time = local_.time;
  whole.steps = local_.steps;
  install_springs(whole, p.size(), all_springs, all_walls, slot_of_);
  refresh_contact_lists(whole);  // the pair constants of the new list
  whole.forces_valid = local_.forces_valid;
  whole.forces_started = false;
  ++whole.state_revision;
}

void DomainMechanics::gather_motion(MechanicsSystem& whole) const {
  struct Motion {
    Vec3 position, velocity, angular_velocity;  // [m], [m/s], [rad/s]
    double radius;                              // [m] (a dynamic expansion response grows it)
    std::uint32_t id;
  };
  Particles& p = whole.particles;
  const Particles& lp = local_.particles;
  std::vector<Motion> mine;
  mine.reserve(local_.owned);
  for (std::size_t i = 0; i < local_.owned; ++i) mine.push_back({lp.position[i], lp.velocity[i], lp.angular_velocity[i], lp.radius[i], lp.id[i]});
  std::vector<std::uint32_t>& slot = slot_of_;  // id -> the whole's slot
  slots_by_id(p, slot);
  for (const Motion& m : all_gather(mine, ranks_)) {
    const std::uint32_t i = slot.at(m.id);
    p.position[i] = m.position;
    p.velocity[i] = m.velocity;
    p.angular_velocity[i] = m.angular_velocity;
    if (p.radius[i] != m.radius) p.set_radius(i, m.radius);
  }
  gather_clock(whole);
}

void DomainMechanics::gather_clock(MechanicsSystem& whole) const {
  whole.walls = local_.walls;
  whole.time = local_.time;
  whole.steps = local_.steps;
  whole.forces_valid = false;
  whole.forces_started = false;
  ++whole.state_revision;
}

double DomainMechanics::kinetic_energy() const {
  const double e = mechanics::kinetic_energy(local_.particles, local_.owned);  // [J] this rank's grains
  double total = 0.0;
  for (double part : all_gather_equal(std::vector<double>{e}, ranks_)) total += part;  // rank order
  return total;
}

}  // namespace tpd::mechanics
