// Garrappa's optimal parabolic contour (OPC) method for E_{alpha,beta}(z); see mittag_leffler.hpp.
// The singularities of F(s) = s^(alpha - beta) / (s^alpha - z) are the origin (a branch point) and the
// poles s_k = |z|^(1/alpha) exp(i (arg z + 2 pi k) / alpha) on the principal sheet. A parabola through
// the region between two consecutive singularities (ordered by phi(s) = (Re s + |s|) / 2, the parabola
// family's parameter) gives a trapezoidal error balance between discretisation and truncation; the
// region needing the fewest nodes wins, and the poles outside the parabola add their residues.
#include "analysis/mittag_leffler.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace tpd::analysis {
namespace {

using cd = std::complex<double>;
constexpr double pi = std::numbers::pi;
constexpr double infinity = std::numeric_limits<double>::infinity();
const double log_machine_eps = std::log(DBL_EPSILON);

struct Contour {
  double mu = 0.0, h = 0.0, nodes = infinity;  // nodes: N, the rule uses 2 N + 1 points
};

// Between singularities with phi_j < phi_j1 of strengths p (left) and q (right).
Contour bounded_region(double phi_j, double phi_j1, double p, double q, double log_tol) {
  constexpr double fac = 1.01;
  const double f_max = std::exp(log_tol - log_machine_eps);  // tolerance over round-off unit
  const double sq_j = std::sqrt(phi_j);
  const double threshold = 2.0 * std::sqrt(log_tol - log_machine_eps);
  const double sq_j1 = std::min(std::sqrt(phi_j1), threshold - sq_j);
  double sqb_j = sq_j, sqb_j1 = sq_j1, f_bar = 1.0;
  const bool p_zero = p < 1e-14, q_zero = q < 1e-14;
  if (p_zero && !q_zero) {
    const double f_min = sq_j > 0.0 ? fac * std::pow(sq_j / (sq_j1 - sq_j), q) : fac;
    if (f_min >= f_max) return {};
    f_bar = f_min + f_min / f_max * (f_max - f_min);
    const double fq = std::pow(f_bar, -1.0 / q);
    sqb_j1 = (2.0 * sq_j1 - fq * sq_j) / (2.0 + fq);
  } else if (!p_zero && q_zero) {
    const double f_min = fac * std::pow(sq_j1 / (sq_j1 - sq_j), p);
    if (f_min >= f_max) return {};
    f_bar = f_min + f_min / f_max * (f_max - f_min);
    const double fp = std::pow(f_bar, -1.0 / p);
    sqb_j = (2.0 * sq_j + fp * sq_j1) / (2.0 - fp);
  } else if (!p_zero && !q_zero) {
    double f_min = fac * std::pow((sq_j + sq_j1) / (sq_j1 - sq_j), std::max(p, q));
    if (f_min >= f_max) return {};
    f_min = std::max(f_min, 1.5);
    f_bar = f_min + f_min / f_max * (f_max - f_min);
    const double fp = std::pow(f_bar, -1.0 / p), fq = std::pow(f_bar, -1.0 / q);
    const double w = -phi_j1 / log_tol;
    const double den = 2.0 + w - (1.0 + w) * fp + fq;
    sqb_j = ((2.0 + w + fq) * sq_j + fp * sq_j1) / den;
    sqb_j1 = (-(1.0 + w) * fq * sq_j + (2.0 + w - (1.0 + w) * fp) * sq_j1) / den;
  }
  const double log_eps = log_tol - std::log(f_bar);
  const double w = -sqb_j1 * sqb_j1 / log_eps;
  Contour c;
  c.mu = std::pow(((1.0 + w) * sqb_j + sqb_j1) / (2.0 + w), 2);
  c.h = -2.0 * pi / log_eps * (sqb_j1 - sqb_j) / ((1.0 + w) * sqb_j + sqb_j1);
  c.nodes = std::ceil(std::sqrt(1.0 - log_eps / c.mu) / c.h);
  return c;
}

// Right of the last singularity, phi_j, of strength p.
Contour unbounded_region(double phi_j, double p, double log_tol) {
  const double sq_j = std::sqrt(phi_j);
  double phib = phi_j > 0.0 ? 1.01 * phi_j : 0.01;
  double sqb = std::sqrt(phib);
  constexpr double f_min = 1.0, f_max = 10.0, f_target = 5.0;
  Contour c;
  double A = 0.0, sq_mu = 0.0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double log_ratio = log_tol / phib;
    c.nodes = std::ceil(phib / pi * (1.0 - 1.5 * log_ratio + std::sqrt(1.0 - 2.0 * log_ratio)));
    A = pi * c.nodes / phib;
    sq_mu = sqb * std::abs(4.0 - A) / std::abs(7.0 - std::sqrt(1.0 + 12.0 * A));
    const double f_bar = std::pow((sqb - sq_j) / sq_mu, -p);
    if (p < 1e-14 || (f_min < f_bar && f_bar < f_max)) break;
    sqb = std::pow(f_target, -1.0 / p) * sq_mu + sq_j;
    phib = sqb * sqb;
  }
  c.mu = sq_mu * sq_mu;
  c.h = (-3.0 * A - 2.0 + 2.0 * std::sqrt(1.0 + 12.0 * A)) / (4.0 - A) / c.nodes;
  // Keep the round-off of exp(s) on the parabola below the tolerance.
  const double threshold = log_tol - log_machine_eps;
  if (c.mu > threshold) {
    const double Q = std::abs(p) < 1e-14 ? 0.0 : std::pow(f_target, -1.0 / p) * std::sqrt(c.mu);
    phib = std::pow(Q + sq_j, 2);
    if (phib >= threshold) return {};
    const double w = std::sqrt(log_machine_eps / (log_machine_eps - log_tol));
    const double u = std::sqrt(-phib / log_machine_eps);
    c.mu = threshold;
    c.nodes = std::ceil(w * log_tol / 2.0 / pi / (u * w - 1.0));
    c.h = std::sqrt(log_machine_eps / (log_machine_eps - log_tol)) / c.nodes;
  }
  return c;
}

}  // namespace

cd mittag_leffler(double alpha, double beta, cd z) {
  if (std::abs(z) < 1e-15) return 1.0 / std::tgamma(beta);
  // The poles on the principal sheet, by phi, without those on phi = 0 (inside every parabola).
  const double theta = std::arg(z);
  const double k_min = std::ceil(-alpha / 2.0 - theta / (2.0 * pi));
  const double k_max = std::floor(alpha / 2.0 - theta / (2.0 * pi));
  std::vector<std::pair<double, cd>> poles;  // (phi, s)
  for (double k = k_min; k <= k_max; k += 1.0) {
    const cd s = std::pow(std::abs(z), 1.0 / alpha) * std::exp(cd(0.0, (theta + 2.0 * k * pi) / alpha));
    const double phi = 0.5 * (s.real() + std::abs(s));
    if (phi > 1e-15) poles.emplace_back(phi, s);
  }
  std::sort(poles.begin(), poles.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  // Singularities: the origin, then the poles; phi_{J+1} = infinity closes the last region.
  std::vector<double> phi = {0.0};
  std::vector<cd> s_star = {0.0};
  for (const auto& [ph, s] : poles) phi.push_back(ph), s_star.push_back(s);
  const std::size_t J1 = phi.size();
  std::vector<double> p(J1, 1.0), q(J1, 1.0);
  p[0] = std::max(0.0, -2.0 * (alpha - beta + 1.0));
  q[J1 - 1] = infinity;
  phi.push_back(infinity);

  double log_tol = std::log(1e-15);
  Contour best;
  std::size_t region = 0;
  for (int relax = 0; relax < 10; ++relax) {
    best = {};
    for (std::size_t j = 0; j < J1; ++j) {
      if (!(phi[j] < (log_tol - log_machine_eps) && phi[j] < phi[j + 1])) continue;
      const Contour c = j + 1 < J1 ? bounded_region(phi[j], phi[j + 1], p[j], q[j], log_tol)
                                   : unbounded_region(phi[j], p[j], log_tol);
      if (c.nodes < best.nodes) best = c, region = j;
    }
    if (best.nodes <= 200) break;
    log_tol += std::log(10.0);  // too many nodes: ask for one digit less
  }
  // Trapezoidal rule on s(u) = mu (1 + i u)^2, ds = 2 mu (i - u) du.
  const long N = static_cast<long>(best.nodes);
  cd integral = 0.0;
  for (long k = -N; k <= N; ++k) {
    const double u = best.h * static_cast<double>(k);
    const cd s = best.mu * std::pow(cd(1.0, u), 2);
    const cd ds = cd(-2.0 * best.mu * u, 2.0 * best.mu);
    integral += std::exp(s) * std::pow(s, alpha - beta) / (std::pow(s, alpha) - z) * ds;
  }
  integral *= best.h / cd(0.0, 2.0 * pi);
  // The poles right of the chosen region lie outside the parabola.
  cd residues = 0.0;
  for (std::size_t j = region + 1; j < J1; ++j)
    residues += std::pow(s_star[j], 1.0 - beta) * std::exp(s_star[j]) / alpha;
  return integral + residues;
}

double mittag_leffler(double alpha, double beta, double z) { return mittag_leffler(alpha, beta, cd(z, 0.0)).real(); }

double mittag_leffler_series(double alpha, double beta, double z) {
  long double sum = 0.0L, power = 1.0L;
  for (int k = 0; k < 2000; ++k) {
    const long double term = power / std::tgamma(static_cast<long double>(alpha) * k + beta);
    sum += term;
    if (k > 10 && std::abs(term) < 1e-30L * std::max(1e-300L, std::abs(sum))) break;
    power *= z;
  }
  return static_cast<double>(sum);
}

}  // namespace tpd::analysis
