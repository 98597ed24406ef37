// The thermal state of a case (coupling/thermal_setup.hpp): C_i = m_i c_i from the grains' materials,
// each isothermal wall's program and conductivity, the integrator, and the operator of the first contacts.
#include "coupling/thermal_setup.hpp"

#include <algorithm>

namespace tpd::coupling {

namespace {
thermal::IntegratorSpec integrator_spec(const io::ConductionSpec& cs) {
  thermal::IntegratorSpec spec;
  spec.kind = cs.integrator;
  spec.linear_solver = cs.linear_solver;
  spec.rtol = cs.rtol;
  spec.atol = cs.atol;
  spec.euler_fraction = cs.euler_fraction;
  spec.on_ranks = cs.on_ranks;
  return spec;
}
}  // namespace

thermal::ThermalState make_thermal_state(const io::Case& c, const mechanics::MechanicsSystem& s) {
  const io::ConductionSpec& cs = *c.conduction;
  thermal::ThermalState th;
  const auto n = static_cast<Eigen::Index>(s.particles.size());
  th.temperature = Eigen::VectorXd::Constant(n, cs.initial_temperature);
  th.bed_nodes = s.particles.mobile;
  th.capacity.resize(n);
  std::vector<double> heat_capacity;  // [J/(kg K)] per contact-table row: the grain materials, then the walls'
  for (const std::string& name : c.particles.materials) {
    th.conductivity.push_back(c.materials.at(name).conductivity);
    heat_capacity.push_back(c.materials.at(name).heat_capacity);
  }
  for (const io::WallSpec& w : c.walls) {  // a glued grain has its wall's row (rigid walls have none)
    th.conductivity.push_back(w.material ? c.materials.at(*w.material).conductivity : 0.0);
    heat_capacity.push_back(w.material ? c.materials.at(*w.material).heat_capacity : 0.0);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    th.capacity[i] = s.particles.mass[k] * heat_capacity[s.particles.material[k]];
  }
  const std::vector<std::string> names = s.walls.names();
  th.wall_conduction.resize(names.size());
  th.program.resize(names.size());
  for (std::size_t w = 0; w < names.size(); ++w) {
    const auto spec = std::find_if(c.walls.begin(), c.walls.end(), [&](const io::WallSpec& ws) { return ws.name == names[w]; });
    const auto prog = std::find_if(cs.walls.begin(), cs.walls.end(), [&](const io::WallTemperature& t) { return t.wall == names[w]; });
    if (prog == cs.walls.end()) continue;  // insulated
    th.program[w] = static_cast<const thermal::TemperatureProgram&>(*prog);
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
  th.network_revision = s.state_revision;
  th.wall_energy.assign(names.size(), 0.0);
  th.initial_energy = th.capacity.dot(th.temperature);
  return th;
}

}  // namespace tpd::coupling
