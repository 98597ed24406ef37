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

RelaxationParameters from_vector(const Eigen::VectorXd& v) { return {v[0], std::abs(v[1]), std::exp(v[2])}; }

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
  mutable int evaluations = 0;
  int inputs() const { return 3; }
  int values() const { return static_cast<int>(x->size()); }
  int operator()(const Eigen::VectorXd& v, Eigen::VectorXd& r) const {
    ++evaluations;
    const RelaxationParameters p = from_vector(v);
    for (std::size_t k = 0; k < x->size(); ++k)
      r[static_cast<Eigen::Index>(k)] = relaxation_curve(model, p, phi_0, (*x)[k]) - (*y)[k];
    return 0;
  }
};

}  // namespace

RelaxationFit fit_relaxation(RelaxationModel m, const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 4) throw std::invalid_argument("a relaxation fit needs at least 4 (x, y) points");
  RelaxationFit f;
  f.model = m;
  f.points = x.size();
  f.phi_0 = y.front();
  // Start: the plateau from the last quarter, tau where half the change is first reached.
  const std::size_t tail = std::max<std::size_t>(1, x.size() / 4);
  double plateau = 0.0;
  for (std::size_t k = x.size() - tail; k < x.size(); ++k) plateau += y[k] / static_cast<double>(tail);
  double tau0 = std::max(1e-3, 0.5 * (x.back() - x.front()) / 4.0);
  for (std::size_t k = 1; k < x.size(); ++k)
    if (std::abs(y[k] - f.phi_0) >= 0.5 * std::abs(plateau - f.phi_0)) {
      tau0 = std::max(1e-3, x[k]);
      break;
    }
  Eigen::VectorXd v(3);
  v << plateau, 0.9, std::log(tau0);
  Residuals r{m, &x, &y, f.phi_0};
  Eigen::NumericalDiff<Residuals> numeric(r);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Residuals>, double> lm(numeric);
  lm.parameters.xtol = 1e-12;
  lm.parameters.ftol = 1e-14;
  lm.parameters.maxfev = 4000;
  const int info = lm.minimize(v);
  f.converged = info >= 1 && info <= 4;
  f.value = from_vector(v);
  // Residuals and the Jacobian in (phi_inf, alpha, tau) by central differences, at the optimum.
  const auto m_points = static_cast<Eigen::Index>(x.size());
  Eigen::VectorXd res(m_points);
  r(v, res);
  f.rss = res.squaredNorm();
  f.rms = std::sqrt(f.rss / static_cast<double>(x.size()));
  f.aic = static_cast<double>(x.size()) * std::log(std::max(f.rss, 1e-300) / static_cast<double>(x.size())) + 6.0;
  Eigen::MatrixXd J(m_points, 3);
  const double base[3] = {f.value.phi_inf, f.value.alpha, f.value.tau};
  for (int c = 0; c < 3; ++c) {
    const double h = 1e-6 * std::max(std::abs(base[c]), 1e-6);
    double plus[3] = {base[0], base[1], base[2]}, minus[3] = {base[0], base[1], base[2]};
    plus[c] += h;
    minus[c] -= h;
    for (Eigen::Index k = 0; k < m_points; ++k) {
      const double xk = x[static_cast<std::size_t>(k)];
      J(k, c) = (relaxation_curve(m, {plus[0], plus[1], plus[2]}, f.phi_0, xk) -
                 relaxation_curve(m, {minus[0], minus[1], minus[2]}, f.phi_0, xk)) / (2.0 * h);
    }
  }
  const double s2 = x.size() > 3 ? f.rss / static_cast<double>(x.size() - 3) : 0.0;
  // Columns scaled to unit norm so that the rank test does not depend on the parameters' units.
  Eigen::Vector3d scale;
  for (int c = 0; c < 3; ++c) scale[c] = std::max(J.col(c).norm(), 1e-300);
  const Eigen::MatrixXd Js = J * scale.cwiseInverse().asDiagonal();
  Eigen::FullPivLU<Eigen::MatrixXd> lu(Js.transpose() * Js);
  lu.setThreshold(1e-12);
  if (lu.isInvertible()) {
    const Eigen::MatrixXd cov = s2 * lu.inverse();
    f.standard_error = {std::sqrt(std::max(0.0, cov(0, 0))) / scale[0], std::sqrt(std::max(0.0, cov(1, 1))) / scale[1],
                        std::sqrt(std::max(0.0, cov(2, 2))) / scale[2]};
  } else {  // the data do not determine the three parameters (e.g. no plateau yet)
    const double inf = std::numeric_limits<double>::infinity();
    f.standard_error = {inf, inf, inf};
  }
  f.evaluations = r.evaluations + numeric.evaluations;
  return f;
}

}  // namespace tpd::analysis
