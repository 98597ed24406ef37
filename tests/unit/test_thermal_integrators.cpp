// Every thermal integrator on problems with known answers: two grains relax at the rate
// H (1/C1 + 1/C2); a chain between isothermal walls follows its eigenmode solution to the linear
// steady profile; the energy balance sum C dT = int sum Q dt; the maximum principle; all integrators
// agree; explicit Euler converges with order 1; CVODE and dopri5 meet their tolerances.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "thermal/explicit_integrators.hpp"
#include "thermal/rosenbrock4_integrator.hpp"
#include "thermal/thermal_integrator.hpp"
#include "thermal_support.hpp"

namespace tpd::test {
namespace {

using thermal::IntegratorKind;
using thermal::IntegratorSpec;
using thermal::LinearSolverKind;

struct Variant {
  IntegratorKind kind;
  LinearSolverKind solver;
};
const std::vector<Variant> all_variants = {
    {IntegratorKind::cvode, LinearSolverKind::ldlt},   {IntegratorKind::cvode, LinearSolverKind::cholmod},
    {IntegratorKind::cvode, LinearSolverKind::pcg},    {IntegratorKind::cvode, LinearSolverKind::klu},
    {IntegratorKind::cvode, LinearSolverKind::spgmr},  {IntegratorKind::dopri5, LinearSolverKind::automatic},
    {IntegratorKind::rosenbrock4, LinearSolverKind::automatic}, {IntegratorKind::explicit_euler, LinearSolverKind::automatic}};

std::string label(const Variant& v) { return thermal::name_of(v.kind) + "/" + thermal::name_of(v.solver); }

IntegratorSpec tight(const Variant& v) {
  IntegratorSpec s;
  s.kind = v.kind;
  s.linear_solver = v.solver;
  s.rtol = 1e-10;
  s.atol = 1e-10;
  s.euler_fraction = 0.01;
  s.pcg_tolerance = 1e-13;
  return s;
}

// Exact solution of C dT/dt = b - L T: with M = C^-1/2 L C^-1/2 = V diag(lambda) V^T,
// T(t) = T_inf + C^-1/2 V exp(-lambda t) V^T C^1/2 (T0 - T_inf), T_inf = L^-1 b.
Eigen::VectorXd exact(const thermal::HeatOperator& op, const Eigen::VectorXd& T0, double t) {
  const Eigen::MatrixXd L(op.laplacian());
  const Eigen::VectorXd s = op.capacity().cwiseSqrt();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(T0.size());
  for (const auto& w : op.network().wall_links) b[w.i] += w.conductance * op.wall_temperatures()[w.wall];
  const Eigen::VectorXd t_inf = L.ldlt().solve(b);
  const Eigen::MatrixXd M = s.cwiseInverse().asDiagonal() * L * s.cwiseInverse().asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
  const Eigen::VectorXd modes = eig.eigenvectors().transpose() * s.cwiseProduct(T0 - t_inf);
  const Eigen::VectorXd decayed = (-eig.eigenvalues().array() * t).exp().matrix().cwiseProduct(modes);
  return t_inf + s.cwiseInverse().cwiseProduct(eig.eigenvectors() * decayed);
}

TEST(ThermalIntegrators, TwoGrainsRelaxExponentially) {
  thermal::ConductanceNetwork net;
  net.nodes = 2;
  net.edges.push_back({0, 1, 0.02});
  const double c1 = 0.05, c2 = 0.2;
  const thermal::HeatOperator op(net, Eigen::Vector2d(c1, c2), {});
  const double rate = 0.02 * (1 / c1 + 1 / c2);
  for (const Variant& v : all_variants) {
    IntegratorSpec spec = tight(v);
    spec.euler_fraction = 1e-6;  // Euler's relative error here is about (rate t)(rate h)/2
    auto integrator = thermal::make_integrator(spec);
    Eigen::VectorXd T(2);
    T << 400.0, 300.0;
    std::vector<double> w;
    const double t = 1.0 / rate;  // one time constant, where the difference is still large
    integrator->advance(op, 0.0, t, T, w);
    const double mean = (c1 * 400 + c2 * 300) / (c1 + c2);
    const double diff = 100.0 * std::exp(-rate * t);
    EXPECT_NEAR((T[0] - T[1]) / diff, 1.0, 1e-6) << label(v);
    EXPECT_NEAR((c1 * T[0] + c2 * T[1]) / (c1 + c2), mean, 1e-9 * mean) << label(v);
  }
}

TEST(ThermalIntegrators, ChainReachesTheLinearSteadyProfile) {
  const std::size_t n = 9;
  const thermal::HeatOperator op = chain(n, 0.01, 0.05, 400.0, 300.0);
  for (const Variant& v : all_variants) {
    auto integrator = thermal::make_integrator(tight(v));
    Eigen::VectorXd T = Eigen::VectorXd::Constant(n, 300.0);
    std::vector<double> w(2, 0.0);
    integrator->advance(op, 0.0, 2000.0, T, w);  // many time constants
    for (std::size_t i = 0; i < n; ++i)
      EXPECT_NEAR(T[static_cast<Eigen::Index>(i)], 400.0 - 100.0 * (i + 1.0) / (n + 1.0), 1e-6) << label(v) << " i " << i;
  }
}

TEST(ThermalIntegrators, ChainTransientMatchesEigenmodes) {
  const thermal::HeatOperator op = chain(12, 0.01, 0.05, 400.0, 300.0);
  const Eigen::VectorXd T0 = Eigen::VectorXd::Constant(12, 300.0);
  for (const Variant& v : all_variants) {
    IntegratorSpec spec = tight(v);
    spec.euler_fraction = 1e-4;
    auto integrator = thermal::make_integrator(spec);
    Eigen::VectorXd T = T0;
    std::vector<double> w(2, 0.0);
    double t = 0.0;
    for (double t_next : {1.0, 5.0, 20.0, 60.0}) {
      integrator->advance(op, t, t_next, T, w);
      t = t_next;
      const double tol = v.kind == IntegratorKind::explicit_euler ? 1e-3 : 1e-6;  // [K]
      EXPECT_LT((T - exact(op, T0, t)).cwiseAbs().maxCoeff(), tol) << label(v) << " t = " << t;
    }
  }
}

TEST(ThermalIntegrators, EnergyBalanceHoldsToTightTolerance) {
  const thermal::HeatOperator op = random_network(300, 3, 5);
  for (const Variant& v : all_variants) {
    auto integrator = thermal::make_integrator(tight(v));
    Eigen::VectorXd T = Eigen::VectorXd::Constant(300, 300.0);
    const double e0 = op.energy(T.data());
    std::vector<double> w(2, 0.0);
    double t = 0.0;
    for (double t_next : {0.5, 2.0, 10.0}) {
      integrator->advance(op, t, t_next, T, w);
      t = t_next;
    }
    const double gained = op.energy(T.data()) - e0;
    ASSERT_GT(std::abs(w[0]), 0.0);
    EXPECT_LT(std::abs(gained - (w[0] + w[1])), 1e-8 * std::abs(w[0])) << label(v);
  }
}

TEST(ThermalIntegrators, MaximumPrinciple) {
  const thermal::HeatOperator op = random_network(150, 4, 6, 400.0, 300.0);
  for (const Variant& v : all_variants) {
    IntegratorSpec spec = tight(v);
    spec.rtol = 1e-4;  // loose tolerances too must not overshoot
    spec.atol = 1e-4;
    spec.euler_fraction = 0.9;
    auto integrator = thermal::make_integrator(spec);
    Eigen::VectorXd T = Eigen::VectorXd::Constant(150, 300.0);
    std::vector<double> w(2, 0.0);
    double t = 0.0;
    for (int k = 1; k <= 20; ++k) {
      const double t_next = 0.01 * std::pow(1.6, k);
      integrator->advance(op, t, t_next, T, w);
      t = t_next;
      // Euler below its limit is a convex combination each step: exact. The adaptive methods may
      // overshoot by no more than their tolerance.
      const double slack = v.kind == IntegratorKind::explicit_euler ? 1e-9 : spec.atol + spec.rtol * 400.0;
      EXPECT_GE(T.minCoeff(), 300.0 - slack) << label(v) << " t " << t;
      EXPECT_LE(T.maxCoeff(), 400.0 + slack) << label(v) << " t " << t;
    }
  }
}

TEST(ThermalIntegrators, AllAgreeOnAStiffNetwork) {
  const thermal::HeatOperator op = random_network(200, 5, 7);  // capacities over 5 decades
  ASSERT_GT(op.stiffness_ratio(), 1e4);
  Eigen::VectorXd reference = Eigen::VectorXd::Constant(200, 300.0);
  std::vector<double> w(2, 0.0);
  thermal::make_integrator(tight({IntegratorKind::cvode, LinearSolverKind::ldlt}))->advance(op, 0, 5.0, reference, w);
  for (const Variant& v : all_variants) {
    Eigen::VectorXd T = Eigen::VectorXd::Constant(200, 300.0);
    std::vector<double> wv(2, 0.0);
    IntegratorSpec spec = tight(v);
    spec.euler_fraction = 0.5;
    const auto start = std::chrono::steady_clock::now();
    thermal::make_integrator(spec)->advance(op, 0, 5.0, T, wv);
    std::printf("%-20s %8.3f s\n", label(v).c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    EXPECT_LT((T - reference).cwiseAbs().maxCoeff(), 1e-3) << label(v);
  }
}

TEST(ThermalIntegrators, ExplicitEulerIsFirstOrder) {
  const thermal::HeatOperator op = chain(12, 0.01, 0.05, 400.0, 300.0);
  const Eigen::VectorXd T0 = Eigen::VectorXd::Constant(12, 300.0);
  const Eigen::VectorXd ref = exact(op, T0, 20.0);
  std::vector<double> errors;
  for (double fraction : {0.4, 0.2, 0.1, 0.05}) {
    IntegratorSpec spec;
    spec.kind = IntegratorKind::explicit_euler;
    spec.euler_fraction = fraction;
    Eigen::VectorXd T = T0;
    std::vector<double> w(2, 0.0);
    thermal::make_integrator(spec)->advance(op, 0.0, 20.0, T, w);
    errors.push_back((T - ref).cwiseAbs().maxCoeff());
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    EXPECT_NEAR(order, 1.0, 0.1) << "halving " << k;
  }
}

TEST(ThermalIntegrators, AdaptiveMethodsMeetTheirTolerances) {
  const thermal::HeatOperator op = chain(12, 0.01, 0.05, 400.0, 300.0);
  const Eigen::VectorXd T0 = Eigen::VectorXd::Constant(12, 300.0);
  const Eigen::VectorXd ref = exact(op, T0, 30.0);
  for (Variant v : {Variant{IntegratorKind::cvode, LinearSolverKind::ldlt}, Variant{IntegratorKind::dopri5, LinearSolverKind::automatic}}) {
    double previous = 1e300;
    for (double rtol : {1e-4, 1e-6, 1e-8}) {
      IntegratorSpec spec;
      spec.kind = v.kind;
      spec.linear_solver = v.solver;
      spec.rtol = rtol;
      spec.atol = rtol;  // [K]; temperatures are ~ 300 K, so the scale is rtol * 300
      Eigen::VectorXd T = T0;
      std::vector<double> w(2, 0.0);
      thermal::make_integrator(spec)->advance(op, 0.0, 30.0, T, w);
      const double error = (T - ref).cwiseAbs().maxCoeff();
      // Global error of a well-posed diffusive problem: within a small multiple of rtol * |T|.
      EXPECT_LT(error, 10.0 * rtol * 400.0) << label(v) << " rtol " << rtol;
      EXPECT_LT(error, previous) << label(v) << " rtol " << rtol;
      previous = error;
    }
  }
}

TEST(ThermalIntegrators, CvodeReportsStatisticsAndRestarts) {
  const thermal::HeatOperator op = random_network(100, 3, 8);
  auto cvode = thermal::make_integrator(tight({IntegratorKind::cvode, LinearSolverKind::ldlt}));
  Eigen::VectorXd T = Eigen::VectorXd::Constant(100, 300.0);
  std::vector<double> w(2, 0.0);
  cvode->advance(op, 0, 1, T, w);
  cvode->advance(op, 1, 2, T, w);  // carries on: no restart
  EXPECT_EQ(cvode->stats().restarts, 0);
  cvode->changed(thermal::Change::state);
  cvode->advance(op, 2, 3, T, w);
  const thermal::IntegratorStats s = cvode->stats();
  EXPECT_EQ(s.restarts, 1);
  EXPECT_GT(s.steps, 10);
  EXPECT_GT(s.rhs_evaluations, s.steps);
  EXPECT_GT(s.linear_setups, 0);
  EXPECT_EQ(cvode->describe(), "cvode/ldlt");
}

TEST(ThermalIntegrators, Rosenbrock4RefusesLargeNetworks) {
  const thermal::HeatOperator op = random_network(thermal::rosenbrock4_max_nodes + 1, 1, 9);
  IntegratorSpec spec;
  spec.kind = IntegratorKind::rosenbrock4;
  Eigen::VectorXd T = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(op.size()), 300.0);
  std::vector<double> w(2, 0.0);
  EXPECT_THROW(thermal::make_integrator(spec)->advance(op, 0, 1, T, w), std::runtime_error);
}

}  // namespace
}  // namespace tpd::test
