// Fits of a packing's compaction under thermal cycling (the paper's Eq. 8 and physics.md 6B):
//   Mittag-Leffler:          phi(n) = phi_inf - (phi_inf - phi_0) E_alpha(-(n / tau)^alpha)
//   stretched exponential:   phi(n) = phi_inf - (phi_inf - phi_0) exp(-(n / tau)^alpha)
// phi_0 is the value at n = 0 (the first point); phi_inf, alpha, tau by nonlinear least squares
// (Levenberg-Marquardt, Eigen), standard errors from s^2 (J^T J)^-1 with s^2 = RSS / (m - 3), infinite
// when J^T J is singular (the data do not determine all three, e.g. no plateau yet). The Mittag-Leffler
// law holds alpha in (0, 1]: a fit that would leave it is redone with alpha = 1 (standard error 0).
#pragma once
#include <string>
#include <vector>

namespace tpd::analysis {

enum class RelaxationModel { mittag_leffler, stretched_exponential };
const char* model_name(RelaxationModel m);  // "mittag-leffler" | "stretched-exponential"

struct RelaxationParameters {
  double phi_inf = 0.0;  // [-] the plateau
  double alpha = 1.0;    // [-] order (ML) or stretching exponent
  double tau = 1.0;      // [units of x] e.g. cycles
};

double relaxation_curve(RelaxationModel m, const RelaxationParameters& p, double phi_0, double x);

struct RelaxationFit {
  RelaxationModel model = RelaxationModel::mittag_leffler;
  RelaxationParameters value, standard_error;
  double phi_0 = 0.0;
  double rss = 0.0;          // residual sum of squares
  double rms = 0.0;          // sqrt(RSS / m)
  double aic = 0.0;          // m ln(RSS / m) + 2 k, k = 3 (2 with alpha held)
  std::size_t points = 0;
  int evaluations = 0;
  bool converged = false;
  bool alpha_held = false;   // Mittag-Leffler only: the free fit gave alpha > 1, refitted with alpha = 1
};

// x: e.g. the cycle number n (x[0] = 0 gives phi_0 = y[0]; otherwise phi_0 = y[0] too, the earliest point).
// Needs at least 4 points. Starting values: phi_inf from the last points, alpha 0.9, tau from where
// half the change is reached.
RelaxationFit fit_relaxation(RelaxationModel m, const std::vector<double>& x, const std::vector<double>& y);

}  // namespace tpd::analysis
