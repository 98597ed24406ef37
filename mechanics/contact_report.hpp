// What the frames show of each contact beyond the contact graph: the tangential force at rest
// |F_t| = min(k_t |xi|, mu F_n), k_t = 8 G* a, a = sqrt(R* d), F_n the elastic normal force (the spring of
// contact_law.hpp as the last force evaluation left it: what the at-rest pass applies, and in a bed at rest
// the force; in a moving bed the damping terms are left out), and the contact as a line from grain i's
// centre to grain j's centre, or to the point of the wall it touches (x_i + (r_i - d) n, n towards the wall).
#pragma once
#include <vector>

#include "mechanics/contact_graph.hpp"
#include "mechanics/vec3.hpp"

namespace tpd::mechanics {

struct MechanicsSystem;

struct ContactReport {
  std::vector<double> tangential_force;  // [N] per contact of the graph, at rest; zero without friction
  std::vector<Vec3> end_i, end_j;        // [m] the two ends of its line
};

// g must be the contact graph of s's current state (mechanics/contact_graph.hpp: current_contacts).
void report_contacts(const MechanicsSystem& s, const ContactGraph& g, ContactReport& out);

}  // namespace tpd::mechanics
