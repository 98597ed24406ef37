// The `tpd` command line (CLI11): run, check, analyze, fit, study and bench.
#include <CLI/CLI.hpp>

#include <H5Cpp.h>

#include <iostream>
#include <new>

#include "app/analyze_command.hpp"
#include "app/fit_command.hpp"
#include "app/run_command.hpp"
#include "app/study_command.hpp"
#include "bench/mechanics_bench.hpp"
#include "bench/thermal_bench.hpp"
#include "io/case_error.hpp"
#include "io/write_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tpd: thermal particle dynamics (Vargas & McCarthy 2007), a DEM of heated, expanding grains"};
  app.require_subcommand(1);

  tpd::app::RunOptions options;
  CLI::App* run = app.add_subcommand("run", "run a case: tpd run CASE.toml [--out DIR] [--set key.path=value ...]");
  CLI::Option* run_case_option = run->add_option("case", options.case_file, "case file (TOML)");
  CLI::Option* resume_option = run->add_option(
      "--resume", options.resume_dir, "go on with the interrupted run in this folder from its checkpoint.h5");
  run_case_option->excludes(resume_option);
  run->add_flag("--force", options.force, "replace the outputs of an earlier run in the output folder");
  run->add_option("--out", options.out_dir, "output folder (default: runs/<case name>)");
  run->add_option("--set", options.overrides, "override a key of the case, e.g. --set stages.0.max_time=0.5");
  run->add_flag("--quiet", options.quiet, "no progress lines on stderr");
  run->add_option("--threads", options.threads, "threads of the contact forces (deterministic for a given count)")
      ->check(CLI::Range(1, 256));

  CLI::App* check = app.add_subcommand("check", "check a case file and print what it sets up");
  check->add_option("case", options.case_file, "case file (TOML)")->required();
  check->add_option("--set", options.overrides, "override a key of the case");

  tpd::app::AnalyzeOptions analyze_options;
  CLI::App* analyze = app.add_subcommand("analyze", "force statistics, coordination, packing of a finished run");
  analyze->add_option("run_dir", analyze_options.run_dir, "the run's output folder")->required();
  analyze->add_option("--times", analyze_options.times, "times [s] after --from for P(f)")->delimiter(',');
  analyze->add_option("--from", analyze_options.from, "run time [s] taken as t = 0 (default: the first heat stage)");
  analyze->add_option("--bins", analyze_options.bins, "histogram bins");

  tpd::app::FitOptions fit_options;
  CLI::App* fit = app.add_subcommand("fit", "fit a compaction law: tpd fit SERIES.csv --model mittag-leffler --x cycle --y phi");
  fit->add_option("series", fit_options.series, "a CSV with a header row (e.g. a run's series.csv)")->required();
  fit->add_option("--model", fit_options.model, "mittag-leffler, stretched-exponential or both (default)");
  fit->add_option("--x", fit_options.x, "column of x (default cycle); a name matches with or without its [unit]");
  fit->add_option("--y", fit_options.y, "column of y (default phi)");
  fit->add_option("--out", fit_options.out, "JSON file (default: SERIES.fit.json)");

  tpd::app::StudyOptions study_options;
  CLI::App* study = app.add_subcommand(
      "study", "what accuracy costs in time: tpd study CASE.toml --vary conduction.rtol=1e-4,1e-6 [--reference KEY=VALUE]");
  study->add_option("case", study_options.case_file, "case file (TOML)")->required();
  study->add_option("--vary", study_options.vary, "KEY=V1,V2,...: one run per value (repeatable)")->required();
  study->add_option("--reference", study_options.reference,
                    "KEY=VALUE of the reference run, on top of its tight defaults (conduction rtol 1e-9, ...)");
  study->add_option("--set", study_options.overrides, "override a key in every run, the reference included");
  study->add_option("--out", study_options.out_dir, "output folder (default: runs/<case name>_study)");
  study->add_flag("--grid", study_options.grid, "every combination of the --vary values (default: one key at a time)");
  study->add_flag("!--no-plot", study_options.plot, "skip study.png");
  study->add_flag("--quiet", study_options.quiet, "no progress lines of the runs themselves");

  CLI::App* bench = app.add_subcommand("bench", "benchmarks: tpd bench mechanics | tpd bench thermal");
  bench->require_subcommand(1);
  std::vector<std::size_t> sizes = {1000, 10000, 100000};
  double target = 2e7;
  CLI::App* bench_mechanics = bench->add_subcommand("mechanics", "particle-steps per second of the DEM on a settled bed");
  bench_mechanics->add_option("--sizes", sizes, "particle counts")->delimiter(',');
  bench_mechanics->add_option("--particle-steps", target, "particle-steps to time per size (at least 200 steps)");
  int bench_threads = 1;
  bench_mechanics->add_option("--threads", bench_threads, "threads of the contact forces")->check(CLI::Range(1, 256));
  std::size_t scene_particles = 4000, scene_steps = 5000;
  CLI::App* bench_scene = bench->add_subcommand("scene", "a scene without thermal effects against the stepper alone");
  bench_scene->add_option("--particles", scene_particles, "grains");
  bench_scene->add_option("--steps", scene_steps, "steps per timing");
  tpd::bench::ThermalBenchOptions thermal_options;
  CLI::App* bench_thermal = bench->add_subcommand("thermal", "work-precision of the thermal integrators");
  bench_thermal->add_option("--sizes", thermal_options.sizes, "settled-bed sizes")->delimiter(',');
  bench_thermal->add_option("--stiff-sizes", thermal_options.stiff_sizes, "coarse grains of the stiff beds")->delimiter(',');
  bench_thermal->add_option("--rtols", thermal_options.rtols, "CVODE relative tolerances")->delimiter(',');
  bench_thermal->add_option("--solvers", thermal_options.solvers, "CVODE linear solvers (ldlt,cholmod,pcg,klu,spgmr)")
      ->delimiter(',');
  bench_thermal->add_flag("!--no-explicit", thermal_options.explicit_methods, "skip dopri5, rosenbrock4 and Euler");
  bench_thermal->add_option("--max-explicit-steps", thermal_options.max_explicit_steps,
                            "explicit runs needing more steps are timed on a shortened horizon and scaled");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  auto dispatch = [&]() -> int {
    if (*run) {
      if (options.case_file.empty() && options.resume_dir.empty()) {
        std::cerr << "tpd run: give a case file, or --resume DIR\n";
        return 2;
      }
      if (!options.resume_dir.empty() && (!options.overrides.empty() || !options.out_dir.empty())) {
        std::cerr << "tpd run --resume: the run goes on with its own case, overrides and folder; drop --set and --out\n";
        return 2;
      }
      return tpd::app::run_case(options);
    }
    if (*study) return tpd::app::run_study(study_options);
    if (*check) return tpd::app::check_case(options);
    if (*analyze) return tpd::app::analyze_run(analyze_options);
    if (*fit) return tpd::app::fit_series(fit_options);
    if (*bench_mechanics) return tpd::bench::run_mechanics_bench(sizes, target, bench_threads);
    if (*bench_thermal) return tpd::bench::run_thermal_bench(thermal_options);
    if (*bench_scene) return tpd::bench::run_scene_bench(scene_particles, scene_steps);
    return 2;
  };
  // Every subcommand's failure is a message and an exit code, never an abort: 2 for what the input or the
  // machine does not allow (a write that failed, memory), 1 for anything else.
  try {
    return dispatch();
  } catch (const tpd::io::WriteError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const tpd::io::CaseError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory (the run needs more than this machine has)\n";
    return 2;
  } catch (const H5::Exception& e) {
    std::cerr << "error: HDF5: " << e.getDetailMsg() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}
