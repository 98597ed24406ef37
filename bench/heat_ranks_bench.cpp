// The heat solve on MPI ranks against the serial solvers (bench/heat_ranks_bench.hpp). Times are taken
// between barriers, so a rank's time is the slowest rank's.
#include "bench/heat_ranks_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "bench/bed_heat.hpp"
#include "bench/settled_bed.hpp"
#include "numerics/mpi_session.hpp"
#include "thermal/cvode_ranks_integrator.hpp"
#include "thermal/thermal_integrator.hpp"

#ifdef TPD_HAVE_MPI
#include <mpi.h>
#endif

namespace tpd::bench {
namespace {

using namespace thermal;

void barrier() {
#ifdef TPD_HAVE_MPI
  if (numerics::world_size() > 1) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

// The ghosts of each rank's block of rows (neighbours another rank owns): the values it receives per RHS.
std::vector<std::size_t> ghosts_per_rank(const HeatOperator& op, int ranks) {
  std::vector<std::size_t> count(static_cast<std::size_t>(ranks));
  for (int r = 0; r < ranks; ++r)
    count[r] = block_ghosts(op, block_first(op.size(), r, ranks), block_first(op.size(), r + 1, ranks)).size();
  return count;
}

void row(const char* method, int ranks, double rtol, double seconds, const IntegratorStats& s, double mean_t) {
  if (numerics::world_rank() != 0) return;
  std::printf("| %s | %d | %.0e | %.3f | %ld | %ld | %ld | %ld | %.6f |\n", method, ranks, rtol, seconds, s.steps,
              s.rhs_evaluations, s.linear_setups, s.linear_iterations, mean_t);
  std::fflush(stdout);
}

}  // namespace

int run_heat_ranks_bench(std::size_t n, const std::vector<double>& rtols) {
  if (!numerics::have_mpi()) {
    std::fprintf(stderr, "tpd bench heat-ranks: this tpd was built without MPI and hypre (cmake -DTPD_MPI=ON)\n");
    return 2;
  }
  numerics::ensure_mpi();
  const int rank = numerics::world_rank(), ranks = numerics::world_size();
  mechanics::MechanicsSystem s = settled_glass_bed(n);
  const HeatOperator op = bed_heat_operator(s);
  const double horizon = 50.0 * median_time_constant(op);  // [s]
  if (rank == 0) {
    const std::vector<std::size_t> g = ghosts_per_rank(op, ranks);
    std::printf("# heat solve on %d rank%s: settled hcp glass bed, N = %zu, %zu contacts, horizon %.4g s, bottom wall 300 -> "
                "400 K\n",
                ranks, ranks == 1 ? "" : "s", op.size(), op.network().edges.size(), horizon);
    std::printf("# rows in %d blocks of about %zu; ghosts per rank (values received per RHS):", ranks, op.size() / static_cast<std::size_t>(ranks));
    for (std::size_t c : g) std::printf(" %zu", c);
    std::printf("\n| method | ranks | rtol | wall [s] | steps | RHS calls | setups | PCG iters | <T> end [K] |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    std::fflush(stdout);
  }
  for (double rtol : rtols) {
    IntegratorSpec spec;
    spec.linear_solver = LinearSolverKind::hypre;
    spec.rtol = rtol;
    spec.atol = rtol;
    auto run = [&](ThermalIntegrator& integrator, const char* method, int on_ranks) {
      Eigen::VectorXd T = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(op.size()), 300.0);  // [K]
      std::vector<double> w(op.walls(), 0.0);                                                     // [J]
      barrier();
      const auto t0 = std::chrono::steady_clock::now();
      integrator.advance(op, 0.0, horizon, T, w);
      barrier();
      row(method, on_ranks, rtol, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          integrator.stats(), T.mean());
    };
    run(*make_cvode_ranks_integrator(spec), "cvode/hypre on ranks", ranks);
    if (ranks == 1) {
      std::vector<LinearSolverKind> serial = {LinearSolverKind::hypre, LinearSolverKind::pcg};
      if (op.size() <= 20000) serial.push_back(LinearSolverKind::ldlt);
      for (LinearSolverKind k : serial) {
        spec.linear_solver = k;
        const std::string method = "cvode/" + name_of(k) + " serial";
        run(*make_integrator(spec), method.c_str(), 1);
      }
    }
  }
  return 0;
}

}  // namespace tpd::bench
