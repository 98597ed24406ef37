// The analysis measures: P(f) normalised on linear and log bins and close to e^-f for exponential
// forces, the KS distance, coordination with rattlers and over loaded contacts (f > 1e-2, F > m g), the
// solid fraction of a known box, the line fit; `tpd analyze` on a real (small) run; log-spaced frames
// (to 1e-9) and P(f) at fractions of the time to steady state.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "analysis/bed_study.hpp"
#include "analysis/observed_order.hpp"
#include "analysis/force_statistics.hpp"
#include "analysis/packing_measures.hpp"
#include "app/analyze_command.hpp"
#include "app/run_command.hpp"
#include "coupling/stop_request.hpp"
#include "io/case_error.hpp"
#include "io/case_file.hpp"
#include "io/frames_reader.hpp"
#include "run_support.hpp"

namespace tpd::test {
namespace {

std::vector<double> exponential_forces(std::size_t n, double mean_force, unsigned seed) {
  std::mt19937 rng(seed);
  std::exponential_distribution<double> e(1.0 / mean_force);
  std::vector<double> f(n);
  for (double& x : f) x = e(rng);
  return f;
}

TEST(Analysis, ForceDistributionIsNormalisedAndExponentialForExponentialForces) {
  const std::vector<double> forces = exponential_forces(200000, 7.0, 1);
  auto integral = [](const analysis::Histogram& h) {
    double sum = 0.0;
    for (std::size_t k = 0; k < h.density.size(); ++k) sum += h.density[k] * (h.edges[k + 1] - h.edges[k]);
    return sum;
  };
  const analysis::Histogram lin = analysis::force_distribution_linear(forces, 40, 5.0);
  EXPECT_NEAR(integral(lin), 1.0 - std::exp(-5.0), 0.005);  // the share of f below 5
  EXPECT_NEAR(integral(analysis::force_distribution_log(forces, 40)), 1.0, 1e-12);  // spans every sample
  for (std::size_t k = 0; k < 20; ++k) {  // f up to 2.5, where the bins hold many samples
    const double f = 0.5 * (lin.edges[k] + lin.edges[k + 1]);
    EXPECT_NEAR(lin.density[k] / std::exp(-f), 1.0, 0.05) << "f = " << f;
  }
}

TEST(Analysis, KolmogorovSmirnovDistance) {
  const auto a = exponential_forces(20000, 3.0, 2), b = exponential_forces(20000, 10.0, 3);
  EXPECT_LT(analysis::ks_distance(a, b), 0.02);  // the same shape once normalised by the mean
  std::vector<double> narrow(20000, 1.0);
  for (std::size_t k = 0; k < narrow.size(); ++k) narrow[k] += 0.1 * std::sin(double(k));
  EXPECT_GT(analysis::ks_distance(a, narrow), 0.3);
  EXPECT_EQ(analysis::ks_distance(a, a), 0.0);
}

TEST(Analysis, CoordinationLeavesRattlersOut) {
  // 2D: grains 0-3 in a ring with a wall contact each (3 contacts), grain 4 touches only grain 0.
  const std::vector<std::pair<std::int64_t, std::int64_t>> pairs = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4},
                                                                    {0, -1}, {1, -1}, {2, -1}, {3, -1}};
  const analysis::Coordination z = analysis::coordination(5, pairs, 2);
  EXPECT_DOUBLE_EQ(z.all, 2.0 * 5 / 5);
  EXPECT_EQ(z.rattlers, 1u);
  EXPECT_DOUBLE_EQ(z.without_rattlers, (3.0 + 2 + 2 + 2) / 4);
}

TEST(Analysis, SolidFractionOfAKnownBox) {
  const std::vector<mechanics::Vec3> points = {{0, 0, 0}, {0, 0, 0}, {2, 0, 0}, {0, 4, 0}};
  const std::vector<mechanics::Vec3> normals = {{0, 1, 0}, {1, 0, 0}, {-1, 0, 0}, {0, -1, 0}};
  const std::vector<mechanics::Vec3> positions = {{1, 1, 0}};
  const std::vector<double> radii = {1.0};
  const analysis::Box box = analysis::box_from_walls(points, normals, positions, radii, 2);
  EXPECT_DOUBLE_EQ(analysis::solid_fraction(box, radii, 2), M_PI / 8.0);
}

TEST(Analysis, LineFit) {
  const analysis::LinearFit exact = analysis::fit_line({1, 2, 3, 4}, {3, 5, 7, 9});
  EXPECT_NEAR(exact.slope, 2.0, 1e-12);
  EXPECT_NEAR(exact.intercept, 1.0, 1e-12);
  EXPECT_NEAR(exact.r_squared, 1.0, 1e-12);
  EXPECT_LT(analysis::fit_line({1, 2, 3, 4}, {1, -1, 1, -1}).r_squared, 0.3);
}

TEST(Analysis, AnalyzesARun) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "tpd_analysis_test";
  fs::remove_all(dir);
  coupling::clear_stop_request();
  app::RunOptions run;
  run.case_file = TPD_SOURCE_DIR "/tests/cases/settle_2d_steel_small.toml";
  run.out_dir = dir.string();
  run.quiet = true;
  ASSERT_EQ(app::run_case(run), 0);
  app::AnalyzeOptions a;
  a.run_dir = dir.string();
  a.times = {0.0, 0.1};
  ASSERT_EQ(app::analyze_run(a), 0);
  std::ifstream js(dir / "analysis.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_GT(j["frames"].get<int>(), 3);
  EXPECT_EQ(j["force_distributions"].size(), 2u);
  std::ifstream csv(dir / "analysis.csv");
  std::string header, last, line;
  std::getline(csv, header);
  while (std::getline(csv, line)) last = line;
  EXPECT_NE(header.find("solid_fraction [-]"), std::string::npos);
  // The settled, pressed 2D bed: a dense disc packing, about 4 contacts per non-rattler.
  std::vector<double> v;
  std::stringstream ss(last);
  for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
  EXPECT_GT(v[6], 0.75);
  EXPECT_LT(v[6], 0.91);
  EXPECT_GT(v[4], 3.0);
  EXPECT_LT(v[4], 4.5);
  app::AnalyzeOptions missing;
  missing.run_dir = (dir / "nothing").string();
  EXPECT_EQ(app::analyze_run(missing), 2);
  fs::remove_all(dir);
}

// <Z> over the loaded contacts: f = F/<F> above 1e-2 and F above the mean grain's weight.
TEST(Analysis, LoadedCoordinationLeavesWeakContactsOut) {
  analysis::BedSnapshot s;
  s.dimension = 2;
  s.position = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.radius = {0.5, 0.5, 0.5};
  s.contact_pair = {{0, 1}, {1, 2}, {0, 2}, {0, -1}};
  s.contact_force = {1.0, 0.005, 0.5, 9.0};  // [N]; <F> over the pairs = 0.5017, so 0.005 is below 1e-2 <F>
  s.grain_weight = 0.6;                       // [N]: the 0.5 N contact carries less than a grain's weight
  EXPECT_DOUBLE_EQ(analysis::measure_bed(s).coordination_loaded, 2.0 / 3.0);
  s.grain_weight = 0.0;  // weight unknown: the force-ratio test alone
  EXPECT_DOUBLE_EQ(analysis::measure_bed(s).coordination_loaded, 4.0 / 3.0);
}

// Log-spaced frames of a heat stage (output.frames_per_decade) at t0 + first 10^(k / N), and P(f) at
// fractions of the time to steady state (tpd analyze --fractions).
TEST(Analysis, LogFramesAndFractionsOfTheTimeToSteadyState) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "tpd_analysis_log_frames";
  ASSERT_EQ(run_test_case("column_heat", dir, {"output.frames_per_decade=4", "output.first_frame=1"}), 0);
  const std::vector<double> t = io::read_frame_times((dir / "frames.h5").string());
  ASSERT_GT(t.size(), 12u);  // the start, the heat stage's start, then 4 a decade from 1 s to about 1e4 s
  const double t0 = t[1];
  for (std::size_t k = 2; k + 1 < t.size(); ++k)
    EXPECT_NEAR(t[k] - t0, std::pow(10.0, static_cast<double>(k - 2) / 4.0), 1e-9 * t[k]) << "frame " << k;
  std::ifstream sj(dir / "summary.json");
  const double steady = nlohmann::json::parse(sj)["thermal"]["steady_state_time"].get<double>();
  EXPECT_EQ(t.back(), steady);
  app::AnalyzeOptions a;
  a.run_dir = dir.string();
  a.fractions = {0.0, 0.5, 1.0};
  ASSERT_EQ(app::analyze_run(a), 0);
  std::ifstream js(dir / "analysis.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  ASSERT_EQ(j["force_distributions"].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(j["force_distributions"][k]["requested_time"].get<double>(), a.fractions[k] * (steady - t0), 1e-9 * steady);
  fs::remove_all(dir);
  try {  // a frame grid and log-spaced frames together are refused by key
    io::load_case(TPD_SOURCE_DIR "/tests/cases/column_heat.toml", {"output.frames_per_decade=4", "output.frame_interval=10"});
    ADD_FAILURE() << "frame_interval and frames_per_decade accepted together";
  } catch (const io::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("output.frames_per_decade"), std::string::npos) << e.what();
  }
}

// Observed orders: e = 3 h^2 gives p = 2 between every pair of neighbours; an unknown or zero error
// gives no order.
TEST(ObservedOrder, SlopeOfAPowerLaw) {
  const std::vector<double> h = {0.1, 0.2, 0.4, 0.8};
  std::vector<std::optional<double>> e;
  for (double x : h) e.push_back(3.0 * x * x);
  const auto p = analysis::observed_orders(h, e);
  ASSERT_EQ(p.size(), 3u);
  for (const auto& order : p) {
    ASSERT_TRUE(order.has_value());
    EXPECT_NEAR(*order, 2.0, 1e-12);
  }
  e[1] = std::nullopt;
  e[3] = 0.0;
  const auto q = analysis::observed_orders(h, e);
  EXPECT_FALSE(q[0].has_value());
  EXPECT_FALSE(q[1].has_value());
  EXPECT_FALSE(q[2].has_value());
}

}  // namespace
}  // namespace tpd::test
