// The contact-conductance network of physics.md section 3: one edge per particle contact with
// H_ij = 2 k_ij a_ij, a_ij = sqrt(R* d) (the Hertz contact radius, = (3 F_n R* / (4 E*))^(1/3)),
// k_ij = 2 k_i k_j / (k_i + k_j); one link per contact with an isothermal wall, k_iw = 2 k_i k_w / (k_i + k_w)
// (2 k_i for a wall without conductivity). Insulated walls get no links.
#pragma once
#include <cstdint>
#include <vector>

#include "mechanics/contact_graph.hpp"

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

// The network of the contacts `g`, into `net` (its buffers reused). material: per particle, an index
// into conductivity [W/(m K)]; walls: one entry per wall of the graph's numbering.
void build_network(const mechanics::ContactGraph& g, const std::vector<std::uint16_t>& material,
                   const std::vector<double>& conductivity, const std::vector<WallConduction>& walls,
                   ConductanceNetwork& net);
ConductanceNetwork build_network(const mechanics::ContactGraph& g, const std::vector<std::uint16_t>& material,
                                 const std::vector<double>& conductivity, const std::vector<WallConduction>& walls);

// The conductance of each contact of g [W/K], from net built from g: its edge or wall link, or 0 for a
// contact with an insulated wall (which has no link).
void contact_conductances(const mechanics::ContactGraph& g, const ConductanceNetwork& net, std::vector<double>& H);

// Q_w = sum over wall w's links H_iw (T_w - T_i) [W], positive into the bed; Q has one entry per wall.
void wall_heat(const ConductanceNetwork& net, const double* T, const std::vector<double>& wall_temperature, double* Q);

}  // namespace tpd::thermal
