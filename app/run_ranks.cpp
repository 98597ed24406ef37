// `tpd run` on several MPI ranks (app/run_ranks.hpp): the stop agreement, the heat solve's linear solver
// on ranks, rank 0's word on the exit code.
#include "app/run_ranks.hpp"

#include <fcntl.h>
#include <unistd.h>

#include "coupling/stop_request.hpp"
#include "io/case_error.hpp"
#include "numerics/mpi_session.hpp"
#include "thermal/thermal_integrator.hpp"

namespace tpd::app {

RankRun ranks_of(bool alone) {
  return alone ? RankRun{} : RankRun{{numerics::world_rank(), numerics::world_size()}};
}

RankRun join_ranks(bool alone) {
  const RankRun run = ranks_of(alone);
  if (run.shared())
    coupling::share_stop_requests([](bool own) { return numerics::max_over_ranks({own ? 1 : 0}).front() != 0; });
  return run;
}

void share_heat_solve(io::Case& c, const RankRun& run) {
  if (!run.shared() || !c.conduction || c.conduction->integrator != thermal::IntegratorKind::cvode) return;
  const thermal::LinearSolverKind solver = c.conduction->linear_solver;
  if (solver != thermal::LinearSolverKind::automatic && solver != thermal::LinearSolverKind::hypre)
    throw io::CaseError(c.file + ": conduction.linear_solver = \"" + thermal::name_of(solver) + "\" solves on one rank; on " +
                        std::to_string(run.ranks) + " ranks the heat solve is shared between them and takes \"hypre\" "
                        "or \"auto\" (which is hypre there). Change the key, or run on one rank");
  c.conduction->on_ranks = true;
}

int agree_on(int code_of_rank_zero, const RankRun& run) {
  return run.shared() ? numerics::from_rank_zero(code_of_rank_zero) : code_of_rank_zero;
}

MutedStderr::MutedStderr(bool on) {
  if (!on) return;
  std::fflush(stderr);
  const int null = ::open("/dev/null", O_WRONLY);
  if (null < 0) return;
  saved_ = ::dup(STDERR_FILENO);
  ::dup2(null, STDERR_FILENO);
  ::close(null);
}

MutedStderr::~MutedStderr() {
  if (saved_ < 0) return;
  std::fflush(stderr);
  ::dup2(saved_, STDERR_FILENO);
  ::close(saved_);
}

}  // namespace tpd::app
