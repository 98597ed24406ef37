// Assembly of L and b from the network; products by L in row-major form.
#include "thermal/heat_operator.hpp"

#include <limits>

namespace tpd::thermal {

HeatOperator::HeatOperator(ConductanceNetwork network, Eigen::VectorXd capacity, std::vector<double> wall_temperature)
    : network_(std::move(network)), capacity_(std::move(capacity)) {
  const auto n = static_cast<Eigen::Index>(network_.nodes);
  inv_capacity_ = capacity_.cwiseInverse();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(4 * network_.edges.size() + network_.wall_links.size() + n);
  for (const Edge& e : network_.edges) {
    t.emplace_back(e.i, e.i, e.conductance);
    t.emplace_back(e.j, e.j, e.conductance);
    t.emplace_back(e.i, e.j, -e.conductance);
    t.emplace_back(e.j, e.i, -e.conductance);
  }
  for (const WallLink& w : network_.wall_links) t.emplace_back(w.i, w.i, w.conductance);
  for (Eigen::Index i = 0; i < n; ++i) t.emplace_back(i, i, 0.0);  // a full diagonal: C + gamma L keeps one pattern
  laplacian_.resize(n, n);
  laplacian_.setFromTriplets(t.begin(), t.end());
  laplacian_.makeCompressed();
  laplacian_rows_ = laplacian_;
  set_wall_temperatures(wall_temperature);
}

void HeatOperator::set_wall_temperatures(const std::vector<double>& wall_temperature) {
  wall_temperature_ = wall_temperature;
  wall_temperature_.resize(network_.walls, 0.0);
  source_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(network_.nodes));
  for (const WallLink& w : network_.wall_links) source_[w.i] += w.conductance * wall_temperature_[w.wall];
}

void HeatOperator::rhs(const double* T, double* dTdt) const {
  const auto n = static_cast<Eigen::Index>(network_.nodes);
  Eigen::Map<const Eigen::VectorXd> t(T, n);
  Eigen::Map<Eigen::VectorXd> out(dTdt, n);
  out.noalias() = laplacian_rows_ * t;
  out = (source_ - out).cwiseProduct(inv_capacity_);
}

void HeatOperator::apply_jacobian(const double* v, double* Jv) const {
  const auto n = static_cast<Eigen::Index>(network_.nodes);
  Eigen::Map<const Eigen::VectorXd> x(v, n);
  Eigen::Map<Eigen::VectorXd> out(Jv, n);
  out.noalias() = laplacian_rows_ * x;
  out = -out.cwiseProduct(inv_capacity_);
}

void HeatOperator::wall_heat(const double* T, double* Q) const {
  for (std::size_t w = 0; w < network_.walls; ++w) Q[w] = 0.0;
  for (const WallLink& w : network_.wall_links) Q[w.wall] += w.conductance * (wall_temperature_[w.wall] - T[w.i]);
}

double HeatOperator::energy(const double* T) const {
  const auto n = static_cast<Eigen::Index>(network_.nodes);
  return capacity_.dot(Eigen::Map<const Eigen::VectorXd>(T, n));
}

Eigen::SparseMatrix<double> HeatOperator::jacobian() const {
  Eigen::SparseMatrix<double> j = -(inv_capacity_.asDiagonal() * laplacian_);
  return j;
}

double HeatOperator::stability_limit() const {
  double limit = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < laplacian_.rows(); ++i) {
    const double d = laplacian_.coeff(i, i);
    if (d > 0.0) limit = std::min(limit, capacity_[i] / d);
  }
  return limit;
}

double HeatOperator::stiffness_ratio() const {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (Eigen::Index i = 0; i < laplacian_.rows(); ++i) {
    const double d = laplacian_.coeff(i, i);
    if (d <= 0.0) continue;
    lo = std::min(lo, d / capacity_[i]);
    hi = std::max(hi, d / capacity_[i]);
  }
  return hi > 0.0 ? hi / lo : 1.0;
}

}  // namespace tpd::thermal
