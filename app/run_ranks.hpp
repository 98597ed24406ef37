// `tpd run` on the R ranks of MPI_COMM_WORLD: every rank builds the same scene, the mechanics are
// decomposed in space, the cvode heat solve is shared between the ranks (thermal/cvode_ranks_integrator.hpp),
// stops are agreed at every check, every rank writes its share of frames.h5 and checkpoint.h5, and rank 0
// alone the other outputs. On one rank, or without MPI, nothing here changes what a run does.
#pragma once
#include <cstdio>
#include <string>

#include "io/case_file.hpp"
#include "io/rank_share.hpp"

namespace tpd::app {

// This process's place among the run's ranks (io::RankShare: rank, ranks, shared()).
struct RankRun : io::RankShare {
  bool records() const { return rank == 0; }  // the rank that writes the outputs and the progress lines
};

// This process's place in the run: rank 0 of 1 when `alone`, else its place in MPI_COMM_WORLD.
RankRun ranks_of(bool alone);
// ranks_of(alone); with several ranks, also makes stop requests collective.
RankRun join_ranks(bool alone);

// With several ranks: the cvode heat solve is shared (hypre on the ranks' row blocks), so a case that
// asks for another linear solver is refused (io::CaseError naming the file and the key).
void share_heat_solve(io::Case& c, const RankRun& run);

// Rank 0's exit code on every rank (collective with several ranks).
int agree_on(int code_of_rank_zero, const RankRun& run);

// Mutes this process's stderr (ranks other than 0 while they read the case: the errors there are rank
// 0's too, and R copies of them say nothing more); restored when it goes out of scope. No-op when off.
class MutedStderr {
 public:
  explicit MutedStderr(bool on);
  ~MutedStderr();
  MutedStderr(const MutedStderr&) = delete;
  MutedStderr& operator=(const MutedStderr&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace tpd::app
