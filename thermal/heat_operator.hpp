// The network heat equation as an operator, used by every integrator:
//   C dT/dt = -L T + b,  L = graph Laplacian of H_ij plus diag(sum_w H_iw),  b_i = sum_w H_iw T_w
// so f(T) = C^-1 (b - L T), J = -C^-1 L; the heat into the bed through wall w is
// Q_w = sum_i H_iw (T_w - T_i) [W], and the thermal energy is E = sum_i C_i T_i [J].
// A particle without contacts has a zero row: it keeps its temperature. L's values are refilled in place
// while the contacts join the same grains; its pattern is rebuilt (directly in compressed form) when a
// contact appears or vanishes. No explicit zeros are kept: they would change the fill-reducing ordering
// of the factorisations, and so the rounding of every run.
#pragma once
#include <Eigen/Sparse>
#include <cstdint>
#include <vector>

#include "thermal/conductance_network.hpp"

namespace tpd::thermal {

// What changed in an operator (or in the state an integrator advances) since an integrator last used it.
enum class Change {
  none,
  values,             // the conductances, on the same sparsity pattern
  pattern,            // contacts appeared or vanished: a new sparsity pattern
  wall_temperatures,  // a wall temperature stepped (a discontinuity of the right-hand side)
  state,              // the temperatures were set from outside (a restart point, a state reset)
};

class HeatOperator {
 public:
  HeatOperator() = default;
  // capacity: C_i = m_i c_i [J/K]; wall_temperature: [K] per wall (ignored for walls without links).
  HeatOperator(ConductanceNetwork network, Eigen::VectorXd capacity, std::vector<double> wall_temperature);

  // Takes the conductances of `network` (same nodes and walls; edges i < j in ascending (i, j) order, as
  // the contact graph lists them, for the fast paths): refills L and b in place when its edges make L's
  // pattern (Change::values, no allocation), and rebuilds the pattern otherwise (Change::pattern).
  Change set_network(const ConductanceNetwork& network);
  // New capacities C_i [J/K] for the same nodes (the grains were renumbered: coupling/scene_order.hpp).
  void set_capacity(const Eigen::VectorXd& capacity);
  // Change::wall_temperatures if any differs from the current ones, Change::none otherwise.
  Change set_wall_temperatures(const std::vector<double>& wall_temperature);  // [K]
  const std::vector<double>& wall_temperatures() const { return wall_temperature_; }

  std::size_t size() const { return static_cast<std::size_t>(capacity_.size()); }
  std::size_t walls() const { return network_.walls; }

  void rhs(const double* T, double* dTdt) const;  // [K/s]
  // The rows lo <= i < hi of rhs into dTdt[0 .. hi - lo), reading T [K] at those rows and their neighbours
  // only (the rows one MPI rank owns: thermal/cvode_ranks_integrator.hpp).
  void rhs_rows(const double* T, std::size_t lo, std::size_t hi, double* dTdt) const;  // [K/s]
  // wall_heat from the links of the grains lo <= i < hi only [W] (a rank's share of the sum), with
  // T_rows[i - lo] the temperature [K] of grain i.
  void wall_heat_rows(const double* T_rows, std::size_t lo, std::size_t hi, double* Q) const;
  void wall_heat(const double* T, double* Q) const;  // [W] per wall, positive into the bed
  double energy(const double* T) const;               // [J] sum C T
  void apply_jacobian(const double* v, double* Jv) const;  // J v = -C^-1 L v

  const Eigen::SparseMatrix<double>& laplacian() const { return laplacian_; }  // L [W/K]
  // Unique over the process for every sparsity pattern L has had: equal ids, equal patterns.
  std::uint64_t pattern_id() const { return pattern_id_; }
  // How often set_network rebuilt the pattern, and how often it refilled the values in place.
  long pattern_rebuilds() const { return pattern_rebuilds_; }
  long value_updates() const { return value_updates_; }
  const Eigen::VectorXd& capacity() const { return capacity_; }                // C [J/K]
  Eigen::SparseMatrix<double> jacobian() const;                                // -C^-1 L [1/s]
  // The explicit-Euler stability scale min_i C_i / L_ii over connected nodes [s] (infinity if none).
  double stability_limit() const;
  // max_i (L_ii / C_i) / min_i (L_ii / C_i) over connected nodes: the spread of the network's time scales.
  double stiffness_ratio() const;
  const ConductanceNetwork& network() const { return network_; }

 private:
  void build_pattern();  // fills the values too
  void build_pattern_from_triplets();
  bool find_slots();  // slot_ for network_ in the current pattern; false if the edges do not make it
  void fill_values();
  void fill_source();

  ConductanceNetwork network_;
  Eigen::VectorXd capacity_, inv_capacity_;
  std::vector<double> wall_temperature_;
  // L in compressed column form. L is symmetric in pattern and values, so its arrays read as row-major
  // too: products use them that way (Map below), with no second copy.
  Eigen::SparseMatrix<double> laplacian_;
  // Where each contribution goes in L's values, in the order of the network: 4 per edge (ii, jj, ij, ji),
  // 1 per wall link (ii). Refilling in this order sums every entry as the triplet assembly did.
  std::vector<Eigen::Index> slot_;
  std::vector<Eigen::Index> diagonal_;  // slot of L_ii
  std::vector<Eigen::Index> cursor_;    // per column, scratch of find_slots
  std::uint64_t pattern_id_ = 0;
  long pattern_rebuilds_ = 0, value_updates_ = 0;
  Eigen::VectorXd source_;  // b [W]
};

}  // namespace tpd::thermal
