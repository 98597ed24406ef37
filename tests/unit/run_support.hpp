// Runs in the unit tests: a case run quietly into a fresh temporary folder, and the small 2D settle
// (tests/cases/settle_2d_steel_small.toml, 100 steel grains) shortened to 14 ms with --set, samples every
// 1 ms and frames every 5 ms.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "app/run_command.hpp"
#include "coupling/stop_request.hpp"

namespace tpd::test {

// Runs tests/cases/<name>.toml (with `overrides`) into a fresh `out`; the run's exit code.
inline int run_test_case(const std::string& name, const std::filesystem::path& out, std::vector<std::string> overrides = {}) {
  std::filesystem::remove_all(out);
  coupling::clear_stop_request();
  app::RunOptions o;
  o.case_file = std::string(TPD_SOURCE_DIR "/tests/cases/") + name + ".toml";
  o.out_dir = out.string();
  o.quiet = true;
  o.overrides = std::move(overrides);
  return app::run_case(o);
}

inline app::RunOptions short_settle_run(const std::filesystem::path& out) {
  app::RunOptions o;
  o.case_file = TPD_SOURCE_DIR "/tests/cases/settle_2d_steel_small.toml";
  o.out_dir = out.string();
  o.quiet = true;
  o.overrides = {"stages.0.max_time=0.01", "stages.0.min_time=0.01", "stages.1.max_time=0.004",
                 "output.frame_interval=0.005", "output.series_interval=0.001"};
  return o;
}

}  // namespace tpd::test
