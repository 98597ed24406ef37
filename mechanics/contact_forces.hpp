// The mechanics force operator: F_i and T_i of every particle from its contacts (Hertz-Mindlin,
// mechanics/contact_law.hpp) with other particles and with walls, plus m_i g. Stateless apart from
// the contact history it updates; the stepper that advances the state lives elsewhere.
#pragma once
#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

// Zeroes and recomputes particles.force/torque and every wall's force (with s.threads threads). Rebuilds the
// neighbour list and the walls' candidate lists when they have become invalid. In 2D the out-of-plane
// force and in-plane torques are removed.
void compute_forces(MechanicsSystem& s);

}  // namespace tpd::mechanics
