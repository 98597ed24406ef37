// Runs in the unit tests: the small 2D settle (tests/cases/settle_2d_steel_small.toml, 100 steel grains)
// shortened to 14 ms with --set, samples every 1 ms and frames every 5 ms.
#pragma once
#include <filesystem>

#include "app/run_command.hpp"

namespace tpd::test {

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
