// Explicit Euler: T += h f(T), W_w += h Q_w(T) (so sum C dT = sum W_w holds to round-off).
// dopri5 integrates the augmented state [T; W] with W' = Q(T).
#include "thermal/explicit_integrators.hpp"

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cmath>
#include <stdexcept>

namespace tpd::thermal {
namespace {

namespace odeint = boost::numeric::odeint;

class ExplicitEuler : public ThermalIntegrator {
 public:
  explicit ExplicitEuler(const IntegratorSpec& spec) : fraction_(spec.euler_fraction) {}
  void advance(const HeatOperator& op, double t0, double t1, Eigen::VectorXd& T,
               std::vector<double>& wall_energy) override {
    if (t1 <= t0) return;
    const double limit = op.stability_limit();
    const double span = t1 - t0;
    const long n = std::isfinite(limit) ? std::max(1L, static_cast<long>(std::ceil(span / (fraction_ * limit)))) : 1L;
    const double h = span / static_cast<double>(n);
    dT_.resize(T.size());
    q_.assign(op.walls(), 0.0);
    for (long k = 0; k < n; ++k) {
      op.rhs(T.data(), dT_.data());
      op.wall_heat(T.data(), q_.data());
      for (std::size_t w = 0; w < op.walls(); ++w) wall_energy[w] += h * q_[w];
      T += h * dT_;
    }
    stats_.steps += n;
    stats_.rhs_evaluations += n;
  }
  void changed(Change what) override {
    if (what == Change::wall_temperatures || what == Change::state) ++stats_.restarts;
  }
  IntegratorStats stats() const override { return stats_; }
  std::string describe() const override { return "euler"; }

 private:
  double fraction_;
  Eigen::VectorXd dT_;
  std::vector<double> q_;
  IntegratorStats stats_;
};

class Dopri5 : public ThermalIntegrator {
 public:
  explicit Dopri5(const IntegratorSpec& spec) : spec_(spec) {}
  void advance(const HeatOperator& op, double t0, double t1, Eigen::VectorXd& T,
               std::vector<double>& wall_energy) override {
    if (t1 <= t0) return;
    const Eigen::Index n = T.size();
    const auto walls = static_cast<Eigen::Index>(op.walls());
    Eigen::VectorXd x(n + walls);
    x.head(n) = T;
    x.tail(walls).setZero();
    auto system = [&](const Eigen::VectorXd& y, Eigen::VectorXd& dy, double) {
      dy.resize(y.size());
      op.rhs(y.data(), dy.data());
      op.wall_heat(y.data(), dy.data() + n);
      ++stats_.rhs_evaluations;
    };
    using Stepper = odeint::runge_kutta_dopri5<Eigen::VectorXd, double, Eigen::VectorXd, double,
                                               odeint::vector_space_algebra>;
    const double h0 = std::isfinite(op.stability_limit()) ? op.stability_limit() : (t1 - t0);
    const std::size_t steps = odeint::integrate_adaptive(
        odeint::make_controlled<Stepper>(spec_.atol, spec_.rtol), system, x, t0, t1, std::min(h0, t1 - t0));
    stats_.steps += static_cast<long>(steps);
    T = x.head(n);
    for (Eigen::Index w = 0; w < walls; ++w) wall_energy[static_cast<std::size_t>(w)] += x[n + w];
  }
  void changed(Change what) override {
    if (what == Change::wall_temperatures || what == Change::state) ++stats_.restarts;
  }
  IntegratorStats stats() const override { return stats_; }
  std::string describe() const override { return "dopri5"; }

 private:
  IntegratorSpec spec_;
  IntegratorStats stats_;
};

}  // namespace

std::unique_ptr<ThermalIntegrator> make_explicit_euler(const IntegratorSpec& spec) {
  return std::make_unique<ExplicitEuler>(spec);
}
std::unique_ptr<ThermalIntegrator> make_dopri5(const IntegratorSpec& spec) { return std::make_unique<Dopri5>(spec); }

}  // namespace tpd::thermal
