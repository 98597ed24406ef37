// Checkpoints and `tpd run --resume`: a small 3D cycling run (settle, then hot and cold phases with
// expansion, friction and gravity) is stopped at a checkpoint drawn at random, in the settle or in a
// heat stage, then resumed; its series.csv, cycles.csv and every frame of frames.h5 equal those of the
// run that was never stopped, bit for bit. A finished run resumed with more repetitions of its cycle equals
// the longer run. Also: a folder without a checkpoint, or fewer repetitions, is an exit-2 error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "app/run_command.hpp"
#include "file_support.hpp"
#include "coupling/stop_request.hpp"
#include "io/frames_reader.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

app::RunOptions small_cycling(const fs::path& out) {
  app::RunOptions o;
  o.case_file = TPD_SOURCE_DIR "/tests/cases/cycling_3d_glass_small.toml";
  o.out_dir = out.string();
  o.quiet = true;
  o.force = true;
  o.overrides = {"particles.count=100", "stages.0.min_time=0.02", "stages.0.max_time=0.03", "stages.1.count=2", "stages.1.max_time=300",
                 "stages.1.check_interval=100", "output.series_interval=100"};
  return o;
}

// The reference run, made once.
const fs::path& reference(double checkpoint_seconds) {
  static std::map<double, fs::path> made;
  auto it = made.find(checkpoint_seconds);
  if (it != made.end()) return it->second;
  const fs::path out = fs::temp_directory_path() / ("tpd_resume_reference_" + std::to_string(checkpoint_seconds > 0));
  app::RunOptions o = small_cycling(out);
  o.checkpoint_seconds = checkpoint_seconds;
  coupling::clear_stop_request();
  EXPECT_EQ(app::run_case(o), 0);
  return made.emplace(checkpoint_seconds, out).first->second;
}

bool same(const std::vector<mechanics::Vec3>& a, const std::vector<mechanics::Vec3>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z) return false;
  return true;
}

void expect_same_run(const fs::path& a, const fs::path& b) {
  EXPECT_EQ(text_of(a / "series.csv"), text_of(b / "series.csv"));
  EXPECT_EQ(text_of(a / "cycles.csv"), text_of(b / "cycles.csv"));
  const io::Frame last_a = io::read_frame((a / "frames.h5").string(), -1);
  const io::Frame last_b = io::read_frame((b / "frames.h5").string(), -1);
  ASSERT_EQ(last_a.frame_count, last_b.frame_count);
  for (long k = 0; k < last_a.frame_count; ++k) {
    const io::Frame fa = io::read_frame((a / "frames.h5").string(), k);
    const io::Frame fb = io::read_frame((b / "frames.h5").string(), k);
    EXPECT_EQ(fa.time, fb.time) << "frame " << k;
    EXPECT_TRUE(same(fa.position, fb.position)) << "frame " << k;
    EXPECT_TRUE(fa.radius == fb.radius) << "frame " << k;
    EXPECT_TRUE(fa.temperature == fb.temperature) << "frame " << k;
    EXPECT_TRUE(fa.contact_pair == fb.contact_pair) << "frame " << k;
    EXPECT_TRUE(fa.contact_force == fb.contact_force) << "frame " << k;
  }
  std::ifstream ja(a / "summary.json"), jb(b / "summary.json");
  const nlohmann::json sa = nlohmann::json::parse(ja), sb = nlohmann::json::parse(jb);
  EXPECT_EQ(sa["simulated_time"], sb["simulated_time"]);
  EXPECT_EQ(sa["steps"], sb["steps"]);
  EXPECT_EQ(sa["stages"].size(), sb["stages"].size());
  EXPECT_EQ(sa["thermal"]["temperature"], sb["thermal"]["temperature"]);
  EXPECT_EQ(sa["coupling"]["macro_steps"], sb["coupling"]["macro_steps"]);
  // The counters cover the whole run, not the resumed segment alone.
  EXPECT_EQ(sa["coupling"]["thermal_steps"], sb["coupling"]["thermal_steps"]);
  for (const char* key : {"steps", "rhs_evaluations", "linear_setups", "error_test_failures"})
    EXPECT_EQ(sa["thermal"]["solver"][key], sb["thermal"]["solver"][key]) << key;
  // The resumed integrator's first start is its initialisation, not a restart: one fewer at most.
  EXPECT_NEAR(sa["thermal"]["solver"]["restarts"].get<double>(), sb["thermal"]["solver"]["restarts"].get<double>(), 1.0);
  for (std::size_t k = 0; k < sa["stages"].size() && k < sb["stages"].size(); ++k)
    EXPECT_EQ(sa["stages"][k]["steps"], sb["stages"][k]["steps"]) << "stage " << k;
  EXPECT_EQ(sb["status"], "done");
  EXPECT_FALSE(sa["resumed"].get<bool>());
  EXPECT_TRUE(sb["resumed"].get<bool>());
}

// Stops the run at its n-th checkpoint, resumes it, and compares with the reference.
void stop_and_resume(long n, double checkpoint_seconds, const std::string& tag) {
  const fs::path out = fs::temp_directory_path() / ("tpd_resume_" + tag);
  app::RunOptions o = small_cycling(out);
  o.checkpoint_seconds = checkpoint_seconds;
  o.stop_after_checkpoints = n;
  coupling::clear_stop_request();
  ASSERT_EQ(app::run_case(o), 130) << "checkpoint " << n;
  coupling::clear_stop_request();
  {
    std::ifstream js(out / "summary.json");
    EXPECT_TRUE(nlohmann::json::parse(js)["interrupted"].get<bool>());
  }
  app::RunOptions again;
  again.resume_dir = out.string();
  again.quiet = true;
  again.checkpoint_seconds = checkpoint_seconds;
  ASSERT_EQ(app::run_case(again), 0);
  expect_same_run(reference(checkpoint_seconds), out);
  // A finished run is left as it is.
  const auto written = fs::last_write_time(out / "summary.json");
  EXPECT_EQ(app::run_case(again), 0);
  EXPECT_EQ(fs::last_write_time(out / "summary.json"), written);
  fs::remove_all(out);
}

TEST(Resume, FromTheMiddleOfTheSettle) {
  // Checkpoints at every check of the settle (every 100 steps; it has more than 1000 of them).
  std::mt19937 rng(8);
  const long n = std::uniform_int_distribution<long>(10, 400)(rng);
  SCOPED_TRACE("stopped at checkpoint " + std::to_string(n));
  stop_and_resume(n, 0.0, "settle");
}

TEST(Resume, FromTheMiddleOfAHeatStage) {
  // The settle writes one checkpoint (its end); then one at every check of the phases (100 s) and
  // at the end of each.
  std::mt19937 rng(2007);
  const long n = std::uniform_int_distribution<long>(2, 7)(rng);
  SCOPED_TRACE("stopped at checkpoint " + std::to_string(n));
  stop_and_resume(n, 1e9, "heat");
}

TEST(Resume, AFinishedRunRepeatsItsBlockMoreOften) {
  // One cycle, finished; resumed with `--set stages.1.count=2` it runs the second cycle and equals the
  // two-cycle run that was never stopped, bit for bit.
  const fs::path out = fs::temp_directory_path() / "tpd_resume_more";
  app::RunOptions o = small_cycling(out);
  o.overrides.push_back("stages.1.count=1");
  o.checkpoint_seconds = 1e9;
  coupling::clear_stop_request();
  ASSERT_EQ(app::run_case(o), 0);
  app::RunOptions again;
  again.resume_dir = out.string();
  again.quiet = true;
  again.checkpoint_seconds = 1e9;
  // Without more repetitions a finished run is left as it is.
  const auto written = fs::last_write_time(out / "summary.json");
  EXPECT_EQ(app::run_case(again), 0);
  EXPECT_EQ(fs::last_write_time(out / "summary.json"), written);
  again.overrides = {"stages.1.count=2"};
  ASSERT_EQ(app::run_case(again), 0);
  expect_same_run(reference(1e9), out);
  // Fewer repetitions than the run has done: an exit-2 error that names the key, and nothing is touched.
  const auto finished = fs::last_write_time(out / "summary.json");
  again.overrides = {"stages.1.count=1"};
  testing::internal::CaptureStderr();
  EXPECT_EQ(app::run_case(again), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("stages.1.count=1"), std::string::npos) << err;
  EXPECT_NE(err.find("not less"), std::string::npos) << err;
  EXPECT_EQ(fs::last_write_time(out / "summary.json"), finished);
  // A run that diverged is not taken further: it would repeat the divergence from its last checkpoint.
  {
    std::ifstream js(out / "summary.json");
    nlohmann::json j = nlohmann::json::parse(js);
    j["status"] = "diverged";
    std::ofstream(out / "summary.json") << j.dump();
  }
  again.overrides = {"stages.1.count=3"};
  testing::internal::CaptureStderr();
  EXPECT_EQ(app::run_case(again), 2);
  const std::string diverged = testing::internal::GetCapturedStderr();
  EXPECT_NE(diverged.find("diverged"), std::string::npos) << diverged;
  fs::remove_all(out);
}

TEST(Resume, AFolderWithoutACheckpointIsAnError) {
  const fs::path out = fs::temp_directory_path() / "tpd_resume_missing";
  fs::remove_all(out);
  fs::create_directories(out);
  app::RunOptions o;
  o.resume_dir = out.string();
  o.quiet = true;
  testing::internal::CaptureStderr();
  EXPECT_EQ(app::run_case(o), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  // What happened and what to do (a SIGKILL before the first checkpoint leaves such a folder).
  EXPECT_NE(err.find("stopped before its first checkpoint"), std::string::npos) << err;
  EXPECT_NE(err.find("--force"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace tpd::test
