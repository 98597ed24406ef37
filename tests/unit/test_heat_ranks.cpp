// CVODE on MPI ranks (thermal/cvode_ranks_integrator.hpp), run by ctest on 1, 2 and 3 ranks (mpirun): on
// a stiff network over 3 decades of capacity with two isothermal walls it gives the serial CVODE/LDLT
// temperatures to 1e-6 K and wall heats to 1e-8 relative (both at rtol 1e-10), every rank the same field;
// the energy balance sum C dT = sum_w W_w holds to 1e-8; after the operator's pattern changes (a contact
// removed) it rebuilds its halo and still agrees. Skipped without TPD_MPI.
#include <gtest/gtest.h>

#include <cmath>

#include "numerics/mpi_session.hpp"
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

// The largest difference of a value over the ranks.
double spread(double x) {
#ifdef TPD_HAVE_MPI
  double lo = x, hi = x;
  MPI_Allreduce(MPI_IN_PLACE, &lo, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &hi, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return hi - lo;
#else
  return x - x;
#endif
}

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
  EXPECT_EQ(spread(T.sum()), 0.0);  // every rank holds the same field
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
  // A contact breaks: a new pattern, so new halos.
  thermal::ConductanceNetwork net = op.network();
  ASSERT_GT(net.edges.size(), 10u);
  net.edges.erase(net.edges.begin() + 5);
  ASSERT_EQ(op.set_network(net), thermal::Change::pattern);
  serial_integrator->changed(thermal::Change::pattern);
  ranks->changed(thermal::Change::pattern);
  serial_integrator->advance(op, 1.0, 5.0, serial, w_serial);
  ranks->advance(op, 1.0, 5.0, T, w_ranks);
  EXPECT_LT((T - serial).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(spread(T.sum()), 0.0);
}

}  // namespace
}  // namespace tpd::test
