// CVODE on MPI ranks (thermal/cvode_ranks_integrator.hpp), run by ctest on 1, 2 and 3 ranks (mpirun): on
// a stiff network over 3 decades of capacity with two isothermal walls it gives the serial CVODE/LDLT
// temperatures to 1e-6 K and wall heats to 1e-8 relative (both at rtol 1e-10); the energy balance
// sum C dT = sum_w W_w holds to 1e-8; after the pattern changes (a contact between the first and the last
// grain appears: a new ghost on every block boundary) it rebuilds its halo and still agrees. hypre on the
// ranks' row blocks solves C + gamma L as LDLT does, also after new values on the same pattern. Skipped
// without TPD_MPI.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "numerics/hypre_solver.hpp"
#include "numerics/mpi_session.hpp"
#include "numerics/spd_solver.hpp"
#include "thermal/cvode_ranks_integrator.hpp"
#include "thermal/thermal_integrator.hpp"
#include "thermal_support.hpp"

#ifdef TPD_HAVE_MPI
#include <mpi.h>
#endif

namespace tpd::test {
namespace {

thermal::IntegratorSpec tight(thermal::LinearSolverKind solver) {
  thermal::IntegratorSpec s;
  s.linear_solver = solver;
  s.rtol = 1e-10;
  s.atol = 1e-10;
  s.pcg_tolerance = 1e-13;
  return s;
}

// Advances T through the checkpoints with one integrator; returns the final field and adds the wall heat.
Eigen::VectorXd heat(thermal::ThermalIntegrator& integrator, const thermal::HeatOperator& op, std::vector<double>& w) {
  Eigen::VectorXd T = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(op.size()), 300.0);  // [K]
  double t = 0.0;  // [s]
  for (double t_next : {0.5, 2.0, 10.0}) {
    integrator.advance(op, t, t_next, T, w);
    t = t_next;
  }
  return T;
}

class HeatOnRanks : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!numerics::have_mpi()) GTEST_SKIP() << "built without MPI and hypre (TPD_MPI=OFF)";
    numerics::ensure_mpi();
  }
};

TEST_F(HeatOnRanks, MatchesTheSerialSolve) {
  const thermal::HeatOperator op = random_network(300, 3, 5);
  std::vector<double> w_serial(2, 0.0), w_ranks(2, 0.0);  // [J]
  const Eigen::VectorXd serial = heat(*thermal::make_integrator(tight(thermal::LinearSolverKind::ldlt)), op, w_serial);
  auto ranks = thermal::make_cvode_ranks_integrator(tight(thermal::LinearSolverKind::hypre));
  const Eigen::VectorXd T = heat(*ranks, op, w_ranks);
  std::printf("rank %d of %d: %s, %ld steps, max |T - T_serial| = %.3g K\n", numerics::world_rank(), numerics::world_size(),
              ranks->describe().c_str(), ranks->stats().steps, (T - serial).cwiseAbs().maxCoeff());
  EXPECT_LT((T - serial).cwiseAbs().maxCoeff(), 1e-6);
  for (int w = 0; w < 2; ++w) EXPECT_NEAR(w_ranks[w], w_serial[w], 1e-8 * std::abs(w_serial[0])) << "wall " << w;
  const Eigen::VectorXd T0 = Eigen::VectorXd::Constant(300, 300.0);
  const double gained = op.energy(T.data()) - op.energy(T0.data());  // [J]
  EXPECT_LT(std::abs(gained - (w_ranks[0] + w_ranks[1])), 1e-8 * std::abs(w_ranks[0]));
}

TEST_F(HeatOnRanks, FollowsAChangedContactGraph) {
  thermal::HeatOperator op = random_network(200, 2, 9);
  std::vector<double> w_serial(2, 0.0), w_ranks(2, 0.0);
  auto serial_integrator = thermal::make_integrator(tight(thermal::LinearSolverKind::ldlt));
  auto ranks = thermal::make_cvode_ranks_integrator(tight(thermal::LinearSolverKind::hypre));
  Eigen::VectorXd serial = Eigen::VectorXd::Constant(200, 300.0), T = serial;
  serial_integrator->advance(op, 0.0, 1.0, serial, w_serial);
  ranks->advance(op, 0.0, 1.0, T, w_ranks);
  // A contact between the first and the last grain appears: a new pattern, and on 2 or more ranks a ghost
  // no halo had (with the old halo rank 0 would read a stale value of grain 199, and the last rank of 0).
  thermal::ConductanceNetwork net = op.network();
  ASSERT_GT(net.edges.size(), 10u);
  for (const thermal::Edge& e : net.edges) ASSERT_FALSE(e.i == 0 && e.j == 199);
  thermal::Edge bridge;
  bridge.i = 0, bridge.j = 199, bridge.conductance = 10.0 * net.edges.front().conductance;  // [W/K]
  const auto at = std::find_if(net.edges.begin(), net.edges.end(), [](const thermal::Edge& e) { return e.i > 0; });
  net.edges.insert(at, bridge);  // edges in ascending (i, j)
  ASSERT_EQ(op.set_network(net), thermal::Change::pattern);
  serial_integrator->changed(thermal::Change::pattern);
  ranks->changed(thermal::Change::pattern);
  serial_integrator->advance(op, 1.0, 5.0, serial, w_serial);
  ranks->advance(op, 1.0, 5.0, T, w_ranks);
  EXPECT_LT((T - serial).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT(std::abs(T[0] - T[199]), 0.0);  // the bridge carried heat between unlike grains
}

#ifdef TPD_HAVE_MPI
TEST_F(HeatOnRanks, HypreOnRowBlocksMatchesLdlt) {
  const thermal::HeatOperator op = random_network(300, 3, 5);
  const int rank = numerics::world_rank(), ranks = numerics::world_size();
  const int n = 300, lo = n * rank / ranks, hi = n * (rank + 1) / ranks;
  std::vector<int> counts(static_cast<std::size_t>(ranks)), offsets(static_cast<std::size_t>(ranks));
  for (int r = 0; r < ranks; ++r) offsets[r] = n * r / ranks, counts[r] = n * (r + 1) / ranks - offsets[r];
  Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);  // [W] any right-hand side
  numerics::HypreRowSolver rows(MPI_COMM_WORLD, 1e-12);
  auto ldlt = numerics::make_spd_solver(numerics::SpdSolverKind::ldlt, 0.0);
  for (double gamma : {10.0, 1000.0}) {  // [s]; the second on the same pattern: values refilled in place
    Eigen::SparseMatrix<double> A = op.laplacian() * gamma;
    for (int i = 0; i < n; ++i) A.coeffRef(i, i) += op.capacity()[i];
    Eigen::VectorXd x_direct, x_local = Eigen::VectorXd::Zero(hi - lo), x(n);
    ldlt->factorize(A, gamma > 10.0);
    ldlt->solve(r, x_direct);
    rows.factorize(A, gamma > 10.0, lo, hi);
    rows.solve(r.data() + lo, x_local.data());
    MPI_Allgatherv(x_local.data(), hi - lo, MPI_DOUBLE, x.data(), counts.data(), offsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    EXPECT_LT((x - x_direct).norm(), 1e-9 * x_direct.norm()) << "gamma " << gamma;
  }
  EXPECT_GT(rows.iterations(), 0);
}
#endif

}  // namespace
}  // namespace tpd::test
