// The benchmarks' heat problem (bench/bed_heat.hpp).
#include "bench/bed_heat.hpp"

#include <algorithm>
#include <vector>

#include "mechanics/contact_graph.hpp"
#include "mechanics/material.hpp"
#include "thermal/conductance_network.hpp"

namespace tpd::bench {

using namespace thermal;

HeatOperator bed_heat_operator(const mechanics::MechanicsSystem& s) {
  const mechanics::Material glass = mechanics::builtin_materials().at("glass");
  std::vector<WallConduction> walls(s.walls.count());
  walls[0] = {true, 0.0};  // the bottom wall, rigid and perfectly conducting: k_iw = 2 k_i
  ConductanceNetwork net = build_network(mechanics::build_contact_graph(s), s.particles.material, {glass.conductivity}, walls);
  Eigen::VectorXd c(static_cast<Eigen::Index>(s.particles.size()));  // [J/K]
  for (Eigen::Index i = 0; i < c.size(); ++i) c[i] = s.particles.mass[static_cast<std::size_t>(i)] * glass.heat_capacity;
  std::vector<double> wall_t(s.walls.count(), 300.0);  // [K]
  wall_t[0] = 400.0;
  return HeatOperator(std::move(net), std::move(c), wall_t);
}

double median_time_constant(const HeatOperator& op) {
  std::vector<double> tau;  // [s]
  const auto& L = op.laplacian();
  for (Eigen::Index i = 0; i < L.rows(); ++i)
    if (L.coeff(i, i) > 0.0) tau.push_back(op.capacity()[i] / L.coeff(i, i));
  std::nth_element(tau.begin(), tau.begin() + static_cast<long>(tau.size() / 2), tau.end());
  return tau[tau.size() / 2];
}

}  // namespace tpd::bench
