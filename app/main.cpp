// The `tpd` command line (CLI11): run, check, analyze, fit, study and bench.
#include <CLI/CLI.hpp>

#include "io/h5.hpp"

#include <iostream>
#include <new>
#include <regex>

#include "app/analyze_command.hpp"
#include "app/fit_command.hpp"
#include "app/run_command.hpp"
#include "app/study_command.hpp"
#include "app/version.hpp"
#include "bench/heat_ranks_bench.hpp"
#include "bench/mechanics_ranks_bench.hpp"
#include "bench/output_ranks_bench.hpp"
#include "bench/mechanics_bench.hpp"
#include "bench/thermal_bench.hpp"
#include "io/case_error.hpp"
#include "io/write_error.hpp"
#include "numerics/mpi_session.hpp"

namespace {

// Every subcommand's options and its CLI11 handle (set when the subcommand was given).
struct Commands {
  tpd::app::RunOptions options;  // run and check
  tpd::app::AnalyzeOptions analyze_options;
  tpd::app::FitOptions fit_options;
  tpd::app::StudyOptions study_options;
  tpd::bench::ThermalBenchOptions thermal_options;
  std::vector<std::size_t> sizes = {1000, 10000, 100000};  // bench mechanics
  double target = 2e7;
  int bench_threads = 1;
  std::string bench_bed;  // bench mechanics --bed: the block to tile; empty: the hcp stacks
  std::string bench_order = "built";  // bench mechanics --order
  std::size_t bench_tiled_steps = 200;  // bench mechanics --steps (with --bed)
  std::size_t scene_particles = 4000, scene_steps = 5000;  // bench scene
  CLI::App *run = nullptr, *check = nullptr, *analyze = nullptr, *fit = nullptr, *study = nullptr;
  CLI::App *bench_mechanics = nullptr, *bench_scene = nullptr, *bench_thermal = nullptr, *bench_heat_ranks = nullptr,
           *bench_mechanics_ranks = nullptr, *bench_output = nullptr;
  std::size_t heat_ranks_size = 100000;  // bench heat-ranks
  std::vector<double> heat_ranks_rtols = {1e-4, 1e-6};
  std::vector<std::size_t> mechanics_ranks_sizes = {100000};  // bench mechanics-ranks
  std::size_t mechanics_ranks_steps = 500;
  std::size_t mechanics_ranks_relax_substeps = 1000;
  std::size_t mechanics_ranks_response_macro_steps = 10;
  std::vector<std::size_t> output_sizes = {100000};  // bench output
  std::size_t output_frames = 5;
  std::string output_folder = "/tmp";
};

void add_run_commands(CLI::App& app, Commands& c) {
  c.run = app.add_subcommand("run", "run a case: tpd run CASE.toml [--out DIR] [--set key.path=value ...]");
  CLI::Option* run_case_option = c.run->add_option("case", c.options.case_file, "case file (TOML)");
  CLI::Option* resume_option = c.run->add_option(
      "--resume", c.options.resume_dir,
      "go on with the interrupted run in this folder from its checkpoint.h5; with --set stages.N.count=M also a "
      "finished one, repeating block N up to M times");
  run_case_option->excludes(resume_option);
  c.run->add_flag("--force", c.options.force, "replace the outputs of an earlier run in the output folder");
  c.run->add_option("--out", c.options.out_dir, "output folder (default: runs/<case name>)");
  c.run->add_option("--set", c.options.overrides, "override a key of the case, e.g. --set stages.0.max_time=0.5");
  c.run->add_flag("--quiet", c.options.quiet, "no progress lines on stderr");
  c.run->add_option("--threads", c.options.threads, "threads of the contact forces (deterministic for a given count)")
      ->check(CLI::Range(1, 256));

  c.check = app.add_subcommand("check", "check a case file and print what it sets up");
  c.check->add_option("case", c.options.case_file, "case file (TOML)")->required();
  c.check->add_option("--set", c.options.overrides, "override a key of the case");
}

void add_analysis_commands(CLI::App& app, Commands& c) {
  c.analyze = app.add_subcommand("analyze", "force statistics, coordination, packing of a finished run");
  c.analyze->add_option("run_dir", c.analyze_options.run_dir, "the run's output folder")->required();
  CLI::Option* times = c.analyze->add_option("--times", c.analyze_options.times, "times [s] after --from for P(f)")->delimiter(',');
  c.analyze->add_option("--fractions", c.analyze_options.fractions,
                        "instead of --times: fractions of the time from --from to steady state, e.g. 0,0.125,0.5,1")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 10.0))
      ->excludes(times);
  c.analyze->add_option("--from", c.analyze_options.from, "run time [s] taken as t = 0 (default: the first heat stage)");
  c.analyze->add_option("--bins", c.analyze_options.bins, "histogram bins");

  c.fit = app.add_subcommand("fit", "fit a compaction law: tpd fit SERIES.csv --model mittag-leffler --x cycle --y phi");
  c.fit->add_option("series", c.fit_options.series, "a CSV with a header row (e.g. a run's series.csv)")->required();
  c.fit->add_option("--model", c.fit_options.model, "mittag-leffler, stretched-exponential or both (default)");
  c.fit->add_option("--x", c.fit_options.x, "column of x (default cycle); a name matches with or without its [unit]");
  c.fit->add_option("--y", c.fit_options.y, "column of y (default phi)");
  c.fit->add_option("--out", c.fit_options.out, "JSON file (default: SERIES.fit.json)");

  c.study = app.add_subcommand(
      "study", "what accuracy costs in time: tpd study CASE.toml --vary conduction.rtol=1e-4,1e-6 [--reference KEY=VALUE]");
  c.study->add_option("case", c.study_options.case_file, "case file (TOML)")->required();
  c.study->add_option("--vary", c.study_options.vary, "KEY=V1,V2,...: one run per value (repeatable)")->required();
  c.study->add_option("--reference", c.study_options.reference,
                      "KEY=VALUE of the reference run, on top of its tight defaults (conduction rtol 1e-9, ...)");
  c.study->add_option("--set", c.study_options.overrides, "override a key in every run, the reference included");
  c.study->add_option("--out", c.study_options.out_dir, "output folder (default: runs/<case name>_study)");
  c.study->add_flag("--grid", c.study_options.grid, "every combination of the --vary values (default: one key at a time)");
  c.study->add_flag("!--no-plot", c.study_options.plot, "skip study.png");
  c.study->add_flag("--quiet", c.study_options.quiet, "no progress lines of the runs themselves");
}

void add_bench_commands(CLI::App& app, Commands& c) {
  CLI::App* bench = app.add_subcommand("bench", "benchmarks: tpd bench mechanics | tpd bench thermal");
  bench->require_subcommand(1);
  c.bench_mechanics = bench->add_subcommand("mechanics", "particle-steps per second of the DEM on a settled bed");
  c.bench_mechanics->add_option("--sizes", c.sizes, "particle counts")->delimiter(',');
  c.bench_mechanics->add_option("--particle-steps", c.target, "particle-steps to time per size (at least 200 steps)");
  c.bench_mechanics->add_option("--threads", c.bench_threads, "threads of the contact forces")->check(CLI::Range(1, 256));
  c.bench_mechanics->add_option("--bed", c.bench_bed,
                                "frames.h5 of a settled block (cases/bench/scaling_bed_settle_3d.toml) to mirror into each size")
      ->check(CLI::ExistingFile);
  c.bench_mechanics->add_option("--order", c.bench_order, "grains in memory: built (as made), shuffled, sorted (shuffled, then sorted by mechanics/spatial_sort.hpp)")
      ->check(CLI::IsMember({"built", "shuffled", "sorted"}));
  c.bench_mechanics->add_option("--steps", c.bench_tiled_steps, "with --bed: steps per timed run, each from the tiled state")
      ->check(CLI::Range(1, 100000000));
  c.bench_scene = bench->add_subcommand("scene", "a scene without thermal effects against the stepper alone");
  c.bench_scene->add_option("--particles", c.scene_particles, "grains");
  c.bench_scene->add_option("--steps", c.scene_steps, "steps per timing");
  c.bench_heat_ranks = bench->add_subcommand(
      "heat-ranks", "the heat solve on MPI ranks (mpirun -np R tpd bench heat-ranks) against the serial solvers");
  c.bench_heat_ranks->add_option("--size", c.heat_ranks_size, "grains of the settled bed");
  c.bench_heat_ranks->add_option("--rtols", c.heat_ranks_rtols, "CVODE relative tolerances")->delimiter(',');
  c.bench_mechanics_ranks = bench->add_subcommand(
      "mechanics-ranks", "the mechanics decomposed over MPI ranks (mpirun -np R tpd bench mechanics-ranks)");
  c.bench_mechanics_ranks->add_option("--sizes", c.mechanics_ranks_sizes, "grains of the settled beds")->delimiter(',');
  c.bench_mechanics_ranks->add_option("--steps", c.mechanics_ranks_steps, "steps per timing")->check(CLI::Range(1, 100000000));
  c.bench_mechanics_ranks
      ->add_option("--relax-substeps", c.mechanics_ranks_relax_substeps,
                   "FIRE substeps of the timed relaxation of the grown bed (0: none)")
      ->check(CLI::Range(0, 100000000));
  c.bench_mechanics_ranks
      ->add_option("--response-macro-steps", c.mechanics_ranks_response_macro_steps,
                   "macro-steps (100 DEM steps each) of the timed dynamic response of a growing bed (0: none)")
      ->check(CLI::Range(0, 1000000));
  c.bench_output = bench->add_subcommand(
      "output", "frames.h5 and checkpoint.h5 written by one rank or by all at once (mpirun -np R tpd bench output)");
  c.bench_output->add_option("--sizes", c.output_sizes, "grains of the settled beds")->delimiter(',');
  c.bench_output->add_option("--frames", c.output_frames, "frames per size")->check(CLI::Range(1, 100000));
  c.bench_output->add_option("--folder", c.output_folder, "where the scratch files go (removed after)")
      ->check(CLI::ExistingDirectory);
  c.bench_thermal = bench->add_subcommand("thermal", "work-precision of the thermal integrators");
  c.bench_thermal->add_option("--sizes", c.thermal_options.sizes, "settled-bed sizes")->delimiter(',');
  c.bench_thermal->add_option("--stiff-sizes", c.thermal_options.stiff_sizes, "coarse grains of the stiff beds")->delimiter(',');
  c.bench_thermal->add_option("--rtols", c.thermal_options.rtols, "CVODE relative tolerances")->delimiter(',');
  c.bench_thermal->add_option("--solvers", c.thermal_options.solvers, "CVODE linear solvers (ldlt,cholmod,pcg,hypre,klu,spgmr)")
      ->delimiter(',');
  c.bench_thermal->add_flag("!--no-explicit", c.thermal_options.explicit_methods, "skip dopri5, rosenbrock4 and Euler");
  c.bench_thermal->add_option("--max-explicit-steps", c.thermal_options.max_explicit_steps,
                              "explicit runs needing more steps are timed on a shortened horizon and scaled");
}

// Under mpirun with R > 1 ranks: MPI starts, and only the commands that share work between ranks go on
// (`tpd study` spreads its runs over them). Returns an exit code to stop with, or -1 to go on.
int check_ranks(const Commands& c) {
  if (!tpd::numerics::launched_by_mpirun()) return -1;
  if (!tpd::numerics::have_mpi()) {
    const int ranks = tpd::numerics::launched_ranks();
    if (ranks == 1) return -1;
    std::cerr << "tpd: started on " << ranks << " ranks, but this tpd was built without MPI (cmake -DTPD_MPI=ON); "
              << "each rank would do the whole job alone. Run it without mpirun.\n";
    return 2;
  }
  tpd::numerics::ensure_mpi();
  if (tpd::numerics::world_size() == 1 || *c.run || *c.study || *c.bench_heat_ranks || *c.bench_mechanics_ranks ||
      *c.bench_output)
    return -1;
  if (tpd::numerics::world_rank() == 0)
    std::cerr << "tpd: only `tpd run` (the heat solve shared), `tpd study` (one run per rank at a time), `tpd bench "
              << "heat-ranks` and `tpd bench mechanics-ranks` share their work between MPI ranks; this command runs on "
              << "one rank: start it without mpirun, or with -np 1\n";
  return 2;
}

int dispatch(Commands& c) {
  if (const int code = check_ranks(c); code >= 0) return code;
  if (*c.run) {
    if (c.options.case_file.empty() && c.options.resume_dir.empty()) {
      std::cerr << "tpd run: give a case file, or --resume DIR\n";
      return 2;
    }
    if (!c.options.resume_dir.empty()) {
      // A resumed run keeps its case, overrides and folder; it may only repeat a block more often.
      static const std::regex more_repeats(R"(stages\.[0-9]+\.count=[0-9]+)");
      for (const std::string& o : c.options.overrides)
        if (!std::regex_match(o, more_repeats)) {
          std::cerr << "tpd run --resume: --set " << o << " is not allowed: the run goes on with its own case, "
                    << "overrides and folder; the only change allowed is more repetitions of a repeated block "
                    << "(--set stages.N.count=M)\n";
          return 2;
        }
      if (!c.options.out_dir.empty()) {
        std::cerr << "tpd run --resume: the run goes on in its own folder; drop --out\n";
        return 2;
      }
    }
    return tpd::app::run_case(c.options);
  }
  if (*c.study) return tpd::app::run_study(c.study_options);
  if (*c.check) return tpd::app::check_case(c.options);
  if (*c.analyze) return tpd::app::analyze_run(c.analyze_options);
  if (*c.fit) return tpd::app::fit_series(c.fit_options);
  if (*c.bench_mechanics) return tpd::bench::run_mechanics_bench(c.sizes, c.target, c.bench_threads, c.bench_bed, c.bench_order, c.bench_tiled_steps);
  if (*c.bench_thermal) return tpd::bench::run_thermal_bench(c.thermal_options);
  if (*c.bench_heat_ranks) return tpd::bench::run_heat_ranks_bench(c.heat_ranks_size, c.heat_ranks_rtols);
  if (*c.bench_mechanics_ranks) return tpd::bench::run_mechanics_ranks_bench(c.mechanics_ranks_sizes, c.mechanics_ranks_steps,
                                                                                c.mechanics_ranks_relax_substeps,
                                                                                c.mechanics_ranks_response_macro_steps);
  if (*c.bench_output) return tpd::bench::run_output_bench(c.output_sizes, c.output_frames, c.output_folder);
  if (*c.bench_scene) return tpd::bench::run_scene_bench(c.scene_particles, c.scene_steps);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  tpd::numerics::restore_malloc_defaults();
  CLI::App app{"tpd: thermal particle dynamics (Vargas & McCarthy 2007), a DEM of heated, expanding grains"};
  app.require_subcommand(1);
  app.set_version_flag("--version", tpd::app::version_text(), "print tpd's version, commit, build type and libraries");
  Commands c;
  add_run_commands(app, c);
  add_analysis_commands(app, c);
  add_bench_commands(app, c);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  // A failure that escapes on one of several MPI ranks ends them all (the others may wait in a collective).
  auto fail = [](int code) {
    tpd::numerics::abort_other_ranks(code);
    return code;
  };
  try {
    return dispatch(c);
  } catch (const tpd::io::WriteError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return fail(2);
  } catch (const tpd::io::CaseError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return fail(2);
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory (the run needs more than this machine has)\n";
    return fail(2);
  } catch (const tpd::io::h5::Error& e) {
    std::cerr << "error: HDF5: " << e.detail() << '\n';
    return fail(2);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return fail(1);
  }
}
