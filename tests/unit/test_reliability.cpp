// Hostile and careless input (issue 21): a run never ends "done" on a broken state (coincident grains, a
// lid driven through the bed: exit 3, summary.json "diverged"), damaged or edited frames files and
// checkpoints are refused with the file and what is wrong (exit 2, never a crash), a resumed run refuses a
// from_frames file that changed, a full disk is a clean exit 2 with no temporary file left
// (test_bad_arguments: names, grain counts, other subcommands' arguments, folders and FIFOs as cases).
#include <gtest/gtest.h>

#include "io/h5.hpp"
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "app/analyze_command.hpp"
#include "app/fit_command.hpp"
#include "app/run_command.hpp"
#include "app/study_command.hpp"
#include "coupling/stop_request.hpp"
#include "io/case_error.hpp"
#include "io/case_file.hpp"
#include "io/checkpoint_file.hpp"
#include "run_support.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

const fs::path base = fs::temp_directory_path() / "tpd_reliability_test";

app::RunOptions settle_options(const fs::path& out) { return short_settle_run(out); }

// The frozen-packing heat case on a copy of the short settle's frames, for a few hundred seconds.
app::RunOptions heat_options(const fs::path& frames, const fs::path& out) {
  app::RunOptions o;
  o.case_file = TPD_SOURCE_DIR "/tests/cases/heat_2d_steel_small.toml";
  o.out_dir = out.string();
  o.quiet = true;
  o.overrides = {"particles.from_frames=" + frames.string(), "stages.0.max_time=400.0"};
  return o;
}

nlohmann::json summary_of(const fs::path& dir) {
  std::ifstream js(dir / "summary.json");
  return nlohmann::json::parse(js);
}

class Reliability : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(base);
    coupling::clear_stop_request();
    ASSERT_EQ(app::run_case(settle_options(base / "settle")), 0);
  }
  // A fresh copy of the settle's frames.h5 to edit.
  static fs::path frames_copy(const std::string& name) {
    const fs::path p = base / (name + ".h5");
    fs::copy_file(base / "settle" / "frames.h5", p, fs::copy_options::overwrite_existing);
    return p;
  }
  // Edits the last frame's row of a (frames, grains, width) dataset of a frames file.
  static void edit_last_row(const fs::path& file, const char* set, const std::function<void(std::vector<double>&)>& edit) {
    namespace h5 = tpd::io::h5;
    const h5::Handle f = h5::open_file(file.string(), true);
    const h5::Handle d = h5::open_dataset(f.id(), set);
    std::size_t values = 1;
    for (hsize_t n : h5::dims_of(d)) values *= n;
    std::vector<double> all(values);
    h5::read_all(d, H5T_NATIVE_DOUBLE, all.data());
    const hsize_t frames = h5::rows_of(h5::open_dataset(f.id(), "time"));
    const std::size_t row = all.size() / frames;
    std::vector<double> last(all.end() - static_cast<long>(row), all.end());
    edit(last);
    std::copy(last.begin(), last.end(), all.end() - static_cast<long>(row));
    h5::write_all(d, H5T_NATIVE_DOUBLE, all.data());
  }
};

TEST_F(Reliability, TheUneditedFramesHeatToTheEnd) {
  const fs::path out = base / "heat_ok";
  ASSERT_EQ(app::run_case(heat_options(frames_copy("ok"), out)), 0);
  EXPECT_EQ(summary_of(out)["status"], "done");
}

TEST_F(Reliability, CoincidentGrainsStopTheRunAsDiverged) {
  const fs::path frames = frames_copy("coincident");
  edit_last_row(frames, "position", [](std::vector<double>& x) {
    for (int k = 0; k < 3; ++k) x[3 + k] = x[k];  // grain 1 on grain 0
  });
  const fs::path out = base / "heat_coincident";
  EXPECT_EQ(app::run_case(heat_options(frames, out)), 3);
  const nlohmann::json j = summary_of(out);
  EXPECT_EQ(j["status"], "diverged");
  const std::string error = j["error"];
  EXPECT_NE(error.find("grain 0 overlaps grain 1"), std::string::npos) << error;
  EXPECT_NE(error.find("the run diverged at t = "), std::string::npos) << error;
  // Nothing of the broken state was written: no series row, no frame.
  EXPECT_EQ(j["outputs"]["series_rows"], 0);
  EXPECT_EQ(j["outputs"]["frame_count"], 0);
}

TEST_F(Reliability, ALidDrivenThroughTheBedStopsTheRunAsDiverged) {
  // The reproduction: 1e9 N on the lid of the small settle.
  app::RunOptions o = settle_options(base / "crushed");
  o.overrides.push_back("stages.1.walls.0.load=1e9");
  o.overrides.push_back("stages.1.max_time=0.05");
  EXPECT_EQ(app::run_case(o), 3);
  const nlohmann::json j = summary_of(base / "crushed");
  EXPECT_EQ(j["status"], "diverged");
  const std::string error = j["error"];
  EXPECT_NE(error.find("in stage press"), std::string::npos) << error;
  EXPECT_TRUE(error.find("overlaps") != std::string::npos || error.find("wall") != std::string::npos) << error;
  // The last checkpoint holds a healthy state from before.
  const io::CheckpointData cp = io::read_checkpoint((base / "crushed" / "checkpoint.h5").string());
  EXPECT_LT(cp.real("clock").at(0), 0.06);
}

TEST_F(Reliability, DamagedFramesAreRefusedWithWhatIsWrong) {
  struct Damage {
    const char* name;
    std::function<void(const fs::path&)> apply;
    const char* message;
  };
  const std::vector<Damage> damages = {
      {"nan_position",
       [](const fs::path& f) { edit_last_row(f, "position", [](std::vector<double>& x) { x[4] = NAN; }); },
       "grain 1: its position is not finite"},
      {"negative_radius",
       [](const fs::path& f) { edit_last_row(f, "radius", [](std::vector<double>& r) { r[7] = -1e-3; }); },
       "grain 7: its radius"},
      {"short_radius",
       [](const fs::path& f) {
         const io::h5::Handle h = io::h5::open_file(f.string(), true);
         const io::h5::Handle d = io::h5::open_dataset(h.id(), "radius");
         std::vector<hsize_t> dims = io::h5::dims_of(d);
         dims[1] -= 1;
         ASSERT_GE(H5Dset_extent(d.id(), dims.data()), 0);
       },
       "/radius holds 99 values for 100 grains"},
      {"long_offset",
       [](const fs::path& f) {
         const io::h5::Handle h = io::h5::open_file(f.string(), true);
         const io::h5::Handle d = io::h5::open_dataset(h.id(), "contacts/offset");
         io::h5::set_rows(d, io::h5::rows_of(d) + 5);
       },
       "/contacts/offset holds"},
  };
  for (const Damage& d : damages) {
    const fs::path frames = frames_copy(d.name);
    d.apply(frames);
    try {
      io::load_case(TPD_SOURCE_DIR "/tests/cases/heat_2d_steel_small.toml", {"particles.from_frames=" + frames.string()});
      ADD_FAILURE() << d.name << ": accepted";
    } catch (const io::CaseError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(d.message), std::string::npos) << d.name << ": " << m;
      EXPECT_NE(m.find(frames.string()), std::string::npos) << d.name << ": " << m;
    }
    const fs::path out = base / (std::string("heat_") + d.name);
    EXPECT_EQ(app::run_case(heat_options(frames, out)), 2) << d.name;
    EXPECT_FALSE(fs::exists(out / "summary.json")) << d.name;
  }
}

TEST_F(Reliability, AResumedRunRefusesAnEditedFromFramesFile) {
  const fs::path frames = frames_copy("resume_source");
  const fs::path out = base / "heat_resume";
  app::RunOptions o = heat_options(frames, out);
  o.stop_after_checkpoints = 3;
  coupling::clear_stop_request();
  ASSERT_EQ(app::run_case(o), 130);
  coupling::clear_stop_request();
  edit_last_row(frames, "position", [](std::vector<double>& x) { x[0] += 1e-5; });
  app::RunOptions resume;
  resume.resume_dir = out.string();
  resume.quiet = true;
  EXPECT_EQ(app::run_case(resume), 2);
  // Put back, it goes on.
  edit_last_row(frames, "position", [](std::vector<double>& x) { x[0] -= 1e-5; });
  coupling::clear_stop_request();
  EXPECT_EQ(app::run_case(resume), 0);
  EXPECT_EQ(summary_of(out)["status"], "done");
}

TEST_F(Reliability, AStopDuringTheFirstRelaxationIsAnsweredThere) {
  // Ctrl-C already pressed when the heat stage relaxes its packing (the paper's case, grains expanding):
  // the relaxation gives up at its first test and the run ends interrupted, recording nothing of the stage.
  app::RunOptions o;
  o.case_file = TPD_SOURCE_DIR "/cases/paper2007/heat_2d_steel_fixed_dT100.toml";
  o.out_dir = (base / "stop_in_relaxation").string();
  o.quiet = true;
  o.overrides = {"particles.from_frames=" + frames_copy("stop_source").string()};
  coupling::request_stop();
  EXPECT_EQ(app::run_case(o), 130);
  coupling::clear_stop_request();
  const nlohmann::json j = summary_of(base / "stop_in_relaxation");
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_EQ(j["stages"][0]["ended_by"], "interrupted");
  EXPECT_LE(j["coupling"]["relaxation"]["substeps"].get<long>(), 20);
  EXPECT_EQ(j["coupling"]["relaxation"]["unconverged"].get<long>(), 0);
}

TEST_F(Reliability, ADamagedCheckpointIsRefused) {
  const fs::path out = base / "heat_tampered";
  app::RunOptions o = heat_options(frames_copy("tamper_source"), out);
  o.stop_after_checkpoints = 2;
  coupling::clear_stop_request();
  ASSERT_EQ(app::run_case(o), 130);
  coupling::clear_stop_request();
  {
    io::CheckpointData cp = io::read_checkpoint((out / "checkpoint.h5").string());
    auto& partner = cp.integers.at("neighbors/partner");
    ASSERT_FALSE(partner.empty());
    partner[0] = 1000000;  // a grain that does not exist
    io::write_checkpoint((out / "checkpoint.h5").string(), cp);
  }
  app::RunOptions resume;
  resume.resume_dir = out.string();
  resume.quiet = true;
  EXPECT_EQ(app::run_case(resume), 2);
}

TEST_F(Reliability, AFullDiskIsACleanExitWithNoTemporaryFiles) {
  // The file-size limit makes writes beyond it fail as a full disk does (EFBIG instead of ENOSPC); in a
  // child process, so the limit does not reach the other tests.
  // 40000 B: frames.h5 outgrows it within a few frames; 1500 B: full from the start (frames.h5 cannot
  // even be created).
  for (const rlim_t bytes : {rlim_t{40000}, rlim_t{1500}}) {
    const fs::path out = base / ("disk_full_" + std::to_string(bytes));
    fs::remove_all(out);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      std::signal(SIGXFSZ, SIG_IGN);
      rlimit limit{};
      limit.rlim_cur = limit.rlim_max = bytes;
      setrlimit(RLIMIT_FSIZE, &limit);
      app::RunOptions o = settle_options(out);
      o.overrides.push_back("output.frame_interval=0.0005");
      try {
        _exit(app::run_case(o));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "run_case threw: %s\n", e.what());
      } catch (...) {
        std::fprintf(stderr, "run_case threw something\n");
      }
      _exit(99);
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << bytes << " B: the run crashed (signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0)
                                   << ")";
    EXPECT_EQ(WEXITSTATUS(status), 2) << bytes << " B";
    for (const auto& entry : fs::directory_iterator(out))
      EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }
}

TEST_F(Reliability, EveryStageSaysWhenItStarts) {
  app::RunOptions o = settle_options(base / "talking");
  o.quiet = false;
  testing::internal::CaptureStderr();
  ASSERT_EQ(app::run_case(o), 0);
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_NE(said.find("[settle] starting at t = 0 s"), std::string::npos) << said;
  EXPECT_NE(said.find("[press] starting at t = "), std::string::npos) << said;
}

TEST_F(Reliability, ForceReplacesEveryOutputOfTheEarlierRun) {
  const fs::path out = base / "forced";
  fs::create_directories(out);
  for (const char* name : {"analysis.csv", "analysis.json", "checkpoint.h5.tmp"}) std::ofstream(out / name) << "old\n";
  app::RunOptions o = settle_options(out);
  o.force = true;
  ASSERT_EQ(app::run_case(o), 0);
  for (const char* name : {"analysis.csv", "analysis.json", "checkpoint.h5.tmp"}) EXPECT_FALSE(fs::exists(out / name)) << name;
}

TEST_F(Reliability, AStudyErrorNamesTheValueTheUserGave) {
  // force_tolerance = -1 is wrong; the reference would have used -0.1 (a tenth): the message must say -1.
  app::StudyOptions s;
  s.case_file = TPD_SOURCE_DIR "/cases/paper2007/heat_2d_steel_fixed_dT100.toml";
  s.overrides = {"particles.from_frames=" + frames_copy("study_source").string()};
  s.vary = {"coupling.force_tolerance=-1"};
  s.out_dir = (base / "study_negative").string();
  s.quiet = true;
  s.plot = false;
  testing::internal::CaptureStderr();
  EXPECT_EQ(app::run_study(s), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("-1"), std::string::npos) << err;
  EXPECT_EQ(err.find("-0.1"), std::string::npos) << err;
}

}  // namespace
}  // namespace tpd::test
