// Network from the contact graph: H = 2 k a with a = sqrt(R* d) for every grain pair and wall contact.
#include "thermal/conductance_network.hpp"

#include <cmath>

namespace tpd::thermal {

void build_network(const mechanics::ContactGraph& g, const std::vector<std::uint16_t>& material,
                   const std::vector<double>& conductivity, const std::vector<WallConduction>& walls,
                   ConductanceNetwork& net) {
  net.nodes = g.particles;
  net.walls = g.walls;
  net.edges.clear();
  net.wall_links.clear();
  for (std::size_t c = 0; c < g.size(); ++c) {
    const std::uint32_t i = g.i[c];
    const double ki = conductivity[material[i]];
    if (!mechanics::is_wall_partner(g.j[c])) {
      const auto j = static_cast<std::uint32_t>(g.j[c]);
      const double kj = conductivity[material[j]];
      const double k = 2.0 * ki * kj / (ki + kj);
      net.edges.push_back({i, j, 2.0 * k * std::sqrt(g.r_star[c] * g.overlap[c])});
    } else {
      const auto w = static_cast<std::uint32_t>(mechanics::wall_of_partner(g.j[c]));
      const WallConduction& wall = walls[w];
      if (!wall.isothermal) continue;
      const double k = wall.conductivity > 0.0 ? 2.0 * ki * wall.conductivity / (ki + wall.conductivity) : 2.0 * ki;
      net.wall_links.push_back({i, w, 2.0 * k * std::sqrt(g.r_star[c] * g.overlap[c])});
    }
  }
}

ConductanceNetwork build_network(const mechanics::ContactGraph& g, const std::vector<std::uint16_t>& material,
                                 const std::vector<double>& conductivity, const std::vector<WallConduction>& walls) {
  ConductanceNetwork net;
  build_network(g, material, conductivity, walls, net);
  return net;
}

void contact_conductances(const mechanics::ContactGraph& g, const ConductanceNetwork& net, std::vector<double>& H) {
  H.assign(g.size(), 0.0);
  std::size_t e = 0, l = 0;
  for (std::size_t c = 0; c < g.size(); ++c) {
    if (!mechanics::is_wall_partner(g.j[c])) {
      H[c] = net.edges[e++].conductance;  // build_network makes an edge of every grain pair, in order
    } else if (l < net.wall_links.size() && net.wall_links[l].i == g.i[c] &&
               net.wall_links[l].wall == mechanics::wall_of_partner(g.j[c])) {
      H[c] = net.wall_links[l++].conductance;  // and a link of every contact with an isothermal wall
    }
  }
}

void wall_heat(const ConductanceNetwork& net, const double* T, const std::vector<double>& wall_temperature, double* Q) {
  for (std::size_t w = 0; w < net.walls; ++w) Q[w] = 0.0;
  for (const WallLink& l : net.wall_links) Q[l.wall] += l.conductance * (wall_temperature[l.wall] - T[l.i]);
}

}  // namespace tpd::thermal
