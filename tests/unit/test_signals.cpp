// Real signals on a real run (a forked child running `tpd run`): SIGTERM and SIGINT stop it at the next
// check with exit code 130, summary.json saying "interrupted" and every file closed and readable; after
// SIGKILL (no chance to clean up) frames.h5 still reads up to its last flushed frame and series.csv up
// to its last row.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "app/run_command.hpp"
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

// Starts a long settle in a child process and returns its pid once it has written `rows` series rows.
pid_t start_run(const fs::path& out, std::size_t rows) {
  fs::remove_all(out);
  const pid_t pid = fork();
  if (pid == 0) {
    app::RunOptions o;
    o.case_file = TPD_SOURCE_DIR "/tests/cases/settle_2d_steel_small.toml";
    o.out_dir = out.string();
    o.quiet = true;
    o.overrides = {"stages.0.max_time=100", "stages.0.min_time=100", "output.frame_interval=0.002",
                   "output.series_interval=0.0005"};
    _exit(app::run_case(o));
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
  EXPECT_LT(j["simulated_time"].get<double>(), 100.0);
  // The last frame is the moment it stopped; the series ends there too.
  const io::Frame last = io::read_frame((out / "frames.h5").string(), -1);
  EXPECT_NEAR(last.time, j["simulated_time"].get<double>(), 1e-12);
  EXPECT_EQ(last.position.size(), 100u);  // the case's grains
  const io::SeriesTable s = io::read_series((out / "series.csv").string());
  EXPECT_GE(s.columns.at(0).size(), 10u);
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(TermAndInt, Signals, ::testing::Values(SIGTERM, SIGINT));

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

}  // namespace
}  // namespace tpd::test
