// The thermal state of a run: capacities C = m c, wall programs T_w(t), and the operator of the moment.
#include "coupling/thermal_state.hpp"

#include <algorithm>

#include "thermal/conductance_network.hpp"

namespace tpd::coupling {

std::vector<std::string> wall_names(const mechanics::MechanicsSystem& s) {
  std::vector<std::string> names;
  for (std::size_t w = 0; w < s.walls.count(); ++w) names.push_back(s.walls.name(w));
  return names;
}

namespace {
thermal::IntegratorSpec integrator_spec(const io::ConductionSpec& cs) {
  thermal::IntegratorSpec spec;
  spec.kind = cs.integrator;
  spec.linear_solver = cs.linear_solver;
  spec.rtol = cs.rtol;
  spec.atol = cs.atol;
  spec.euler_fraction = cs.euler_fraction;
  return spec;
}
}  // namespace

ThermalState make_thermal_state(const io::Case& c, const mechanics::MechanicsSystem& s) {
  const io::ConductionSpec& cs = *c.conduction;
  ThermalState th;
  const auto n = static_cast<Eigen::Index>(s.particles.size());
  th.temperature = Eigen::VectorXd::Constant(n, cs.initial_temperature);
  th.capacity.resize(n);
  std::vector<double> heat_capacity;  // [J/(kg K)] per material
  for (const std::string& name : c.particles.materials) {
    th.conductivity.push_back(c.materials.at(name).conductivity);
    heat_capacity.push_back(c.materials.at(name).heat_capacity);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    th.capacity[i] = s.particles.mass[k] * heat_capacity[s.particles.material[k]];
  }
  const std::vector<std::string> names = wall_names(s);
  th.wall_conduction.resize(names.size());
  th.program.resize(names.size());
  for (std::size_t w = 0; w < names.size(); ++w) {
    const auto spec = std::find_if(c.walls.begin(), c.walls.end(), [&](const io::WallSpec& ws) { return ws.name == names[w]; });
    const auto prog = std::find_if(cs.walls.begin(), cs.walls.end(), [&](const io::WallTemperature& t) { return t.wall == names[w]; });
    if (prog == cs.walls.end()) continue;  // insulated
    th.program[w] = *prog;
    th.wall_conduction[w].isothermal = true;
    th.wall_conduction[w].conductivity =
        prog->conductivity ? *prog->conductivity : (spec->material ? c.materials.at(*spec->material).conductivity : 0.0);
  }
  thermal::IntegratorSpec spec = integrator_spec(cs);
  if (c.coupling) spec.reinit_on_new_operator = c.coupling->reinit_after_rebuild;
  th.integrator = thermal::make_integrator(spec);
  th.override_temperature.assign(names.size(), std::nullopt);
  thermal::build_network(mechanics::current_contacts(s), s.particles.material, th.conductivity, th.wall_conduction, th.network);
  th.op = thermal::HeatOperator(th.network, th.capacity, th.wall_temperatures(s.time));
  th.op_revision = s.forces_valid ? s.state_revision : ~std::uint64_t{0};
  th.wall_energy.assign(names.size(), 0.0);
  th.initial_energy = th.capacity.dot(th.temperature);
  return th;
}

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
    thermal::build_network(mechanics::current_contacts(s), s.particles.material, conductivity, wall_conduction, network);
    integrator->changed(op.set_network(network));
    op_revision = s.forces_valid ? s.state_revision : ~std::uint64_t{0};
  }
  wall_temperatures(t, wall_scratch);
  integrator->changed(op.set_wall_temperatures(wall_scratch));
}

ThermalSample sample_thermal(const ThermalState& th) {
  const thermal::HeatOperator& op = th.op;
  ThermalSample out;
  const Eigen::VectorXd& T = th.temperature;
  out.mean = T.size() ? T.mean() : 0.0;
  out.min = T.size() ? T.minCoeff() : 0.0;
  out.max = T.size() ? T.maxCoeff() : 0.0;
  out.wall_heat.assign(op.walls(), 0.0);
  op.wall_heat(T.data(), out.wall_heat.data());
  double in = 0.0;
  for (double w : th.wall_energy) in += w;
  out.energy_residual = (op.energy(T.data()) - th.initial_energy) - in;
  return out;
}

}  // namespace tpd::coupling
