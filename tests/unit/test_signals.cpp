// Real signals on a real run (a forked child running `tpd run`): SIGTERM and SIGINT stop it at the next
// check with exit code 130, summary.json saying "interrupted" and every file closed and readable; after
// SIGKILL (no chance to clean up) frames.h5 still reads up to its last flushed frame and series.csv up
// to its last row, and `tpd run --resume` goes on from the last checkpoint to the same end.
#include <gtest/gtest.h>

#include <fcntl.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/run_command.hpp"
#include "file_support.hpp"
#include "io/frames_reader.hpp"
#include "io/series_reader.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

std::size_t line_count(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

app::RunOptions settle_run(const fs::path& out, double duration) {
  app::RunOptions o;
  o.case_file = TPD_SOURCE_DIR "/tests/cases/settle_2d_steel_small.toml";
  o.out_dir = out.string();
  o.quiet = true;
  o.checkpoint_seconds = 0.0;  // a checkpoint at every check
  const std::string t = std::to_string(duration);
  o.overrides = {"stages.0.max_time=" + t, "stages.0.min_time=" + t, "output.frame_interval=0.002",
                 "output.series_interval=0.0005"};
  return o;
}

// Starts a settle in a child process and returns its pid once it has written `rows` series rows.
pid_t start_run(const fs::path& out, std::size_t rows, double duration = 100.0) {
  fs::remove_all(out);
  const pid_t pid = fork();
  if (pid == 0) {
    // The child's stderr into a file beside the run folder, for what it says on receipt of a signal.
    const int fd = open((out.string() + ".stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) dup2(fd, 2);
    _exit(app::run_case(settle_run(out, duration)));
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  while (line_count(out / "series.csv") < rows + 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return pid;
}

int wait_for(pid_t pid, int& signal_number) {
  int status = 0;
  waitpid(pid, &status, 0);
  signal_number = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class Signals : public ::testing::TestWithParam<int> {};

TEST_P(Signals, StopTheRunCleanly) {
  const int sig = GetParam();
  const fs::path out = fs::temp_directory_path() / ("tpd_signal_test_" + std::to_string(sig));
  const pid_t pid = start_run(out, 10);
  ASSERT_GT(pid, 0);
  ASSERT_EQ(kill(pid, sig), 0);
  int by_signal = 0;
  EXPECT_EQ(wait_for(pid, by_signal), 130);
  EXPECT_EQ(by_signal, 0);
  std::ifstream js(out / "summary.json");
  ASSERT_TRUE(js.good());
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_TRUE(j["interrupted"].get<bool>());
  EXPECT_EQ(j["status"], "interrupted");
  // It said so when the signal came.
  EXPECT_NE(text_of(out.string() + ".stderr").find("stopping at the next check"), std::string::npos);
  EXPECT_LT(j["simulated_time"].get<double>(), 100.0);
  // The last frame is the moment it stopped; the series ends there too.
  const io::Frame last = io::read_frame((out / "frames.h5").string(), -1);
  EXPECT_NEAR(last.time, j["simulated_time"].get<double>(), 1e-12);
  EXPECT_EQ(last.position.size(), 100u);  // the case's grains
  const io::SeriesTable s = io::read_series((out / "series.csv").string());
  EXPECT_GE(s.columns.at(0).size(), 10u);
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(TermIntAndHup, Signals, ::testing::Values(SIGTERM, SIGINT, SIGHUP));

// Killed at several moments (a kill can land inside a frame's write): the file always reads.
class Sigkill : public ::testing::TestWithParam<std::size_t> {};

TEST_P(Sigkill, TheFilesReadUpToTheirLastFlush) {
  const std::size_t rows = GetParam();
  const fs::path out = fs::temp_directory_path() / ("tpd_signal_test_kill_" + std::to_string(rows));
  const pid_t pid = start_run(out, rows);
  ASSERT_GT(pid, 0);
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int by_signal = 0;
  wait_for(pid, by_signal);
  EXPECT_EQ(by_signal, SIGKILL);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  const io::Frame last = io::read_frame((out / "frames.h5").string(), -1);
  EXPECT_GE(last.frame_count, static_cast<long>(rows / 4));  // a frame every 4 rows
  EXPECT_EQ(last.position.size(), 100u);
  const io::SeriesTable s = io::read_series((out / "series.csv").string());
  EXPECT_GE(s.columns.at(0).size(), rows);
  const auto& t = s.column("time [s]");
  for (std::size_t k = 1; k < t.size(); ++k) EXPECT_GT(t[k], t[k - 1]);
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(AtSeveralMoments, Sigkill, ::testing::Values(9, 14, 23, 31, 42));

// After SIGKILL the run goes on from its last checkpoint and ends as the run that was never killed.
TEST(Sigkill, ThenResumeEndsAsTheUninterruptedRun) {
  const double duration = 0.03;  // [s] of settling, then the case's press stage
  const fs::path reference = fs::temp_directory_path() / "tpd_signal_test_reference";
  fs::remove_all(reference);
  ASSERT_EQ(app::run_case(settle_run(reference, duration)), 0);
  const fs::path out = fs::temp_directory_path() / "tpd_signal_test_kill_resume";
  const pid_t pid = start_run(out, 20, duration);
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int by_signal = 0;
  wait_for(pid, by_signal);
  ASSERT_EQ(by_signal, SIGKILL);
  ASSERT_TRUE(fs::exists(out / "checkpoint.h5"));
  app::RunOptions again;
  again.resume_dir = out.string();
  again.quiet = true;
  again.checkpoint_seconds = 0.0;
  ASSERT_EQ(app::run_case(again), 0);
  EXPECT_EQ(text_of(out / "series.csv"), text_of(reference / "series.csv"));
  const io::Frame a = io::read_frame((out / "frames.h5").string(), -1);
  const io::Frame b = io::read_frame((reference / "frames.h5").string(), -1);
  EXPECT_EQ(a.frame_count, b.frame_count);
  EXPECT_EQ(a.time, b.time);
  ASSERT_EQ(a.position.size(), b.position.size());
  for (std::size_t i = 0; i < a.position.size(); ++i) {
    EXPECT_EQ(a.position[i].x, b.position[i].x);
    EXPECT_EQ(a.position[i].y, b.position[i].y);
  }
  fs::remove_all(out);
  fs::remove_all(reference);
}

}  // namespace
}  // namespace tpd::test
