// Least-squares fits of the compaction laws; see relaxation_fit.hpp. tau is fitted as ln tau (it stays
// positive) and alpha as its absolute value; the standard errors are of alpha and tau themselves.
#include "analysis/relaxation_fit.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>

#include "analysis/mittag_leffler.hpp"

namespace tpd::analysis {

const char* model_name(RelaxationModel m) {
  return m == RelaxationModel::mittag_leffler ? "mittag-leffler" : "stretched-exponential";
}

double relaxation_curve(RelaxationModel m, const RelaxationParameters& p, double phi_0, double x) {
  const double s = std::pow(std::max(0.0, x) / p.tau, p.alpha);
  const double decay = m == RelaxationModel::mittag_leffler ? mittag_leffler(p.alpha, -s) : std::exp(-s);
  return p.phi_inf - (p.phi_inf - phi_0) * decay;
}

namespace {

// v = (phi_inf, alpha, ln tau), or (phi_inf, ln tau) with alpha held at fixed_alpha.
RelaxationParameters from_vector(const Eigen::VectorXd& v, double fixed_alpha) {
  if (v.size() == 2) return {v[0], fixed_alpha, std::exp(v[1])};
  return {v[0], std::abs(v[1]), std::exp(v[2])};
}

struct Residuals {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  RelaxationModel model;
  const std::vector<double>* x;
  const std::vector<double>* y;
  double phi_0;
  int parameters = 3;        // 2: alpha held at fixed_alpha
  double fixed_alpha = 1.0;
  mutable int evaluations = 0;
  int inputs() const { return parameters; }
  int values() const { return static_cast<int>(x->size()); }
  int operator()(const Eigen::VectorXd& v, Eigen::VectorXd& r) const {
    ++evaluations;
    const RelaxationParameters p = from_vector(v, fixed_alpha);
    for (std::size_t k = 0; k < x->size(); ++k)
      r[static_cast<Eigen::Index>(k)] = relaxation_curve(model, p, phi_0, (*x)[k]) - (*y)[k];
    return 0;
  }
};

// One Levenberg-Marquardt fit from the start (phi_inf, alpha, tau), alpha free or held; standard errors
// from s^2 (J^T J)^-1 in the parameters themselves.
RelaxationFit least_squares(RelaxationModel m, const std::vector<double>& x, const std::vector<double>& y,
                            double phi_0, RelaxationParameters start, bool hold_alpha) {
  RelaxationFit f;
  f.model = m;
  f.points = x.size();
  f.phi_0 = phi_0;
  f.alpha_held = hold_alpha;
  const int k = hold_alpha ? 2 : 3;
  Eigen::VectorXd v(k);
  if (hold_alpha) v << start.phi_inf, std::log(start.tau);
  else v << start.phi_inf, start.alpha, std::log(start.tau);
  Residuals r{m, &x, &y, phi_0, k, start.alpha};
  Eigen::NumericalDiff<Residuals> numeric(r);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Residuals>, double> lm(numeric);
  lm.parameters.xtol = 1e-12;
  lm.parameters.ftol = 1e-14;
  lm.parameters.maxfev = 4000;
  const int info = lm.minimize(v);
  f.converged = info >= 1 && info <= 4;
  f.value = from_vector(v, start.alpha);
  // Residuals and the Jacobian in (phi_inf, [alpha,] tau) by central differences, at the optimum.
  const auto m_points = static_cast<Eigen::Index>(x.size());
  Eigen::VectorXd res(m_points);
  r(v, res);
  f.rss = res.squaredNorm();
  f.rms = std::sqrt(f.rss / static_cast<double>(x.size()));
  f.aic = static_cast<double>(x.size()) * std::log(std::max(f.rss, 1e-300) / static_cast<double>(x.size())) + 2.0 * k;
  const std::vector<int> free = hold_alpha ? std::vector<int>{0, 2} : std::vector<int>{0, 1, 2};
  Eigen::MatrixXd J(m_points, k);
  const double base[3] = {f.value.phi_inf, f.value.alpha, f.value.tau};
  for (int c = 0; c < k; ++c) {
    const int q = free[static_cast<std::size_t>(c)];
    const double h = 1e-6 * std::max(std::abs(base[q]), 1e-6);
    double plus[3] = {base[0], base[1], base[2]}, minus[3] = {base[0], base[1], base[2]};
    plus[q] += h;
    minus[q] -= h;
    for (Eigen::Index i = 0; i < m_points; ++i) {
      const double xi = x[static_cast<std::size_t>(i)];
      J(i, c) = (relaxation_curve(m, {plus[0], plus[1], plus[2]}, phi_0, xi) -
                 relaxation_curve(m, {minus[0], minus[1], minus[2]}, phi_0, xi)) / (2.0 * h);
    }
  }
  const double s2 = static_cast<int>(x.size()) > k ? f.rss / static_cast<double>(static_cast<int>(x.size()) - k) : 0.0;
  // Columns scaled to unit norm so that the rank test does not depend on the parameters' units.
  Eigen::VectorXd scale(k);
  for (int c = 0; c < k; ++c) scale[c] = std::max(J.col(c).norm(), 1e-300);
  const Eigen::MatrixXd Js = J * scale.cwiseInverse().asDiagonal();
  Eigen::FullPivLU<Eigen::MatrixXd> lu(Js.transpose() * Js);
  lu.setThreshold(1e-12);
  double se[3] = {0.0, 0.0, 0.0};  // a held alpha has none
  if (lu.isInvertible()) {
    const Eigen::MatrixXd cov = s2 * lu.inverse();
    for (int c = 0; c < k; ++c) se[free[static_cast<std::size_t>(c)]] = std::sqrt(std::max(0.0, cov(c, c))) / scale[c];
  } else {  // the data do not determine the parameters (e.g. no plateau yet)
    for (int c = 0; c < k; ++c) se[free[static_cast<std::size_t>(c)]] = std::numeric_limits<double>::infinity();
  }
  f.standard_error = {se[0], se[1], se[2]};
  f.evaluations = r.evaluations + numeric.evaluations;
  return f;
}

}  // namespace

RelaxationFit fit_relaxation(RelaxationModel m, const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 4) throw std::invalid_argument("a relaxation fit needs at least 4 (x, y) points");
  const double phi_0 = y.front();
  // Start: the plateau from the last quarter, tau where half the change is first reached.
  const std::size_t tail = std::max<std::size_t>(1, x.size() / 4);
  double plateau = 0.0;
  for (std::size_t k = x.size() - tail; k < x.size(); ++k) plateau += y[k] / static_cast<double>(tail);
  double tau0 = std::max(1e-3, 0.5 * (x.back() - x.front()) / 4.0);
  for (std::size_t k = 1; k < x.size(); ++k)
    if (std::abs(y[k] - phi_0) >= 0.5 * std::abs(plateau - phi_0)) {
      tau0 = std::max(1e-3, x[k]);
      break;
    }
  RelaxationFit f = least_squares(m, x, y, phi_0, {plateau, 0.9, tau0}, false);
  // The Mittag-Leffler relaxation law needs 0 < alpha <= 1 (physics.md 6B; beyond 1, E_alpha(-s) is not
  // monotone): a free fit that leaves that range is redone with alpha held at the bound.
  if (m == RelaxationModel::mittag_leffler && f.value.alpha > 1.0) {
    RelaxationParameters start = f.value;
    start.alpha = 1.0;
    const int evaluations = f.evaluations;
    f = least_squares(m, x, y, phi_0, start, true);
    f.evaluations += evaluations;
  }
  return f;
}

}  // namespace tpd::analysis
