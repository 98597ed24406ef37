// E_{alpha,beta}(z) by Garrappa's optimal parabolic contour against known values: physics.md's
// reference values (relative error <= 1e-12), E_1(z) = exp(z), E_{1/2}(-x) = exp(x^2) erfc(x),
// E_{1,2}(z) = (exp(z) - 1) / z, E_{2}(-x^2) = cos(x), and the power series where it converges in long
// double: its largest term is about exp(|z|^(1/alpha)), so |z| <= min(5, 10^alpha).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "analysis/mittag_leffler.hpp"

namespace tpd::test {
namespace {

using analysis::mittag_leffler;

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(MittagLeffler, ReferenceValuesOfPhysicsMd) {
  EXPECT_LT(rel(mittag_leffler(0.85, -45.0), 3.693082757843946e-3), 1e-12);
  EXPECT_LT(rel(mittag_leffler(0.95, -1.0), 0.37157362003067881), 1e-12);
  EXPECT_LT(rel(mittag_leffler(0.95, -10.0), 0.0065071353122560632), 1e-12);
  EXPECT_LT(rel(mittag_leffler(0.9, -5.0), 0.034431324804098418), 1e-12);
}

TEST(MittagLeffler, OrderOneIsTheExponential) {
  for (double z = -8.0; z <= 5.0; z += 0.25) EXPECT_LT(rel(mittag_leffler(1.0, z), std::exp(z)), 1e-12) << z;
  // Past that the result is exact to |E - exp(z)| / (1 + |E|) ~ 1e-15, not relative to a tiny exp(z).
  for (double z = -60.0; z < -8.0; z += 2.0) EXPECT_LT(std::abs(mittag_leffler(1.0, z) - std::exp(z)), 1e-14) << z;
}

TEST(MittagLeffler, OrderOneHalfIsTheScaledComplementaryErrorFunction) {
  for (double x = 0.05; x <= 8.0; x += 0.25)
    EXPECT_LT(rel(mittag_leffler(0.5, -x), std::exp(x * x) * std::erfc(x)), 1e-12) << x;
}

TEST(MittagLeffler, TwoParameterClosedForms) {
  for (double z = -6.0; z <= 4.0; z += 0.5) {
    if (z == 0.0) continue;
    EXPECT_LT(rel(mittag_leffler(1.0, 2.0, z), std::expm1(z) / z), 1e-12) << z;
  }
  // alpha = 2 (poles on both sides of the origin): E_2(-x^2) = cos(x), E_2(x^2) = cosh(x).
  for (double x = 0.1; x <= 3.0; x += 0.3) {
    EXPECT_LT(std::abs(mittag_leffler(2.0, 1.0, -x * x) - std::cos(x)), 1e-12) << x;
    EXPECT_LT(rel(mittag_leffler(2.0, 1.0, x * x), std::cosh(x)), 1e-12) << x;
  }
  EXPECT_DOUBLE_EQ(mittag_leffler(0.7, 1.3, 0.0), 1.0 / std::tgamma(1.3));
}

TEST(MittagLeffler, AgreesWithThePowerSeriesWhereItConverges) {
  for (double alpha : {0.3, 0.5, 0.75, 0.9, 0.95, 0.98, 1.0})
    for (double beta : {1.0, 0.5, 1.7})
      for (double z = -5.0; z <= 2.0; z += 0.25) {
        if (std::abs(z) > std::pow(10.0, alpha)) continue;
        const double series = analysis::mittag_leffler_series(alpha, beta, z);
        EXPECT_LT(std::abs(mittag_leffler(alpha, beta, z) - series) / std::max(1e-3, std::abs(series)), 1e-12)
            << "alpha " << alpha << " beta " << beta << " z " << z;
      }
}

TEST(MittagLeffler, ComplexArgumentMatchesTheSeries) {
  // E_{0.8}(z) off the real axis, |z| = 2, against the series in complex long double.
  for (double arg = 0.0; arg < 6.2; arg += 0.7) {
    const std::complex<double> z = std::polar(2.0, arg);
    std::complex<long double> sum = 0.0L, power = 1.0L;
    for (int k = 0; k < 200; ++k) {
      sum += power / std::tgamma(0.8L * k + 1.0L);
      power *= std::complex<long double>(z);
    }
    const std::complex<double> e = mittag_leffler(0.8, 1.0, z);
    EXPECT_LT(std::abs(e - std::complex<double>(sum)) / std::abs(std::complex<double>(sum)), 1e-12) << arg;
  }
}

}  // namespace
}  // namespace tpd::test
