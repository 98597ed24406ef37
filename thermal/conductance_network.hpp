// The contact-conductance network of physics.md section 3: one edge per particle contact with
// H_ij = 2 k_ij a_ij, a_ij = sqrt(R* d) (the Hertz contact radius, = (3 F_n R* / (4 E*))^(1/3)),
// k_ij = 2 k_i k_j / (k_i + k_j); one link per contact with an isothermal wall, k_iw = 2 k_i k_w / (k_i + k_w)
// (2 k_i for a wall without conductivity). Insulated walls get no links.
#pragma once
#include <cstdint>
#include <vector>

#include "mechanics/mechanics_system.hpp"

namespace tpd::thermal {

struct Edge {
  std::uint32_t i = 0, j = 0;
  double conductance = 0.0;  // [W/K]
};

struct WallLink {
  std::uint32_t i = 0;     // particle
  std::uint32_t wall = 0;  // wall index: planes first, then cylinders
  double conductance = 0.0;  // [W/K]
};

// How a wall exchanges heat.
struct WallConduction {
  bool isothermal = false;     // false: insulated, no links
  double conductivity = 0.0;   // [W/(m K)]; <= 0: none given, k_iw = 2 k_i
};

struct ConductanceNetwork {
  std::size_t nodes = 0;
  std::size_t walls = 0;
  std::vector<Edge> edges;
  std::vector<WallLink> wall_links;
};

// The network of the current contacts. conductivity: [W/(m K)] per particle material index;
// walls: one entry per wall of s.walls (planes first, then cylinders).
ConductanceNetwork build_network(const mechanics::MechanicsSystem& s, const std::vector<double>& conductivity,
                                 const std::vector<WallConduction>& walls);

}  // namespace tpd::thermal
