// A small 3D thermal-cycling run (tests/cases/cycling_3d_glass_small.toml cut to 200 grains, 3 cycles whose
// phases are held 300 s each: the full bed's phases last until steady state, thousands of seconds): it
// writes cycles.csv with phi after every cycle, phi_bed agrees with its definition on the final frame,
// and the packing does not loosen from cycle to cycle (phi_bed never falls by more than 1e-5).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>

#include "app/run_command.hpp"
#include "coupling/stop_request.hpp"
#include "io/frames_reader.hpp"
#include "io/series_reader.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

TEST(Cycling3D, PackingAfterEveryCycleDoesNotFall) {
  const fs::path out = fs::temp_directory_path() / "tpd_cycling_3d_test";
  fs::remove_all(out);
  coupling::clear_stop_request();
  app::RunOptions o;
  o.case_file = TPD_SOURCE_DIR "/tests/cases/cycling_3d_glass_small.toml";
  o.out_dir = out.string();
  o.quiet = true;
  o.overrides = {"particles.count=200", "stages.1.max_time=300"};
  ASSERT_EQ(app::run_case(o), 0);

  const io::SeriesTable cycles = io::read_series((out / "cycles.csv").string());
  const std::vector<double>& n = cycles.column("cycle");
  const std::vector<double>& phi = cycles.column("phi");
  const std::vector<double>& phi_bed = cycles.column("phi_bed");
  ASSERT_EQ(n.size(), 4u);
  for (std::size_t k = 0; k < n.size(); ++k) {
    EXPECT_EQ(n[k], static_cast<double>(k));
    EXPECT_GT(phi[k], 0.5);
    EXPECT_LT(phi[k], 0.7);
    if (k > 0) {
      EXPECT_GE(phi_bed[k], phi_bed[k - 1] - 1e-5) << "cycle " << k;
    }
  }
  // phi_bed = sum V_i / (pi R^2 H), H = 2 <z>, on the last frame (the end of the last cycle).
  const io::Frame f = io::read_frame((out / "frames.h5").string(), -1);
  double V = 0.0, z = 0.0;
  for (std::size_t i = 0; i < f.radius.size(); ++i) V += 4.0 / 3.0 * std::numbers::pi * std::pow(f.radius[i], 3), z += f.position[i].z;
  const double H = 2.0 * z / static_cast<double>(f.radius.size());
  EXPECT_NEAR(phi_bed.back(), V / (std::numbers::pi * 0.0105 * 0.0105 * H), 1e-9);
  // The same rows in summary.json, and every phase ended as told.
  std::ifstream js(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  ASSERT_EQ(j["cycles"].size(), 4u);
  EXPECT_DOUBLE_EQ(j["cycles"][3]["phi"].get<double>(), phi.back());
  EXPECT_EQ(j["stages"].size(), 7u);  // settle + 3 x (hot, cold)
  EXPECT_EQ(j["coupling"]["unconverged_relaxations"], 0);
}

}  // namespace
}  // namespace tpd::test
