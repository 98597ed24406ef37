// Careless input that must be refused with exit 2 and a message naming what is wrong (issue 21): names that
// would escape runs/, a grain count beyond the machine's memory, bad arguments of the other subcommands,
// and folders, FIFOs and impossible stages given as case files.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/analyze_command.hpp"
#include "app/fit_command.hpp"
#include "app/run_command.hpp"
#include "app/study_command.hpp"
#include "io/case_error.hpp"
#include "io/case_file.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

TEST(ReliabilityNames, NamesThatWouldEscapeTheOutputFolderAreRefused) {
  for (const char* name : {"../../x", "", ".hidden", "a/b", "with,comma", "new\\nline"}) {
    try {
      io::load_case(TPD_SOURCE_DIR "/tests/cases/settle_2d_steel_small.toml", {std::string("name=\"") + name + "\""});
      ADD_FAILURE() << name << ": accepted";
    } catch (const io::CaseError& e) {
      EXPECT_NE(std::string(e.what()).find("is not a valid name"), std::string::npos) << e.what();
    }
  }
  try {
    io::load_case(TPD_SOURCE_DIR "/tests/cases/settle_2d_steel_small.toml", {"walls.0.name=\"bot,tom\""});
    ADD_FAILURE() << "a wall name with a comma was accepted";
  } catch (const io::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("walls"), std::string::npos) << e.what();
  }
}

TEST(ReliabilityMemory, AGrainCountBeyondTheMachineIsRefusedBeforeAllocating) {
  try {
    io::load_case(TPD_SOURCE_DIR "/tests/cases/settle_2d_steel_small.toml", {"particles.count=100000000"});
    ADD_FAILURE() << "1e8 grains accepted";
  } catch (const io::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("GB"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("particles.count"), std::string::npos) << e.what();
  }
}

TEST(ReliabilityCommands, BadArgumentsOfTheOtherSubcommandsAreExit2) {
  const fs::path dir = fs::temp_directory_path() / "tpd_reliability_commands";
  fs::remove_all(dir);
  fs::create_directories(dir);
  app::AnalyzeOptions a;
  a.run_dir = dir.string();
  a.bins = -5;
  EXPECT_EQ(app::analyze_run(a), 2);
  {
    std::ofstream csv(dir / "s.csv");
    csv << "cycle,phi\n0,0.60\n1,0.61\n2,0.615\n3,0.617\n4,0.618\n5,0.6185\n";
  }
  app::FitOptions f;
  f.series = (dir / "s.csv").string();
  f.out = "/nonexistent_folder_tpd/x.json";
  EXPECT_EQ(app::fit_series(f), 2);
  {
    std::ofstream file(dir / "a_file");
    file << "x";
  }
  app::StudyOptions s;
  s.case_file = TPD_SOURCE_DIR "/tests/cases/settle_2d_steel_small.toml";
  s.vary = {"contact.restitution=0.4,0.5"};
  s.out_dir = (dir / "a_file").string();
  s.quiet = true;
  s.plot = false;
  EXPECT_EQ(app::run_study(s), 2);
  s.out_dir = (dir / "study").string();
  s.vary = {"contact.restitution=0.4,0.4"};  // the same run twice
  EXPECT_EQ(app::run_study(s), 2);
  EXPECT_FALSE(fs::exists(dir / "study"));
  // fit: constant data is no relaxation; a file with Windows line ends reads as any other.
  {
    std::ofstream csv(dir / "flat.csv");
    csv << "cycle,phi\n0,0.6\n1,0.6\n2,0.6\n3,0.6\n4,0.6\n";
  }
  f.series = (dir / "flat.csv").string();
  f.out = (dir / "flat.json").string();
  EXPECT_EQ(app::fit_series(f), 2);
  {
    std::ofstream csv(dir / "crlf.csv", std::ios::binary);
    csv << "cycle,phi\r\n0,0.60\r\n1,0.61\r\n2,0.615\r\n3,0.617\r\n4,0.618\r\n5,0.6185\r\n";
  }
  {
    std::ofstream csv(dir / "gaps.csv");
    csv << "cycle,phi\n0,0.60\n1,x\n2,0.615\n3,nan\n4,0.618\n5,0.6185\n6,0.619\n";
  }
  f.series = (dir / "gaps.csv").string();
  f.out = (dir / "gaps.json").string();
  testing::internal::CaptureStderr();
  EXPECT_EQ(app::fit_series(f), 0);
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_NE(said.find("2 of 7 rows skipped"), std::string::npos) << said;
  f.series = (dir / "crlf.csv").string();
  f.out = (dir / "crlf.json").string();
  EXPECT_EQ(app::fit_series(f), 0);
  std::ifstream js(dir / "crlf.json");
  EXPECT_EQ(nlohmann::json::parse(js)["points"], 6);
  fs::remove_all(dir);
}

TEST(ReliabilityCaseFiles, FoldersFifosAndImpossibleStagesAreRefused) {
  const fs::path dir = fs::temp_directory_path() / "tpd_reliability_files";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0600), 0);
  for (const fs::path& p : {dir, dir / "fifo"}) {
    try {
      io::load_case(p.string(), {});
      ADD_FAILURE() << p << ": accepted";
    } catch (const io::CaseError& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
  try {
    io::load_case(TPD_SOURCE_DIR "/tests/cases/heat_2d_steel_small.toml",
                  {"particles.from_frames=" + (dir / "fifo").string()});
    ADD_FAILURE() << "a FIFO as frames file was accepted";
  } catch (const io::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  try {
    io::load_case(TPD_SOURCE_DIR "/tests/cases/settle_2d_steel_small.toml", {"stages.0.min_time=1.0"});
    ADD_FAILURE() << "min_time > max_time accepted";
  } catch (const io::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("min_time"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tpd::test
