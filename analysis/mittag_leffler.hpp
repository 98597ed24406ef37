// The two-parameter Mittag-Leffler function E_{alpha,beta}(z) = sum_k z^k / Gamma(alpha k + beta), by
// Garrappa's optimal parabolic contour method (SIAM J. Numer. Anal. 53, 1350, 2015): E is the inverse
// Laplace transform at t = 1 of s^(alpha - beta) / (s^alpha - z), integrated by the trapezoidal rule on
// a parabola s = mu (1 + i u)^2 whose mu, step h and node count N are chosen optimally between the
// singularities, plus the residues (1/alpha) s*^(1 - beta) exp(s*) of the poles left outside it.
#pragma once
#include <complex>

namespace tpd::analysis {

// alpha > 0, any real beta, any complex z; |E - E_exact| / (1 + |E|) about 1e-15.
std::complex<double> mittag_leffler(double alpha, double beta, std::complex<double> z);
double mittag_leffler(double alpha, double beta, double z);  // the real part for real z
inline double mittag_leffler(double alpha, double z) { return mittag_leffler(alpha, 1.0, z); }

// The power series, summed in long double until the terms fall below 1e-30 of the sum: the reference
// for |z| up to about 10, where it still converges in floating point.
double mittag_leffler_series(double alpha, double beta, double z);

}  // namespace tpd::analysis
