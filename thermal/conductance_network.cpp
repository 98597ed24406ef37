// Network from the contact list: H = 2 k a with a = sqrt(R* d) for every overlapping pair and wall contact.
#include "thermal/conductance_network.hpp"

#include <cmath>

#include "mechanics/observables.hpp"

namespace tpd::thermal {

ConductanceNetwork build_network(const mechanics::MechanicsSystem& s, const std::vector<double>& conductivity,
                                 const std::vector<WallConduction>& walls) {
  const mechanics::Particles& p = s.particles;
  ConductanceNetwork net;
  net.nodes = p.size();
  net.walls = s.walls.count();
  for (const mechanics::ContactRecord& c : mechanics::collect_contacts(s)) {
    const double ki = conductivity[p.material[c.i]];
    if (c.j >= 0) {
      const auto j = static_cast<std::uint32_t>(c.j);
      const double kj = conductivity[p.material[j]];
      const double r_star = p.radius[c.i] * p.radius[j] / (p.radius[c.i] + p.radius[j]);
      const double k = 2.0 * ki * kj / (ki + kj);
      net.edges.push_back({c.i, j, 2.0 * k * std::sqrt(r_star * c.overlap)});
    } else {
      const auto w = static_cast<std::uint32_t>(-(c.j + 1));
      const WallConduction& wall = walls[w];
      if (!wall.isothermal) continue;
      const double k = wall.conductivity > 0.0 ? 2.0 * ki * wall.conductivity / (ki + wall.conductivity) : 2.0 * ki;
      net.wall_links.push_back({c.i, w, 2.0 * k * std::sqrt(p.radius[c.i] * c.overlap)});
    }
  }
  return net;
}

}  // namespace tpd::thermal
