// The conductance network and heat operator: H = 2 k a from a Hertz contact, the Jacobian against
// finite differences, the SPD solver against a dense solve, and the wall heat and energy.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "mechanics/verlet_stepper.hpp"
#include "test_support.hpp"
#include "thermal/conductance_network.hpp"
#include "numerics/spd_solver.hpp"
#include "thermal/shifted_laplacian.hpp"
#include "thermal_support.hpp"

namespace tpd::test {
namespace {

TEST(HeatNetwork, ConductanceIsTwiceConductivityTimesHertzContactRadius) {
  const mechanics::Material m = steel();
  mechanics::MechanicsSystem s = make_system(m, 0.5, 0.3, mechanics::ForceModel{3, true, false}, 2);
  s.walls.planes.push_back(plane("hot", {0, 0, -1e-3 + 2e-6}, {0, 0, 1}, 1));   // overlap 2 um with grain 0
  s.walls.planes.push_back(plane("cold", {0, 0, 5e-3}, {0, 0, -1}, 2));         // touches nothing
  const double r0 = 1e-3, r1 = 1.5e-3, overlap = 3e-6;
  s.particles.add({0, 0, 0}, r0, m.density, 0);
  s.particles.add({0, 0, r0 + r1 - overlap}, r1, m.density, 0);
  mechanics::advance(s, 0);  // builds the neighbour list
  const thermal::ConductanceNetwork net =
      thermal::build_network(mechanics::build_contact_graph(s), s.particles.material, {m.conductivity}, {{true, 0.0}, {true, 0.0}});
  ASSERT_EQ(net.edges.size(), 1u);
  const double r_star = r0 * r1 / (r0 + r1);
  EXPECT_NEAR(net.edges[0].conductance / (2 * m.conductivity * std::sqrt(r_star * overlap)), 1.0, 1e-9);
  // a = (3 F R* / (4 E*))^(1/3) from the elastic force is the same contact radius.
  const double e_star = s.laws(0, 0).e_star;
  const double force = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(overlap, 1.5);
  EXPECT_NEAR(std::cbrt(3 * force * r_star / (4 * e_star)), std::sqrt(r_star * overlap), 1e-12);
  ASSERT_EQ(net.wall_links.size(), 1u);  // a wall without conductivity: k_iw = 2 k_i
  EXPECT_NEAR(net.wall_links[0].conductance / (2 * 2 * m.conductivity * std::sqrt(r0 * 2e-6)), 1.0, 1e-6);
  const thermal::ConductanceNetwork insulated = thermal::build_network(mechanics::build_contact_graph(s), s.particles.material, {m.conductivity},
                                                                                 {{false, 0.0}, {true, 0.0}});
  EXPECT_TRUE(insulated.wall_links.empty());
}

TEST(HeatNetwork, JacobianMatchesFiniteDifferences) {
  const thermal::HeatOperator op = random_network(40, 3, 1);
  const Eigen::SparseMatrix<double> J = op.jacobian();
  Eigen::VectorXd T = Eigen::VectorXd::LinSpaced(40, 300, 400), f0(40), f1(40);
  op.rhs(T.data(), f0.data());
  for (int k = 0; k < 40; ++k) {
    Eigen::VectorXd Tp = T;
    const double h = 1e-3;
    Tp[k] += h;
    op.rhs(Tp.data(), f1.data());
    const Eigen::VectorXd column = (f1 - f0) / h;
    const Eigen::VectorXd exact = J.col(k);
    EXPECT_LT((column - exact).norm(), 1e-7 * (1.0 + exact.norm())) << "column " << k;
  }
  Eigen::VectorXd v = Eigen::VectorXd::Random(40), jv(40);
  op.apply_jacobian(v.data(), jv.data());
  EXPECT_LT((jv - J * v).norm(), 1e-12 * (J * v).norm());
}

TEST(HeatNetwork, SpdSolversMatchADenseSolve) {
  const thermal::HeatOperator op = random_network(200, 4, 2);
  const Eigen::VectorXd r = Eigen::VectorXd::Random(200);
  for (double gamma : {1e-3, 1.0, 1e3}) {
    thermal::ShiftedLaplacian a;
    a.assemble(op, gamma);
    const Eigen::MatrixXd dense = Eigen::MatrixXd(a.matrix());
    const Eigen::MatrixXd expected = Eigen::MatrixXd(op.capacity().asDiagonal()) + gamma * Eigen::MatrixXd(op.laplacian());
    EXPECT_LT((dense - expected).norm(), 1e-14 * expected.norm());
    const Eigen::VectorXd reference = dense.llt().solve(r);
    for (auto kind : {numerics::SpdSolverKind::ldlt, numerics::SpdSolverKind::cholmod, numerics::SpdSolverKind::pcg}) {
      auto solver = numerics::make_spd_solver(kind, 1e-12);
      solver->factorize(a.matrix(), false);
      Eigen::VectorXd x;
      solver->solve(r, x);
      EXPECT_LT((x - reference).norm(), 1e-8 * reference.norm()) << static_cast<int>(kind) << " gamma " << gamma;
    }
  }
}

TEST(HeatNetwork, WallHeatAndEnergy) {
  const thermal::HeatOperator op = chain(3, 2.0, 5.0, 400.0, 300.0);
  const Eigen::Vector3d T(350.0, 340.0, 330.0);
  double q[2];
  op.wall_heat(T.data(), q);
  EXPECT_DOUBLE_EQ(q[0], 2.0 * (400.0 - 350.0));
  EXPECT_DOUBLE_EQ(q[1], 2.0 * (300.0 - 330.0));
  EXPECT_DOUBLE_EQ(op.energy(T.data()), 5.0 * (350 + 340 + 330));
  Eigen::Vector3d f;
  op.rhs(T.data(), f.data());
  EXPECT_NEAR(5.0 * f.sum(), q[0] + q[1], 1e-12);  // sum C dT/dt = sum Q
  EXPECT_NEAR(op.stability_limit(), 5.0 / 4.0, 1e-15);
}

TEST(HeatNetwork, IsolatedGrainKeepsItsTemperature) {
  thermal::ConductanceNetwork net;
  net.nodes = 3;
  net.walls = 0;
  net.edges.push_back({0, 1, 1.0});
  const thermal::HeatOperator op(net, Eigen::Vector3d(1, 1, 1), {});
  const Eigen::Vector3d T(300, 310, 500);
  Eigen::Vector3d f;
  op.rhs(T.data(), f.data());
  EXPECT_EQ(f[2], 0.0);
}

// The operator follows a changing graph in place: new conductances on the same links refill L with the
// same bits a fresh assembly gives (Change::values, same pattern id, same arrays); a link that vanishes or
// appears rebuilds the pattern (Change::pattern), again as a fresh assembly would; a wall temperature that
// differs is reported, one that does not is not.
TEST(HeatNetwork, OperatorUpdatesInPlaceWhileThePatternHolds) {
  thermal::HeatOperator op = random_network(200, 2, 5);
  const std::uint64_t id = op.pattern_id();
  const double* values = op.laplacian().valuePtr();
  thermal::ConductanceNetwork next = op.network();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  for (auto& e : next.edges) e.conductance *= u(rng);
  for (auto& l : next.wall_links) l.conductance *= u(rng);
  EXPECT_EQ(op.set_network(next), thermal::Change::values);
  EXPECT_EQ(op.pattern_id(), id);
  EXPECT_EQ(op.laplacian().valuePtr(), values);  // no new arrays
  const thermal::HeatOperator fresh(next, op.capacity(), op.wall_temperatures());
  ASSERT_EQ(fresh.laplacian().nonZeros(), op.laplacian().nonZeros());
  for (Eigen::Index k = 0; k < op.laplacian().nonZeros(); ++k)
    ASSERT_EQ(op.laplacian().valuePtr()[k], fresh.laplacian().valuePtr()[k]) << k;
  Eigen::VectorXd T = Eigen::VectorXd::LinSpaced(200, 300.0, 400.0), a(200), b(200);
  op.rhs(T.data(), a.data());
  fresh.rhs(T.data(), b.data());
  EXPECT_EQ(a, b);

  // A contact that vanishes: a new pattern, the same bits as a fresh assembly.
  thermal::ConductanceNetwork fewer = next;
  fewer.edges.erase(fewer.edges.begin() + 17);
  EXPECT_EQ(op.set_network(fewer), thermal::Change::pattern);
  EXPECT_NE(op.pattern_id(), id);
  const thermal::HeatOperator fresh_fewer(fewer, op.capacity(), op.wall_temperatures());
  ASSERT_EQ(op.laplacian().nonZeros(), fresh_fewer.laplacian().nonZeros());
  op.rhs(T.data(), a.data());
  fresh_fewer.rhs(T.data(), b.data());
  EXPECT_EQ(a, b);
  // The pattern built straight from the ordered edges is the one the general (triplet) assembly of the
  // same edges in another order makes, with the same values to round-off.
  thermal::ConductanceNetwork shuffled = fewer;
  std::reverse(shuffled.edges.begin(), shuffled.edges.end());
  const thermal::HeatOperator general(shuffled, op.capacity(), op.wall_temperatures());
  const auto& L1 = fresh_fewer.laplacian();
  const auto& L2 = general.laplacian();
  ASSERT_EQ(L1.nonZeros(), L2.nonZeros());
  for (Eigen::Index c = 0; c <= L1.outerSize(); ++c) ASSERT_EQ(L1.outerIndexPtr()[c], L2.outerIndexPtr()[c]);
  for (Eigen::Index k = 0; k < L1.nonZeros(); ++k) {
    ASSERT_EQ(L1.innerIndexPtr()[k], L2.innerIndexPtr()[k]);
    ASSERT_NEAR(L1.valuePtr()[k], L2.valuePtr()[k], 1e-15 * std::abs(L2.valuePtr()[k]) + 1e-300);
  }

  next.edges.push_back({0, 199, 1e-3});
  EXPECT_EQ(op.set_network(next), thermal::Change::pattern);
  EXPECT_EQ(op.laplacian().nonZeros(), fresh.laplacian().nonZeros() + 2);

  EXPECT_EQ(op.set_wall_temperatures(op.wall_temperatures()), thermal::Change::none);
  EXPECT_EQ(op.set_wall_temperatures({500.0, 300.0}), thermal::Change::wall_temperatures);
  std::vector<double> q(2);
  op.wall_heat(T.data(), q.data());
  double expected = 0.0;
  for (const auto& l : next.wall_links)
    if (l.wall == 0) expected += l.conductance * (500.0 - T[l.i]);
  EXPECT_DOUBLE_EQ(q[0], expected);
}

}  // namespace
}  // namespace tpd::test
