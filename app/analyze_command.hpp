// `tpd analyze RUN_DIR`: the paper's measures from a finished run's frames.h5, per frame into
// RUN_DIR/analysis.csv, and P(f) at chosen times, the <F> ~ <r>^(3/2) fit and the first-to-last change
// of P(f) into RUN_DIR/analysis.json.
#pragma once
#include <string>
#include <vector>

namespace tpd::app {

struct AnalyzeOptions {
  std::string run_dir;
  std::vector<double> times = {0.0, 30.0, 120.0, 240.0};  // [s] after `from`, for P(f)
  // [-] instead of times: fractions of the time from `from` to the run's steady state (the paper's 0, 30,
  // 120 and 240 s read as 0, 1/8, 1/2 and 1 of its time to steady state)
  std::vector<double> fractions;
  double from = -1.0;  // [s] run time where t = 0 of the analysis is; < 0: the first heat stage's start
  int bins = 20;
};

int analyze_run(const AnalyzeOptions& options);  // 0, or 2 if the folder holds no readable run

}  // namespace tpd::app
