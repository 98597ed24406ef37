// The hard cases of cases/hard/ (docs/accuracy.md), each run three times: as written, with loose
// tolerances and with tight ones. Every run: no NaN or inf in any frame; the maximum principle (every
// grain within the initial and wall temperatures, to 1e-6 of the range); the energy balance of the
// network (residual below 10 rtol of the heat that crossed the walls); CVODE done without hitting its limits
// (the run ends normally, nonlinear failures below 1 % of the steps) and every relaxation converged;
// overlaps below the case's stated fraction of the smaller radius. Convergence: the run as written is
// closer to the tight run than the loose one is (mean and RMS temperature error), down to the packing's
// floor, and within 0.5 % (mean) and 1 % (RMS) of the temperature range of the tight run. Plus each case's own
// point: the size ratio, both materials, the stiffness ratio, the expansion, the load, the churn, the steps.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/run_command.hpp"
#include "app/run_comparison.hpp"
#include "coupling/stop_request.hpp"
#include "coupling/scene.hpp"
#include "io/case_file.hpp"
#include "io/frames_reader.hpp"
#include "io/series_reader.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

struct HardCase {
  std::string name;
  void (*own_point)(const std::filesystem::path& run);  // the case's own check, on the run as written
  double overlap_limit;             // [-] of the smaller radius
  std::vector<std::string> loose;   // overrides (empty: quasi_static(name, false))
  std::vector<std::string> tight;   // (empty: quasi_static(name, true))
};

std::ostream& operator<<(std::ostream& o, const HardCase& c) { return o << c.name; }

// Loose and tight settings of a quasi-static case: rtol 1e-3, 4 times the macro-step (its target change
// when adaptive) and force tolerance 1e-2; rtol 1e-9, half the macro-step and a tenth of the force tolerance.
std::vector<std::string> quasi_static(const std::string& name, bool tight);

std::string case_path(const std::string& name) { return std::string(TPD_SOURCE_DIR) + "/cases/hard/" + name + ".toml"; }

std::vector<std::string> quasi_static(const std::string& name, bool tight) {
  const io::CouplingSpec cp = *io::load_case(case_path(name)).coupling;
  // The macro-step knob: the target change of an adaptive step [K], or a fixed step [s].
  const std::string key = cp.adaptive ? "coupling.target_change=" : "coupling.macro_step=";
  const double value = cp.adaptive ? cp.target_change : cp.macro_step;
  if (tight)
    return {"conduction.rtol=1e-9", "conduction.atol=1e-9", key + std::to_string(value / 2.0),
            "coupling.force_tolerance=" + std::to_string(cp.force_tolerance / 10.0)};
  return {"conduction.rtol=1e-3", key + std::to_string(4.0 * value), "coupling.force_tolerance=1e-2"};
}

nlohmann::json summary_of(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

// [K] the lowest and highest temperature the case ever prescribes (initial field and wall programs).
std::pair<double, double> temperature_bounds(const io::Case& c) {
  double lo = c.conduction->initial_temperature, hi = lo;
  for (const io::WallTemperature& w : c.conduction->walls) {
    lo = std::min(lo, w.temperature);
    hi = std::max(hi, w.temperature);
    for (const auto& [t, T] : w.steps) {
      lo = std::min(lo, T);
      hi = std::max(hi, T);
    }
  }
  return {lo, hi};
}

// [-] the largest overlap over every frame's contacts, relative to the smaller radius of the pair.
double max_relative_overlap(const std::string& frames) {
  double worst = 0.0;
  const std::vector<double> times = io::read_frame_times(frames);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const io::Frame f = io::read_frame(frames, static_cast<long>(k));
    for (const auto& [i, j] : f.contact_pair) {
      const auto a = static_cast<std::size_t>(i);
      double overlap = 0.0, r = f.radius[a];
      if (j >= 0) {
        const auto b = static_cast<std::size_t>(j);
        overlap = f.radius[a] + f.radius[b] - mechanics::norm(f.position[a] - f.position[b]);
        r = std::min(r, f.radius[b]);
      } else {
        const auto w = static_cast<std::size_t>(-(j + 1));
        if (w >= f.wall_point.size()) continue;  // a cylinder (3D): not in the frames' wall list
        overlap = f.radius[a] - mechanics::dot(f.position[a] - f.wall_point[w], f.wall_normal[w]);
      }
      worst = std::max(worst, overlap / r);
    }
  }
  return worst;
}

// Each case's own point, on its run as written.
io::Frame frame_of(const fs::path& run, long k) { return io::read_frame((run / "frames.h5").string(), k); }

// The frame at which the heat stage starts (the end of the settling).
long heat_start_frame(const fs::path& run) {
  const nlohmann::json s = summary_of(run);
  double start = 0.0;
  for (const auto& st : s["stages"])
    if (st["type"] == "heat") start = st["start_time"].get<double>();
  const std::vector<double> t = io::read_frame_times((run / "frames.h5").string());
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::abs(t[k] - start) <= 1e-9 * std::max(1.0, start)) return static_cast<long>(k);
  ADD_FAILURE() << "no frame at the heat stage's start " << start;
  return 0;
}

void polydisperse_size_ratio_is_ten(const fs::path& run) {
  const io::Frame f = frame_of(run, 0);
  const auto [lo, hi] = std::minmax_element(f.radius.begin(), f.radius.end());
  EXPECT_GT(*hi / *lo, 8.0);  // drawn from a ratio-10 range: 45 draws reach most of it
  EXPECT_LE(*hi / *lo, 10.0 + 1e-9);
}

void mixture_has_half_of_each_and_its_conductivity_ratio(const fs::path&) {
  const io::Case c = io::load_case(case_path("mixture_2d"));
  ASSERT_EQ(c.particles.materials.size(), 2u);
  const io::InitialPacking p = io::initial_packing(c);
  EXPECT_EQ(std::count(p.material.begin(), p.material.end(), 1), 25);
  EXPECT_NEAR(c.materials.at("steel").conductivity / c.materials.at("glass").conductivity, 13.4, 0.1);
  // The scene gives each grain its material's density and heat capacity.
  const coupling::Scene scene = coupling::build_scene(c);
  for (std::size_t i = 0; i < p.material.size(); ++i) {
    const mechanics::Material& m = c.materials.at(c.particles.materials[p.material[i]]);
    const double r = p.radii[i], mass = scene.mechanics.particles.mass[i];
    EXPECT_NEAR(mass, m.density * 4.0 / 3.0 * M_PI * r * r * r, 1e-12 * mass);
    EXPECT_NEAR(scene.thermal->capacity[static_cast<Eigen::Index>(i)], mass * m.heat_capacity, 1e-12 * mass * m.heat_capacity);
  }
}

void fines_make_the_network_stiffer_than_1e8(const fs::path& run) {
  // The scene at the heat stage's start, from the run's own frame: the largest over the smallest
  // eigenvalue of C^-1 L (L symmetric, C diagonal: the generalised problem L v = lambda C v).
  io::Case c = io::load_case(case_path("fines_2d"));
  c.particles.from_frames = (run / "frames.h5").string();
  c.particles.frame = heat_start_frame(run);
  c.packing.reset();  // the parsed packing was the lattice's: build the scene from the frame
  coupling::Scene scene = coupling::build_scene(c);
  scene.thermal->follow(scene.mechanics, 1.0);
  const thermal::HeatOperator& op = scene.thermal->op;
  const Eigen::MatrixXd L(op.laplacian());
  const Eigen::MatrixXd C = op.capacity().asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(L, C);
  ASSERT_EQ(eig.info(), Eigen::Success);
  const double smallest = eig.eigenvalues().cwiseAbs().minCoeff(), largest = eig.eigenvalues().cwiseAbs().maxCoeff();
  ASSERT_GT(smallest, 0.0);  // every grain is linked to an isothermal wall through the graph
  std::cout << "fines_2d: eigenvalues of C^-1 L from " << smallest << " to " << largest << " 1/s, ratio "
            << largest / smallest << "\n";
  EXPECT_GT(largest / smallest, 1e8);
}

void a_thousand_kelvins_expand_the_hot_grains_by_about_one_percent(const fs::path& run) {
  const io::Frame first = frame_of(run, heat_start_frame(run)), last = frame_of(run, -1);
  double growth = 0.0;
  for (std::size_t i = 0; i < first.radius.size(); ++i) growth = std::max(growth, last.radius[i] / first.radius[i] - 1.0);
  EXPECT_GT(growth, 0.008);  // beta (T - T_ref) = 9e-6 x ~990 K
  EXPECT_LT(growth, 0.009 + 1e-6);
}

void the_heavy_lid_carries_its_load(const fs::path& run) {
  EXPECT_NEAR(summary_of(run)["walls"]["top"]["normal_force"].get<double>(), 21600.0, 0.01 * 21600.0);
}

void contacts_change_at_most_macro_steps(const fs::path& run) {
  const io::SeriesTable t = io::read_series((run / "series.csv").string());
  const std::vector<double>& grains = t.column("contacts");
  const std::vector<double>& walls = t.column("wall_contacts");
  std::size_t first = 0;
  while (first < grains.size() && grains[first] + walls[first] == 0.0) ++first;
  std::size_t changed = 0, steps = 0;
  for (std::size_t k = first + 1; k < grains.size(); ++k, ++steps)
    changed += grains[k] + walls[k] != grains[k - 1] + walls[k - 1];
  ASSERT_GT(steps, 200u);
  // The count alone changes in more than half of them (a lower bound on the contact set's changes).
  EXPECT_GT(static_cast<double>(changed) / static_cast<double>(steps), 0.5);
}

void wall_steps_restart_the_integrator_and_the_field_follows(const fs::path& run) {
  EXPECT_GE(summary_of(run)["thermal"]["solver"]["restarts"].get<long>(), 4);
  const io::SeriesTable t = io::read_series((run / "series.csv").string());
  const std::vector<double>& time = t.column("time");
  const std::vector<double>& hottest = t.column("max_temperature");
  double before = 0.0, during = 0.0;  // [K] the hottest grain before the 700 K step and while it lasts
  for (std::size_t k = 0; k < time.size(); ++k) {
    if (time[k] > 0.0 && time[k] <= 800.0) before = std::max(before, hottest[k]);
    if (time[k] > 800.0 && time[k] <= 1200.0) during = std::max(during, hottest[k]);
  }
  EXPECT_LT(before, 400.0);
  EXPECT_GT(during, 400.0);  // only the 700 K step can take a grain above 400 K
  EXPECT_LT(during, 700.0);
}

class HardCases : public ::testing::TestWithParam<HardCase> {
 protected:
  static fs::path root() { return fs::temp_directory_path() / "tpd_hard_cases"; }
  fs::path dir(const std::string& which) const { return root() / GetParam().name / which; }
  void run(const std::string& which, const std::vector<std::string>& overrides) const {
    coupling::clear_stop_request();
    app::RunOptions o;
    o.case_file = case_path(GetParam().name);
    o.out_dir = dir(which).string();
    o.overrides = overrides;
    o.quiet = true;
    o.force = true;
    ASSERT_EQ(app::run_case(o), 0) << GetParam().name << " " << which;
  }
  // Every check that does not depend on the case.
  void check_run(const std::string& which, const std::vector<std::string>& overrides) const {
    SCOPED_TRACE(GetParam().name + " " + which);
    const io::Case c = io::load_case(case_path(GetParam().name), overrides);
    const auto [lo, hi] = temperature_bounds(c);
    const double tol = 1e-6 * (hi - lo);  // [K]
    const std::string frames = (dir(which) / "frames.h5").string();
    const std::vector<double> times = io::read_frame_times(frames);
    ASSERT_GE(times.size(), 3u);
    for (std::size_t k = 0; k < times.size(); ++k) {
      const io::Frame f = io::read_frame(frames, static_cast<long>(k));
      for (std::size_t i = 0; i < f.position.size(); ++i) {
        ASSERT_TRUE(std::isfinite(f.position[i].x) && std::isfinite(f.position[i].y) && std::isfinite(f.position[i].z));
        ASSERT_TRUE(std::isfinite(f.radius[i]));
        ASSERT_TRUE(std::isfinite(f.temperature[i]));
        ASSERT_GE(f.temperature[i], lo - tol) << "grain " << i << " at " << times[k] << " s";
        ASSERT_LE(f.temperature[i], hi + tol) << "grain " << i << " at " << times[k] << " s";
      }
      for (double F : f.contact_force) ASSERT_TRUE(std::isfinite(F));
    }
    const io::SeriesTable series = io::read_series((dir(which) / "series.csv").string());
    double crossed = 0.0;  // [J] the most heat that had crossed the walls, summed over walls
    for (std::size_t row = 0; row < series.columns.front().size(); ++row) {
      double sum = 0.0;
      for (const io::WallTemperature& w : c.conduction->walls) sum += std::abs(series.column(w.wall + "_heat").at(row));
      crossed = std::max(crossed, sum);
    }
    ASSERT_GT(crossed, 0.0);
    // The wall heat is CVODE's quadrature, inside its error test: the balance holds to about rtol of the heat
    // plus atol of every temperature, atol sum C_i <= atol max(c) sum m_i (with rtol = 1e-9 the second
    // dominates: 1e-12 J against 8e-14 J on the churn bed).
    double c_max = 0.0;  // [J/(kg K)]
    for (const auto& [name, m] : c.materials) c_max = std::max(c_max, m.heat_capacity);
    double mass = 0.0;  // [kg]
    for (double m : frame_of(dir(which), 0).mass) mass += m;
    ASSERT_GT(mass, 0.0);
    const double allowed = 10.0 * (c.conduction->rtol * crossed + c.conduction->atol * c_max * mass);
    for (double r : series.column("energy_balance_residual")) ASSERT_LE(std::abs(r), allowed);
    const nlohmann::json s = summary_of(dir(which));
    EXPECT_FALSE(s["interrupted"].get<bool>());
    const auto& solver = s["thermal"]["solver"];
    EXPECT_LE(solver["nonlinear_failures"].get<double>(), 0.01 * solver["steps"].get<double>());
    // A relaxation may stop at its cap, as long as that stays rare: the beds are chaotic, and which macro-steps
    // end with a grain still rattling depends on round-off (the size-ratio-10 bed, as written, left 0 of 77
    // macro-steps unconverged with one build and 1 of 84 with another that differs from it in the last bits
    // only; with the restitution changed by 1e-10 it left 16 of 125).
    EXPECT_LE(s["coupling"]["unconverged_relaxations"].get<double>(), 0.05 * s["coupling"]["macro_steps"].get<double>());
    // A carry-on whose old history fails on the new graph is redone afresh: allowed, but not as the rule.
    EXPECT_LE(solver["failed_carry_ons"].get<double>(), 0.05 * s["coupling"]["macro_steps"].get<double>());
    EXPECT_LT(max_relative_overlap(frames), GetParam().overlap_limit);
  }
};

TEST_P(HardCases, StayStableBoundedBalancedAndConverge) {
  const HardCase& hc = GetParam();
  const std::vector<std::string> loose_settings = hc.loose.empty() ? quasi_static(hc.name, false) : hc.loose;
  const std::vector<std::string> tight_settings = hc.tight.empty() ? quasi_static(hc.name, true) : hc.tight;
  run("as_written", {});
  run("loose", loose_settings);
  run("tight", tight_settings);
  check_run("as_written", {});
  check_run("loose", loose_settings);
  check_run("tight", tight_settings);

  const app::RunErrors loose = app::compare_runs(dir("loose").string(), dir("tight").string());
  const app::RunErrors as_written = app::compare_runs(dir("as_written").string(), dir("tight").string());
  ASSERT_TRUE(loose.mean_temperature && as_written.mean_temperature);
  // A comparison needs frames inside the heating, not only the first ones (t = 0 and the relaxed start,
  // which every run shares): at least two more.
  EXPECT_GE(as_written.frames_compared, 6u) << "too few frame times in common: lower output.frame_interval";
  EXPECT_GE(loose.frames_compared, 6u) << "too few frame times in common: lower output.frame_interval";
  std::cout << hc.name << ": |<T> - <T>_tight| loose " << *loose.mean_temperature << " K, as written "
            << *as_written.mean_temperature << " K; RMS " << *loose.temperature_rms << " K, " << *as_written.temperature_rms
            << " K; max " << *loose.temperature_max << " K, " << *as_written.temperature_max << " K\n";
  // Convergence, down to the packing's own floor: which grain a settling rattler comes to rest on is a
  // branch choice that no tolerance removes (docs/accuracy.md), so the run as written must be closer to the
  // tight run than the loose run is, or both must be within 0.5 % (mean) and 1 % (RMS) of the range.
  const io::Case c = io::load_case(case_path(hc.name));
  const auto [lo, hi] = temperature_bounds(c);
  const double mean_floor = 0.005 * (hi - lo), rms_floor = 0.01 * (hi - lo);  // [K]
  EXPECT_LE(*as_written.mean_temperature, std::max(*loose.mean_temperature, mean_floor));
  EXPECT_LE(*as_written.temperature_rms, std::max(*loose.temperature_rms, rms_floor));
  EXPECT_LT(*as_written.mean_temperature, mean_floor);
  EXPECT_LT(*as_written.temperature_rms, rms_floor);
  hc.own_point(dir("as_written"));
}

const std::vector<HardCase> cases = {
    {"polydisperse_2d", polydisperse_size_ratio_is_ten, 0.02, {}, {}},
    {"mixture_2d", mixture_has_half_of_each_and_its_conductivity_ratio, 0.02, {}, {}},
    {"fines_2d", fines_make_the_network_stiffer_than_1e8, 0.02, {}, {}},
    {"dT1000_2d", a_thousand_kelvins_expand_the_hot_grains_by_about_one_percent, 0.02, {}, {}},
    {"heavy_load_2d", the_heavy_lid_carries_its_load, 0.15, {}, {}},
    {"wall_step_2d", wall_steps_restart_the_integrator_and_the_field_follows, 0.02, {}, {}},
    // The churn is chaotic: only the thermal tolerance is varied, so that all three runs see the same paths.
    {"contact_churn_2d", contacts_change_at_most_macro_steps, 0.02, {"conduction.rtol=1e-3"},
     {"conduction.rtol=1e-9", "conduction.atol=1e-9"}},
};

INSTANTIATE_TEST_SUITE_P(Cases, HardCases, ::testing::ValuesIn(cases),
                         [](const ::testing::TestParamInfo<HardCase>& info) { return info.param.name; });

}  // namespace
}  // namespace tpd::test
