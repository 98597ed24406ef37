// `tpd study CASE.toml --vary KEY=V1,V2,... [--vary ...] [--reference KEY=VALUE ...]`: what accuracy
// costs in time. Runs the case once per setting and once with tight settings (the reference), compares
// every run with the reference (app/run_comparison.hpp) and writes study.csv, study.md, study.json and
// study.png (error against wall time, one panel per error measure).
#pragma once
#include <string>
#include <vector>

namespace tpd::app {

struct StudyOptions {
  std::string case_file;
  std::vector<std::string> vary;        // "key.path=v1,v2,...": each value is one run
  std::vector<std::string> reference;   // "key.path=value": settings of the reference run
  std::vector<std::string> overrides;   // "key.path=value": applied to every run, the reference included
  std::string out_dir;                  // empty: runs/<case name>_study
  bool grid = false;   // every combination of the --vary values (default: one key at a time, the others as in the case)
  bool plot = true;    // write study.png (python3 with matplotlib)
  bool quiet = false;  // no progress lines of the runs themselves (the study's own lines stay)
};

// Exit code: 0; 2 for bad input (a bad --vary, a setting the case rejects: nothing is run); 130 if
// interrupted (the tables then hold the runs that finished); 1 if a run failed for another reason.
int run_study(const StudyOptions& options);

// The reference's settings, each unless --reference gives its key: conduction.integrator "cvode" with rtol
// and atol 1e-9 (effect conduction); coupling.target_change (adaptive) or coupling.macro_step (fixed) a
// quarter and coupling.force_tolerance a tenth of the case's (effect expansion); and a varied key that
// tightens as it shrinks (rtol, atol, target_change, macro_step, max_step, force_tolerance,
// time_step_fraction, euler_fraction) a tenth (rtol, atol) or a quarter of its smallest value, if tighter.
std::vector<std::string> default_reference(const std::string& case_file, const std::vector<std::string>& overrides,
                                           const std::vector<std::string>& vary);

}  // namespace tpd::app
