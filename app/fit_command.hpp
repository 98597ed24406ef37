// `tpd fit SERIES.csv --model mittag-leffler|stretched-exponential|both --x COLUMN --y COLUMN [--out FILE]`:
// fits a compaction law (analysis/relaxation_fit.hpp) to two columns of a CSV, prints the parameters with
// their standard errors and which model fits better, and writes them with the fitted curves as JSON
// (default: SERIES.fit.json).
#pragma once
#include <string>

namespace tpd::app {

struct FitOptions {
  std::string series;
  std::string model = "both";
  std::string x = "cycle", y = "phi";
  std::string out;  // default: the series' path with .fit.json for .csv
};

int fit_series(const FitOptions& options);  // 0, or 2 on bad input (the message names file and column)

}  // namespace tpd::app
