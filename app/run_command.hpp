// `tpd run` and `tpd check`: load and check a case, build the scene, run its stages, write the
// output folder (summary.json, series.csv, frames.h5 + frames.xmf, checkpoint.h5), or go on with an
// interrupted run from its checkpoint (`tpd run --resume DIR`).
#pragma once
#include <string>
#include <vector>

namespace tpd::app {

struct RunOptions {
  std::string case_file;
  std::string out_dir;  // empty: runs/<case name>
  std::vector<std::string> overrides;
  bool quiet = false;  // no progress lines
  bool force = false;  // replace the outputs of an earlier run in out_dir (otherwise that is an error)
  std::string resume_dir;  // go on with the run in this folder from its checkpoint.h5 (case_file unused)
  double checkpoint_seconds = 60.0;  // [s] of wall time between checkpoints inside a mechanics stage
  long stop_after_checkpoints = 0;   // tests: ask the run to stop at its N-th checkpoint (0: never)
  int threads = 1;  // threads of the contact forces: the same count gives the same bits, another count differs by round-off
  // This process runs the case by itself, even among several MPI ranks (a study's run on its rank);
  // otherwise the ranks of MPI_COMM_WORLD run it together (app/run_ranks.hpp).
  bool alone = false;
};

int run_case(const RunOptions& options);    // exit code: 0, 2 bad input or an earlier run in the way, 130 interrupted
int check_case(const RunOptions& options);  // exit code: 0 or 2

}  // namespace tpd::app
