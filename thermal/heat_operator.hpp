// The network heat equation as an operator, used by every integrator:
//   C dT/dt = -L T + b,  L = graph Laplacian of H_ij plus diag(sum_w H_iw),  b_i = sum_w H_iw T_w
// so f(T) = C^-1 (b - L T), J = -C^-1 L; the heat into the bed through wall w is
// Q_w = sum_i H_iw (T_w - T_i) [W], and the thermal energy is E = sum_i C_i T_i [J].
// A particle without contacts has a zero row: it keeps its temperature.
#pragma once
#include <Eigen/Sparse>
#include <vector>

#include "thermal/conductance_network.hpp"

namespace tpd::thermal {

class HeatOperator {
 public:
  // capacity: C_i = m_i c_i [J/K]; wall_temperature: [K] per wall (ignored for walls without links).
  HeatOperator(ConductanceNetwork network, Eigen::VectorXd capacity, std::vector<double> wall_temperature);

  std::size_t size() const { return static_cast<std::size_t>(capacity_.size()); }
  std::size_t walls() const { return network_.walls; }

  void set_wall_temperatures(const std::vector<double>& wall_temperature);  // [K]
  const std::vector<double>& wall_temperatures() const { return wall_temperature_; }

  void rhs(const double* T, double* dTdt) const;  // [K/s]
  void wall_heat(const double* T, double* Q) const;  // [W] per wall, positive into the bed
  double energy(const double* T) const;               // [J] sum C T
  void apply_jacobian(const double* v, double* Jv) const;  // J v = -C^-1 L v

  const Eigen::SparseMatrix<double>& laplacian() const { return laplacian_; }  // L [W/K]
  const Eigen::VectorXd& capacity() const { return capacity_; }                // C [J/K]
  Eigen::SparseMatrix<double> jacobian() const;                                // -C^-1 L [1/s]
  // The explicit-Euler stability scale min_i C_i / L_ii over connected nodes [s] (infinity if none).
  double stability_limit() const;
  // max_i (L_ii / C_i) / min_i (L_ii / C_i) over connected nodes: the spread of the network's time scales.
  double stiffness_ratio() const;
  const ConductanceNetwork& network() const { return network_; }

 private:
  ConductanceNetwork network_;
  Eigen::VectorXd capacity_, inv_capacity_;
  std::vector<double> wall_temperature_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> laplacian_rows_;  // for fast products
  Eigen::SparseMatrix<double> laplacian_;
  Eigen::VectorXd source_;  // b [W]
};

}  // namespace tpd::thermal
