// The thermal-only scene end to end: a pressed column heated from below stops at its steady state with
// the series-resistance profile; the small 2D steel bed, settled by one run, is heated by a second run
// that takes the packing from the first run's frames.h5 (tpd run with --set), with the energy balance
// closed, temperatures between the wall temperatures, and temperatures written to series and frames.
#include <gtest/gtest.h>

#include "io/h5.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "app/run_command.hpp"
#include "coupling/stop_request.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

TEST(HeatScene, ColumnStopsAtItsKnownSteadyState) {
  const io::Case c = io::load_case(TPD_SOURCE_DIR "/tests/cases/column_heat.toml");
  coupling::Scene scene = coupling::build_scene(c);
  ASSERT_TRUE(scene.thermal.has_value());
  const auto results = coupling::run_stages(scene, c, {});
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].ended_by, coupling::StageEnd::ke_tolerance);
  EXPECT_EQ(results[1].ended_by, coupling::StageEnd::steady_state);
  const auto& top = scene.mechanics.walls.planes[1];
  EXPECT_NEAR(-dot(top.force, top.normal), 10.0, 1e-3);
  // Steady profile: T drops along the chain in proportion to each link's resistance 1/H.
  scene.thermal->follow(scene.mechanics, scene.mechanics.time);
  const auto& net = scene.thermal->op.network();
  ASSERT_EQ(net.edges.size(), 9u);
  ASSERT_EQ(net.wall_links.size(), 2u);
  std::vector<double> resistance;  // bottom link, the 9 pair links bottom-up, top link
  resistance.push_back(1.0 / net.wall_links[0].conductance);
  for (std::uint32_t i = 0; i < 9; ++i)
    for (const auto& e : net.edges)
      if (e.i == i && e.j == i + 1) resistance.push_back(1.0 / e.conductance);
  resistance.push_back(1.0 / net.wall_links[1].conductance);
  ASSERT_EQ(resistance.size(), 11u);
  double total = 0.0;
  for (double r : resistance) total += r;
  double below = 0.0;
  for (std::size_t i = 0; i < 10; ++i) {
    below += resistance[i];
    EXPECT_NEAR(scene.thermal->temperature[static_cast<Eigen::Index>(i)], 400.0 - 100.0 * below / total, 1e-3) << i;
  }
  EXPECT_TRUE(scene.thermal->steady_time.has_value());
}

TEST(HeatScene, CyclesHoldEachPhaseUntilSteady) {
  std::ifstream in(TPD_SOURCE_DIR "/tests/cases/column_heat.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = text.substr(0, text.find("[[stages]]\nname = \"heat\""));
  text += "[[stages]]\nname = \"cycle\"\ntype = \"cycle\"\ncount = 2\nmax_time = 1e7\ncheck_interval = 100.0\n"
          "steady_tolerance = 1e-4\nhot = { bottom = 400.0, top = 300.0 }\ncold = { bottom = 300.0, top = 300.0 }\n";
  const io::Case c = io::parse_case(text, TPD_SOURCE_DIR "/tests/cases/column_heat.toml");
  ASSERT_EQ(c.stages.size(), 5u);  // press, then hot and cold twice
  EXPECT_EQ(c.stages[1].name, "cycle.1.hot");
  EXPECT_EQ(c.stages[4].name, "cycle.2.cold");
  coupling::Scene scene = coupling::build_scene(c);
  const auto results = coupling::run_stages(scene, c, {});
  ASSERT_EQ(results.size(), 5u);
  for (std::size_t k = 1; k < 5; ++k) EXPECT_EQ(results[k].ended_by, coupling::StageEnd::steady_state) << results[k].name;
  // After a cold phase the column is back at 300 K everywhere; the energy balance holds throughout.
  EXPECT_NEAR(scene.thermal->temperature.maxCoeff(), 300.0, 0.5);
  scene.thermal->follow(scene.mechanics, scene.mechanics.time);
  const thermal::ThermalSample sample = thermal::sample_thermal(*scene.thermal);
  EXPECT_LT(std::abs(sample.energy_residual), 1e-6 * std::abs(scene.thermal->wall_energy[0]));
}

TEST(HeatScene, HeatsTheBedOfAnEarlierRunFromItsFrames) {
  const fs::path dir = fs::temp_directory_path() / "tpd_heat_scene_test";
  fs::remove_all(dir);
  coupling::clear_stop_request();
  app::RunOptions settle;
  settle.case_file = TPD_SOURCE_DIR "/tests/cases/settle_2d_steel_small.toml";
  settle.out_dir = (dir / "settle").string();
  settle.quiet = true;
  ASSERT_EQ(app::run_case(settle), 0);

  app::RunOptions heat;
  heat.case_file = TPD_SOURCE_DIR "/tests/cases/heat_2d_steel_small.toml";
  heat.out_dir = (dir / "heat").string();
  heat.quiet = true;
  heat.overrides = {"particles.from_frames=" + (dir / "settle" / "frames.h5").string()};
  ASSERT_EQ(app::run_case(heat), 0);

  std::ifstream js(dir / "heat" / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["stages"][0]["ended_by"], "steady_state");
  const auto& th = j["thermal"];
  EXPECT_EQ(th["integrator"], "cvode/ldlt");
  EXPECT_GE(th["temperature"]["min"].get<double>(), 300.0 - 1e-6);
  EXPECT_LE(th["temperature"]["max"].get<double>(), 400.0 + 1e-6);
  const double q_in = th["walls"]["bottom"]["heat_rate"], q_out = th["walls"]["top"]["heat_rate"];
  EXPECT_GT(q_in, 0.0);
  EXPECT_NEAR(-q_out / q_in, 1.0, 1e-3);  // the stage's steady tolerance
  const double heat_in = th["walls"]["bottom"]["heat"];
  EXPECT_LT(std::abs(th["energy_balance_residual"].get<double>()), 1e-5 * heat_in);
  EXPECT_GT(th["solver"]["steps"].get<long>(), 10);

  std::ifstream series(dir / "heat" / "series.csv");
  std::string header;
  std::getline(series, header);
  for (const char* col : {"mean_temperature [K]", "bottom_heat_rate [W]", "top_heat [J]", "energy_balance_residual [J]"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  const io::h5::Handle f = io::h5::open_file((dir / "heat" / "frames.h5").string(), false);
  const std::vector<hsize_t> dims = io::h5::dims_of(io::h5::open_dataset(f.id(), "temperature"));
  ASSERT_EQ(dims.size(), 2u);
  EXPECT_EQ(dims[1], 100u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tpd::test
