// The paper's 2D study (physics.md 6A) at 150 grains: cases/paper2007/settle_2d_steel_small.toml, then
// the full study's heat cases (dT = 100 K) on that bed, the free lid's load scaled to its width. Checks
// the qualitative results the paper reports, from what the run itself writes (series.csv, summary.json):
// with the fixed lid <F> rises and saturates and is linear in <r^(3/2)>; with the free lid it stays in a
// band; P(f) normalised by its mean does not change from the first to the last frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/bed_study.hpp"
#include "app/bed_study_output.hpp"
#include "app/run_command.hpp"
#include "coupling/stop_request.hpp"
#include "io/frames_reader.hpp"
#include "io/series_reader.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

struct RunOutput {
  nlohmann::json summary;
  io::SeriesTable series;
};

RunOutput read_run(const fs::path& dir) {
  RunOutput r;
  std::ifstream js(dir / "summary.json");
  r.summary = nlohmann::json::parse(js);
  r.series = io::read_series((dir / "series.csv").string());
  return r;
}

class Paper2D : public ::testing::Test {
 protected:
  static fs::path root() { return fs::temp_directory_path() / "tpd_paper_2d_test"; }
  static void SetUpTestSuite() {
    fs::remove_all(root());
    coupling::clear_stop_request();
    app::RunOptions settle;
    settle.case_file = TPD_SOURCE_DIR "/cases/paper2007/settle_2d_steel_small.toml";
    settle.out_dir = (root() / "settle").string();
    settle.quiet = true;
    ASSERT_EQ(app::run_case(settle), 0);
    const std::string frames = "particles.from_frames=" + (root() / "settle" / "frames.h5").string();
    for (const char* lid : {"fixed", "free"}) {
      app::RunOptions heat;
      heat.case_file = std::string(TPD_SOURCE_DIR "/cases/paper2007/heat_2d_steel_") + lid + "_dT100.toml";
      heat.out_dir = (root() / lid).string();
      heat.quiet = true;
      heat.overrides = {frames};
      if (std::string(lid) == "free") heat.overrides.insert(heat.overrides.end(), {"walls.3.load=324.0", "walls.3.mass=0.017"});
      ASSERT_EQ(app::run_case(heat), 0) << lid;
    }
  }
  static RunOutput run(const char* lid) { return read_run(root() / lid); }
};

TEST_F(Paper2D, BothRunsReachSteadyStateWithTheStudyInTheirOutput) {
  for (const char* lid : {"fixed", "free"}) {
    const RunOutput r = run(lid);
    EXPECT_EQ(r.summary["counts"]["particles"], 150);
    ASSERT_TRUE(r.summary.contains("analysis")) << lid;
    ASSERT_FALSE(r.summary["analysis"]["steady_state_time"].is_null()) << lid;
    EXPECT_GT(r.summary["analysis"]["steady_state_time"].get<double>(), 240.0) << lid;
    // P(f) at 0, 30, 120 and 240 s, each from the frame at that time (frames every 30 s).
    const auto& d = r.summary["analysis"]["force_distributions"];
    ASSERT_EQ(d.size(), 4u);
    for (const auto& x : d) EXPECT_DOUBLE_EQ(x["time"].get<double>(), x["requested_time"].get<double>());
    // The energy balance of the network holds through the split (1e-6 of the heat that came in).
    EXPECT_LT(std::abs(r.series.column("energy_balance_residual [J]").back()),
              1e-6 * r.series.column("bottom_heat [J]").back()) << lid;
    EXPECT_EQ(r.series.column("mean_force_ratio [-]").front(), 1.0);
  }
}

TEST_F(Paper2D, FixedLidMeanForceRisesAndSaturates) {
  const RunOutput r = run("fixed");
  const std::vector<double>& ratio = r.series.column("mean_force_ratio [-]");
  const std::vector<double>& t = r.series.column("time [s]");
  const double end = ratio.back();
  EXPECT_GT(end, 1.3);  // measured 1.60 (the full bed: 1.91)
  // Saturation: over the last 30 % of the run <F> moves by less than 2 % of its rise.
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= 0.7 * t.back()) lo = std::min(lo, ratio[k]), hi = std::max(hi, ratio[k]);
  EXPECT_LT(hi - lo, 0.02 * (end - 1.0));
  // The rise happens while the bed heats: over the first 2 % of the run <F> has not yet made half of it.
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] <= 0.02 * t.back()) {
      EXPECT_LT(ratio[k], 1.0 + 0.5 * (end - 1.0)) << "t = " << t[k];
    }
}

TEST_F(Paper2D, FreeLidMeanForceStaysInABand) {
  const RunOutput r = run("free");
  for (double x : r.series.column("mean_force_ratio [-]")) {
    EXPECT_GT(x, 0.85);  // measured 0.907 ... 1.065
    EXPECT_LT(x, 1.15);
  }
  // The lid carries its load throughout.
  for (double F : r.series.column("top_normal_force [N]")) EXPECT_NEAR(F, 324.0, 0.01 * 324.0);
}

TEST_F(Paper2D, NormalisedForceDistributionDoesNotChange) {
  for (const char* lid : {"fixed", "free"}) {
    const RunOutput r = run(lid);
    const double ks = r.summary["analysis"]["force_distribution_ks_first_last"].get<double>();
    EXPECT_LT(ks, 0.2) << lid;  // measured 0.15 for both
    if (std::string(lid) == "fixed") {
      // The same test sees the change of the forces themselves: they grew by 60 % (measured: 0.342 against
      // ks = 0.173; the margin moves with the round-off of a chaotic bed, 0.15-0.17).
      const std::string frames = (root() / lid / "frames.h5").string();
      const analysis::BedSnapshot first = app::snapshot_of(io::read_frame(frames, 0));
      const analysis::BedSnapshot last = app::snapshot_of(io::read_frame(frames, -1));
      EXPECT_GT(analysis::ks_distance(analysis::pair_forces(first), analysis::pair_forces(last), false), 1.5 * ks);
    }
  }
}

TEST_F(Paper2D, FixedLidMeanForceIsLinearInRThreeHalves) {
  const RunOutput fixed = run("fixed"), free_lid = run("free");
  const double r2 = fixed.summary["analysis"]["mean_force_vs_r_3_2"]["r_squared"].get<double>();
  EXPECT_GT(r2, 0.9);  // measured 0.953
  EXPECT_GT(fixed.summary["analysis"]["mean_force_vs_r_3_2"]["slope"].get<double>(), 0.0);
  // The free lid's <F> does not follow <r^(3/2)>: far from the fixed lid's line.
  EXPECT_LT(free_lid.summary["analysis"]["mean_force_vs_r_3_2"]["r_squared"].get<double>(), r2);
}

}  // namespace
}  // namespace tpd::test
