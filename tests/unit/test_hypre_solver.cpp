// hypre's PCG + BoomerAMG (numerics/hypre_solver.hpp) against what we know: on a stiff 3D lattice
// conductance matrix C + gamma L it gives Eigen LDLT's solution to 1e-9; its iteration count stays flat from
// 1e3 to 2.7e4 nodes (multigrid's property) while incomplete-Cholesky PCG's grows; inside CVODE it gives the
// temperatures of the LDLT solve and the energy balance sum C dT = int Q dt. Skipped without TPD_MPI.
#include <gtest/gtest.h>

#include <Eigen/Sparse>
#include <cmath>
#include <random>

#include "numerics/mpi_session.hpp"
#include "numerics/spd_solver.hpp"
#include "thermal/thermal_integrator.hpp"
#include "thermal_support.hpp"

namespace tpd::test {
namespace {

// C + gamma L of a cubic lattice of m^3 grains, conductances uniform in [0.5, 1.5] W/K, capacities
// 1 J/K, gamma = 1e4 s: the shifted Laplacian of an implicit heat step 1e4 times the fastest time constant.
// Both triangles (incomplete-Cholesky PCG reads both; the others the lower one).
Eigen::SparseMatrix<double> lattice_system(int m, unsigned seed) {
  const int n = m * m * m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> h(0.5, 1.5);
  const double gamma = 1e4;  // [s]
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd diagonal = Eigen::VectorXd::Constant(n, 1.0);  // [J/K] capacity
  auto id = [m](int x, int y, int z) { return (z * m + y) * m + x; };
  for (int z = 0; z < m; ++z)
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x)
        for (int axis = 0; axis < 3; ++axis) {
          const int nx = x + (axis == 0), ny = y + (axis == 1), nz = z + (axis == 2);
          if (nx >= m || ny >= m || nz >= m) continue;
          const int i = id(x, y, z), j = id(nx, ny, nz);
          const double g = gamma * h(rng);  // [J/K]
          diagonal[i] += g;
          diagonal[j] += g;
          t.emplace_back(i, j, -g);
          t.emplace_back(j, i, -g);
        }
  diagonal[0] += gamma * 1.0;  // one grain touches an isothermal wall: A is definite
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, diagonal[i]);
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

Eigen::VectorXd random_rhs(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::VectorXd r(n);
  for (int i = 0; i < n; ++i) r[i] = g(rng);
  return r;
}

class HypreSolver : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!numerics::have_mpi()) GTEST_SKIP() << "built without MPI and hypre (TPD_MPI=OFF)";
  }
};

TEST_F(HypreSolver, MatchesTheDirectSolve) {
  const Eigen::SparseMatrix<double> A = lattice_system(16, 1);
  const Eigen::VectorXd r = random_rhs(static_cast<int>(A.rows()), 2);
  auto ldlt = numerics::make_spd_solver(numerics::SpdSolverKind::ldlt, 0.0);
  auto hypre = numerics::make_spd_solver(numerics::SpdSolverKind::hypre, 1e-12);
  Eigen::VectorXd x_direct, x_amg;
  ldlt->factorize(A, false);
  ldlt->solve(r, x_direct);
  hypre->factorize(A, false);
  hypre->solve(r, x_amg);
  EXPECT_LT((x_amg - x_direct).norm(), 1e-9 * x_direct.norm());
  EXPECT_GT(hypre->iterations(), 0);
  // New values on the same pattern (a new gamma): the matrix object is refilled in place.
  Eigen::SparseMatrix<double> B = A;
  B *= 0.5;
  B.diagonal().array() += 0.5;
  ldlt->factorize(B, true);
  ldlt->solve(r, x_direct);
  hypre->factorize(B, true);
  hypre->solve(r, x_amg);
  EXPECT_LT((x_amg - x_direct).norm(), 1e-9 * x_direct.norm());
}

TEST_F(HypreSolver, MultigridIterationsStayFlatWithSize) {
  long amg[2], ic[2];
  const int sides[2] = {10, 30};  // 1e3 and 2.7e4 grains
  for (int k = 0; k < 2; ++k) {
    const Eigen::SparseMatrix<double> A = lattice_system(sides[k], 3);
    const Eigen::VectorXd r = random_rhs(static_cast<int>(A.rows()), 4);
    auto hypre = numerics::make_spd_solver(numerics::SpdSolverKind::hypre, 1e-10);
    auto pcg = numerics::make_spd_solver(numerics::SpdSolverKind::pcg, 1e-10);
    Eigen::VectorXd x;
    hypre->factorize(A, false);
    hypre->solve(r, x);
    x.resize(0);
    pcg->factorize(A, false);
    pcg->solve(r, x);
    amg[k] = hypre->iterations();
    ic[k] = pcg->iterations();
    std::printf("%6d grains: PCG + BoomerAMG %3ld iterations, PCG + incomplete Cholesky %3ld\n", sides[k] * sides[k] * sides[k],
                amg[k], ic[k]);
  }
  EXPECT_LE(amg[1], 20);
  EXPECT_LE(amg[1], amg[0] + 3);
  EXPECT_GT(ic[1], ic[0] * 3 / 2);  // the contrast: a one-level preconditioner grows with the lattice's side
}

TEST_F(HypreSolver, CvodeWithHypreMatchesCvodeWithLdlt) {
  const thermal::HeatOperator op = random_network(300, 3, 5);  // capacities over 3 decades, two walls
  auto run = [&](thermal::LinearSolverKind solver, std::vector<double>& w) {
    thermal::IntegratorSpec s;
    s.kind = thermal::IntegratorKind::cvode;
    s.linear_solver = solver;
    s.rtol = 1e-10;
    s.atol = 1e-10;
    s.pcg_tolerance = 1e-13;
    auto integrator = thermal::make_integrator(s);
    Eigen::VectorXd T = Eigen::VectorXd::Constant(300, 300.0);  // [K]
    double t = 0.0;
    for (double t_next : {0.5, 2.0, 10.0}) {
      integrator->advance(op, t, t_next, T, w);
      t = t_next;
    }
    EXPECT_EQ(integrator->describe(), "cvode/" + thermal::name_of(solver));
    return T;
  };
  std::vector<double> w_ldlt(2, 0.0), w_hypre(2, 0.0);  // [J] heat from each wall
  const Eigen::VectorXd T_ldlt = run(thermal::LinearSolverKind::ldlt, w_ldlt);
  const Eigen::VectorXd T_hypre = run(thermal::LinearSolverKind::hypre, w_hypre);
  EXPECT_LT((T_hypre - T_ldlt).cwiseAbs().maxCoeff(), 1e-6);  // [K], with rtol 1e-10 on 300-400 K
  const Eigen::VectorXd T0 = Eigen::VectorXd::Constant(300, 300.0);  // [K]
  const double e0 = op.energy(T0.data());  // [J]
  const double gained = op.energy(T_hypre.data()) - e0;  // [J]
  ASSERT_GT(std::abs(w_hypre[0]), 0.0);
  EXPECT_LT(std::abs(gained - (w_hypre[0] + w_hypre[1])), 1e-8 * std::abs(w_hypre[0]));
}

}  // namespace
}  // namespace tpd::test
