// `tpd study` on a real case (tests/cases/column_expansion.toml, six expanding glass grains between fixed
// walls): the macro-step swept against a tight reference gives errors that fall with the step at the
// split's first order; the tables hold one row per run; a second study reuses the runs; bad settings are
// exit 2 before anything runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/study_command.hpp"
#include "coupling/stop_request.hpp"
#include "file_support.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

const char* column_case = TPD_SOURCE_DIR "/tests/cases/column_expansion.toml";

app::StudyOptions macro_step_study(const fs::path& out) {
  app::StudyOptions o;
  o.case_file = column_case;
  o.vary = {"coupling.macro_step=10,5,2.5"};
  o.reference = {"coupling.macro_step=0.3125"};
  o.overrides = {"output.frame_interval=10.0"};
  o.out_dir = out.string();
  o.quiet = true;
  return o;
}

TEST(Study, MacroStepErrorsFallAtFirstOrderAndTheTablesSaySo) {
  const fs::path out = fs::temp_directory_path() / "tpd_study_test";
  fs::remove_all(out);
  coupling::clear_stop_request();
  ASSERT_EQ(app::run_study(macro_step_study(out)), 0);
  std::ifstream in(out / "study.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_EQ(s["runs"].size(), 3u);
  std::vector<double> error;
  for (const auto& r : s["runs"]) {
    EXPECT_EQ(r["status"], "ok");
    EXPECT_GE(r["errors"]["frames_compared"].get<int>(), 5);  // the heat stage at t = 0, 10, 20, 30, 40 s and the pressing
    EXPECT_GT(r["facts"]["wall_time"].get<double>(), 0.0);
    error.push_back(r["errors"]["temperature_max"].get<double>());
  }
  // Lie splitting is first order: halving the macro-step halves the error (to 0.25 in the order: the
  // reference's step is an eighth of the finest run's, so its own error shifts the last ratio by ~0.2).
  for (std::size_t k = 0; k + 1 < error.size(); ++k) {
    const double order = std::log2(error[k] / error[k + 1]);
    EXPECT_NEAR(order, 1.0, 0.25) << "between runs " << k + 1 << " and " << k + 2;
  }
  // The reference has the tight defaults as well as the given step.
  const std::string label = s["reference"]["label"];
  EXPECT_NE(label.find("conduction.rtol=1e-9"), std::string::npos);
  EXPECT_NE(label.find("coupling.macro_step=0.3125"), std::string::npos);
  // A header and four rows (the reference first), and the figure.
  const std::string csv = text_of(out / "study.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_EQ(csv.rfind("run,key,value,settings,status,wall_time [s],temperature_max_error [K]", 0), 0u);
  const std::string md = text_of(out / "study.md");
  EXPECT_NE(md.find("| coupling.macro_step=2.5 | ok |"), std::string::npos);
  EXPECT_NE(md.find("| coupling.macro_step | 2.5 -> 5 | 1."), std::string::npos) << md;  // observed order 1.0x
  const std::string png = text_of(out / "study.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");

  // The same study again: every run is reused, the errors are the same.
  ASSERT_EQ(app::run_study(macro_step_study(out)), 0);
  std::ifstream again_in(out / "study.json");
  const nlohmann::json again = nlohmann::json::parse(again_in);
  EXPECT_EQ(again["reference"]["status"], "reused");
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(again["runs"][k]["status"], "reused");
    EXPECT_EQ(again["runs"][k]["errors"]["temperature_max"].get<double>(), error[k]);
  }
}

TEST(Study, BadSettingsAreExit2AndRunNothing) {
  const fs::path out = fs::temp_directory_path() / "tpd_study_bad";
  fs::remove_all(out);
  app::StudyOptions o = macro_step_study(out);
  o.vary = {"coupling.macro_step=10,-1"};  // the case rejects a negative step
  EXPECT_EQ(app::run_study(o), 2);
  o.vary = {"coupling.macro_step"};  // no values
  EXPECT_EQ(app::run_study(o), 2);
  o.vary = {"coupling.macro_step=10"};
  o.reference = {"conduction.rtol"};  // no value
  EXPECT_EQ(app::run_study(o), 2);
  o.reference = {};
  o.vary = {"conduction.integrator=\"rk45\""};  // not an integrator
  EXPECT_EQ(app::run_study(o), 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace tpd::test
