// The mechanics force operator: F_i and T_i of every particle from its contacts (Hertz-Mindlin,
// mechanics/contact_law.hpp) with other particles and with walls, plus m_i g. Stateless apart from
// the contact history it updates; the stepper that advances the state lives elsewhere.
#pragma once
#include <vector>

#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

// Zeroes and recomputes particles.force/torque and every wall's force (with s.threads threads). Rebuilds the
// neighbour list and the walls' candidate lists when they have become invalid. In 2D the out-of-plane
// force and in-plane torques are removed.
void compute_forces(MechanicsSystem& s);

// The forces of the state brought to rest: every velocity zero, so no contact damping and no spring
// increment; each spring as it stands, capped by Coulomb. What a quasi-static state is judged by.
struct RestForces {
  std::vector<Vec3> force;            // [N] net force on each grain: contacts + gravity
  std::vector<Vec3> torque;           // [N m] net torque on each grain
  std::vector<double> contact_load;   // [N] sum of each grain's elastic normal contact forces
  std::vector<double> contact_stiffness;  // [N/m] sum of each grain's normal contact stiffness 3/2 F_n / d
  std::vector<Vec3> wall_force;       // [N] force of the grains on each wall (planes, then cylinders)
  std::vector<double> wall_stiffness; // [N/m] sum of each wall's normal contact stiffness
  double normal_force_sum = 0.0;      // [N] elastic normal forces summed over every contact
  std::size_t contacts = 0;           // grain-grain and grain-wall contacts
};
// Leaves particles.force/torque, the walls' force and the springs as they are (the lists may be rebuilt).
void compute_rest_forces(MechanicsSystem& s, RestForces& out);

// Rebuilds the neighbour list and the walls' candidate lists if the particles or walls have moved too far
// for them (what compute_forces does first).
void refresh_contact_lists(MechanicsSystem& s);

}  // namespace tpd::mechanics
