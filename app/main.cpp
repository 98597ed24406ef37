// The `tpd` command line (CLI11): run, check and bench.
#include <CLI/CLI.hpp>

#include "app/run_command.hpp"
#include "bench/mechanics_bench.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tpd: thermal particle dynamics (Vargas & McCarthy 2007), a DEM of heated, expanding grains"};
  app.require_subcommand(1);

  tpd::app::RunOptions options;
  CLI::App* run = app.add_subcommand("run", "run a case: tpd run CASE.toml [--out DIR] [--set key.path=value ...]");
  run->add_option("case", options.case_file, "case file (TOML)")->required();
  run->add_option("--out", options.out_dir, "output folder (default: runs/<case name>)");
  run->add_option("--set", options.overrides, "override a key of the case, e.g. --set stages.0.max_time=0.5");
  run->add_flag("--quiet", options.quiet, "no progress lines on stderr");

  CLI::App* check = app.add_subcommand("check", "check a case file and print what it sets up");
  check->add_option("case", options.case_file, "case file (TOML)")->required();
  check->add_option("--set", options.overrides, "override a key of the case");

  std::vector<std::size_t> sizes = {1000, 10000, 100000};
  double target = 2e7;
  CLI::App* bench = app.add_subcommand("bench", "benchmarks: particle-steps per second of the mechanics");
  bench->add_option("--sizes", sizes, "particle counts")->delimiter(',');
  bench->add_option("--particle-steps", target, "particle-steps to time per size (at least 200 steps)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (*run) return tpd::app::run_case(options);
  if (*check) return tpd::app::check_case(options);
  if (*bench) return tpd::bench::run_mechanics_bench(sizes, target);
  return 2;
}
