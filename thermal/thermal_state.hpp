// What a run with effect `conduction` carries and a run without it does not have at all: the
// temperatures, capacities C_i = m_i c_i, the walls' temperature programs T_w(t), the chosen integrator,
// the heat that has passed through each wall, and the operator C dT/dt = -L T + b of the current contacts.
// Built by coupling/thermal_setup.cpp from the case, only when conduction is on.
#pragma once
#include <type_traits>
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mechanics/mechanics_system.hpp"
#include "thermal/conductance_network.hpp"
#include "thermal/temperature_program.hpp"
#include "thermal/heat_operator.hpp"
#include "thermal/thermal_integrator.hpp"

namespace tpd::thermal {


struct ThermalState {
  Eigen::VectorXd temperature;       // [K] per particle
  // Nodes 0..bed_nodes-1 are the bed's grains; the rest are rough walls' glued grains (no links: the
  // network lists their contacts as their walls'), which keep their temperature and stay out of the means.
  std::size_t bed_nodes = 0;
  double bed_mean() const { return bed_nodes ? temperature.head(static_cast<Eigen::Index>(bed_nodes)).mean() : 0.0; }  // [K]
  Eigen::VectorXd capacity;          // [J/K] per particle
  std::vector<double> conductivity;  // [W/(m K)] per contact-table row (Particles::material): grain materials, then walls
  std::vector<WallConduction> wall_conduction;     // per wall, planes first then cylinders
  std::vector<std::optional<TemperatureProgram>> program;  // per wall; none: insulated
  std::unique_ptr<ThermalIntegrator> integrator;
  IntegratorStats resumed_stats;  // the integrator's statistics before the run was last resumed
  IntegratorStats total_stats() const { return resumed_stats + integrator->stats(); }
  std::vector<double> wall_energy;   // [J] heat that has entered through each wall since the start
  double initial_energy = 0.0;       // [J] sum C T at the start
  std::optional<double> steady_time; // [s] when a heat stage last found the steady state
  std::vector<std::optional<double>> override_temperature;  // [K] per wall, set by a stage; wins over the program

  // The heat operator of the current contacts, kept and updated in place (thermal/heat_operator.hpp),
  // and the network it was last given (a buffer reused from one update to the next).
  HeatOperator op;
  ConductanceNetwork network;
  std::uint64_t op_revision = ~std::uint64_t{0};  // MechanicsSystem::state_revision that `op` follows
  // The state_revision the network was last built from, forces valid or not (a run on ranks builds it from
  // the grains' motion alone: coupling/operator_split.cpp then declares it the completed state's).
  std::uint64_t network_revision = ~std::uint64_t{0};

  std::vector<double> wall_temperatures(double t) const;  // [K] per wall at run time t
  void wall_temperatures(double t, std::vector<double>& out) const;  // the same into a buffer
  std::vector<double> wall_scratch;  // [K] follow()'s buffer for them
  // Brings `op` to the contacts of s and the wall temperatures in force at time t (nothing to do when
  // neither changed) and tells the integrator what changed. The one place the operator is updated.
  void follow(const mechanics::MechanicsSystem& s, double t);
};

// The checkpointed fields (io/checkpoint_archive.hpp). The integrator's statistics are saved as the whole
// run's and restored as what came before the resume; a restored state restarts the integrator.
template <class Archive, class Self>
  requires std::is_same_v<std::remove_const_t<Self>, ThermalState>
void checkpoint_fields(Archive& a, Self& th) {
  a.reals("thermal/temperature", th.temperature);
  a.reals("thermal/wall_energy", th.wall_energy);
  a.real_pack("thermal/initial_energy", th.initial_energy);
  a.real_pack("thermal/steady_time", th.steady_time);
  a.reals("thermal/override_temperature", th.override_temperature);
  if constexpr (Archive::loading) {
    checkpoint_fields(a, "thermal/solver_stats", th.resumed_stats);
    th.integrator->changed(Change::state);
  } else {
    const IntegratorStats total = th.total_stats();
    checkpoint_fields(a, "thermal/solver_stats", total);
  }
}

// What series.csv and summary.json report of the heat side.
struct ThermalSample {
  double mean = 0.0, min = 0.0, max = 0.0;  // [K]
  std::vector<double> wall_heat;            // [W] per wall, positive into the bed
  double energy_residual = 0.0;             // [J] (sum C T - E0) - sum_w W_w
};
// From th.op: call th.follow first.
ThermalSample sample_thermal(const ThermalState& th);

}  // namespace tpd::thermal
