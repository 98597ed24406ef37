// The thermal state of a run (thermal/thermal_state.hpp): wall temperatures T_w(t), the operator brought to
// the current contacts, and the sample of the heat side.
#include "thermal/thermal_state.hpp"

#include <algorithm>

#include "thermal/conductance_network.hpp"

namespace tpd::thermal {

std::vector<double> ThermalState::wall_temperatures(double t) const {
  std::vector<double> out;
  wall_temperatures(t, out);
  return out;
}

void ThermalState::wall_temperatures(double t, std::vector<double>& out) const {
  out.assign(program.size(), 0.0);
  for (std::size_t w = 0; w < program.size(); ++w) {
    if (program[w]) out[w] = program[w]->at(t);
    if (w < override_temperature.size() && override_temperature[w]) out[w] = *override_temperature[w];
  }
}

void ThermalState::follow(const mechanics::MechanicsSystem& s, double t) {
  if (!s.forces_valid || s.state_revision != op_revision) {
    build_network(mechanics::current_contacts(s), s.particles.material, conductivity, wall_conduction, network);
    integrator->changed(op.set_network(network));
    op_revision = s.forces_valid ? s.state_revision : ~std::uint64_t{0};
    network_revision = s.state_revision;
  }
  wall_temperatures(t, wall_scratch);
  integrator->changed(op.set_wall_temperatures(wall_scratch));
}

ThermalSample sample_thermal(const ThermalState& th) {
  const HeatOperator& op = th.op;
  ThermalSample out;
  const Eigen::VectorXd& T = th.temperature;
  const auto bed = T.head(static_cast<Eigen::Index>(th.bed_nodes));
  out.mean = th.bed_mean();
  out.min = bed.size() ? bed.minCoeff() : 0.0;
  out.max = bed.size() ? bed.maxCoeff() : 0.0;
  out.wall_heat.assign(op.walls(), 0.0);
  op.wall_heat(T.data(), out.wall_heat.data());
  double in = 0.0;
  for (double w : th.wall_energy) in += w;
  out.energy_residual = (op.energy(T.data()) - th.initial_energy) - in;
  return out;
}

}  // namespace tpd::thermal
