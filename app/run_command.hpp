// `tpd run` and `tpd check`: load and check a case, build the scene, run its stages, write the
// output folder (summary.json, series.csv, frames.h5 + frames.xmf).
#pragma once
#include <string>
#include <vector>

namespace tpd::app {

struct RunOptions {
  std::string case_file;
  std::string out_dir;  // empty: runs/<case name>
  std::vector<std::string> overrides;
  bool quiet = false;  // no progress lines
};

int run_case(const RunOptions& options);    // exit code: 0, 2 bad input, 130 interrupted
int check_case(const RunOptions& options);  // exit code: 0 or 2

}  // namespace tpd::app
