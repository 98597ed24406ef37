// The contact graph: every current contact (overlap d > 0) of the mechanics state as one
// structure-of-arrays list, with its elastic Hertz normal force F_n = 4/3 E* sqrt(R*) d^(3/2).
// Built once per state from the neighbour list and the walls' candidate lists; the conductance network,
// the samples, the frames, the health check and the relaxation's time step all read this one list.
// A glued grain is part of its wall: a grain touching it is listed as touching that wall (with the
// pair's R* and force), so every reader sees a rough wall as a wall.
#pragma once
#include <cstdint>
#include <vector>


namespace tpd::mechanics {

struct MechanicsSystem;

// Wall w of a contact, in the one wall numbering of the run: planes first, then cylinders.
inline std::int32_t wall_partner(std::size_t w) { return -(1 + static_cast<std::int32_t>(w)); }
inline bool is_wall_partner(std::int32_t j) { return j < 0; }
inline std::size_t wall_of_partner(std::int32_t j) { return static_cast<std::size_t>(-(j + 1)); }

struct ContactGraph {
  // Contact k: grain i[k] touches grain j[k] >= 0, or wall wall_of_partner(j[k]). Grain pairs come first
  // (by i, then j), then the walls' contacts (by wall, then grain), then the contacts with glued grains as
  // contacts of their walls (by grain, then glued grain). Both grains of a pair move (j < mobile).
  std::vector<std::uint32_t> i;
  std::vector<std::int32_t> j;
  std::vector<double> overlap;       // [m] d
  std::vector<double> r_star;        // [m] R* = r_i r_j / (r_i + r_j); r_i for a flat wall, the pair's for a glued grain
  std::vector<double> normal_force;  // [N] elastic Hertz normal force
  std::size_t pairs = 0;             // contacts 0..pairs-1 are grain pairs
  // Contacts glued_from..size()-1 are those with glued grains, listed as their walls'; glued_grain[k -
  // glued_from] is the glued grain's slot (what the frames need to draw the contact's line).
  std::size_t glued_from = 0;
  std::vector<std::uint32_t> glued_grain;
  std::size_t particles = 0;         // grains of the state it was built from, glued ones included
  std::size_t mobile = 0;            // of them, the moving ones
  std::size_t walls = 0;             // walls of that state

  std::size_t size() const { return i.size(); }
  std::size_t wall_contacts() const { return size() - pairs; }
  double mean_coordination() const {  // [-] 2 pairs / N over the moving grains: grain-grain contacts only, rattlers included
    return mobile ? 2.0 * static_cast<double>(pairs) / static_cast<double>(mobile) : 0.0;
  }
  std::size_t bytes() const;
};

// Fills g (its buffers are reused) with the contacts of the current state. The walls' candidate lists are
// used when the last force evaluation refreshed them at this state (s.forces_valid); every grain is
// scanned against every wall otherwise.
void build_contact_graph(const MechanicsSystem& s, ContactGraph& g);
ContactGraph build_contact_graph(const MechanicsSystem& s);

// The contact graph of the current state, built at most once per state: kept in s.contacts and rebuilt
// only when a force evaluation (or any change that invalidated the forces) happened since.
const ContactGraph& current_contacts(const MechanicsSystem& s);

}  // namespace tpd::mechanics
