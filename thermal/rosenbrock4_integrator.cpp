// Boost.Odeint's rosenbrock4 on the augmented state [T; W], W' = Q(T), with the constant dense Jacobian
// [[-C^-1 L, 0], [dQ/dT, 0]]. Compiled as C++17: Boost 1.74's uBLAS uses allocator members C++20 removed.
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <stdexcept>

#include "thermal/rosenbrock4_integrator.hpp"

namespace tpd::thermal {
namespace {

namespace odeint = boost::numeric::odeint;

class Rosenbrock4 : public ThermalIntegrator {
 public:
  explicit Rosenbrock4(const IntegratorSpec& spec) : spec_(spec) {}
  void advance(const HeatOperator& op, double t0, double t1, Eigen::VectorXd& T,
               std::vector<double>& wall_energy) override {
    if (t1 <= t0) return;
    if (op.size() > rosenbrock4_max_nodes)
      throw std::runtime_error("rosenbrock4 builds a dense Jacobian: " + std::to_string(op.size()) +
                               " particles is more than its limit of " + std::to_string(rosenbrock4_max_nodes) +
                               "; use cvode");
    namespace ublas = boost::numeric::ublas;
    const std::size_t n = op.size(), walls = op.walls();
    ublas::vector<double> x(n + walls);
    for (std::size_t i = 0; i < n; ++i) x[i] = T[static_cast<Eigen::Index>(i)];
    for (std::size_t w = 0; w < walls; ++w) x[n + w] = 0.0;
    // The augmented Jacobian [[-C^-1 L, 0], [dQ/dT, 0]] is constant: build it once per call.
    ublas::matrix<double> jac(n + walls, n + walls, 0.0);
    const Eigen::SparseMatrix<double>& L = op.laplacian();
    for (Eigen::Index c = 0; c < L.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(L, c); it; ++it)
        jac(static_cast<std::size_t>(it.row()), static_cast<std::size_t>(it.col())) = -it.value() / op.capacity()[it.row()];
    for (const WallLink& link : op.network().wall_links) jac(n + link.wall, link.i) -= link.conductance;
    auto system = [&](const ublas::vector<double>& y, ublas::vector<double>& dy, double) {
      op.rhs(&y[0], &dy[0]);
      if (walls) op.wall_heat(&y[0], &dy[n]);
      ++stats_.rhs_evaluations;
    };
    auto jacobian = [&](const ublas::vector<double>&, ublas::matrix<double>& J, double, ublas::vector<double>& dfdt) {
      J = jac;
      for (std::size_t k = 0; k < dfdt.size(); ++k) dfdt[k] = 0.0;
      ++stats_.linear_setups;
    };
    const double h0 = std::isfinite(op.stability_limit()) ? op.stability_limit() : (t1 - t0);
    const std::size_t steps =
        odeint::integrate_adaptive(odeint::make_controlled<odeint::rosenbrock4<double>>(spec_.atol, spec_.rtol),
                                   std::make_pair(system, jacobian), x, t0, t1, std::min(h0, t1 - t0));
    stats_.steps += static_cast<long>(steps);
    for (std::size_t i = 0; i < n; ++i) T[static_cast<Eigen::Index>(i)] = x[i];
    for (std::size_t w = 0; w < walls; ++w) wall_energy[w] += x[n + w];
  }
  void changed(Change what) override {
    if (what == Change::wall_temperatures || what == Change::state) ++stats_.restarts;
  }
  IntegratorStats stats() const override { return stats_; }
  std::string describe() const override { return "rosenbrock4"; }

 private:
  IntegratorSpec spec_;
  IntegratorStats stats_;
};

}  // namespace

std::unique_ptr<ThermalIntegrator> make_rosenbrock4(const IntegratorSpec& spec) {
  return std::make_unique<Rosenbrock4>(spec);
}

}  // namespace tpd::thermal
