// The case parser's checks that need a packing or a frames file: a missing frames file, walls that must
// enclose the grains of an earlier run's frame, a macro-step below the mechanics step, expansion without a
// [coupling] table, and an earlier run's outputs replaced only with --force; a `frame` without from_frames
// is refused with its reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/run_command.hpp"
#include "case_text_support.hpp"
#include "io/frames_reader.hpp"

namespace tpd::test {
namespace {

TEST(CaseFile, FrameOnlyWithFromFrames) {
  const std::string e = error_of(replaced(base, "count = 20\n", "count = 20\nframe = 3\n"));
  EXPECT_NE(e.find("'particles.frame'"), std::string::npos) << e;
  EXPECT_NE(e.find("only with particles.from_frames"), std::string::npos) << e;
}

TEST(CaseFile, MissingFramesFile) {
  const std::string e = error_of(replaced(replaced(base, "count = 20\ndiameter = 3.0e-3\n", "from_frames = \"/nonexistent/frames.h5\"\n"),
                                          "[particles.lattice]\nspacing = 3.2e-3\nregion_min = [0.0, 0.0, 0.0]\nregion_max = [0.03, 0.1, 0.0]\n", ""));
  EXPECT_NE(e.find("'particles.from_frames'"), std::string::npos) << e;
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
}


// A tiny run of the base case, whose frames.h5 later cases start from.
std::filesystem::path base_frames(const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    std::ofstream out(dir / "base.toml");
    out << base;
  }
  app::RunOptions o;
  o.case_file = (dir / "base.toml").string();
  o.out_dir = (dir / "run").string();
  o.quiet = true;
  EXPECT_EQ(app::run_case(o), 0);
  return dir / "run" / "frames.h5";
}

std::string from_frames_case(const std::filesystem::path& frames, const std::string& extra_wall) {
  return replaced(replaced(base, "count = 20\ndiameter = 3.0e-3\n", "from_frames = \"" + frames.string() + "\"\n"),
                  "[particles.lattice]\nspacing = 3.2e-3\nregion_min = [0.0, 0.0, 0.0]\nregion_max = [0.03, 0.1, 0.0]\n",
                  "") +
         extra_wall;
}

TEST(CaseFile, WallsMustEncloseTheGrains) {
  const auto frames = base_frames(std::filesystem::temp_directory_path() / "tpd_enclose_test");
  // A wall through the middle of the bed: the grains left of it are outside.
  const std::string wall = "\n[[walls]]\nname = \"cut\"\npoint = [0.015, 0.0, 0.0]\nnormal = [1.0, 0.0, 0.0]\n";
  const std::string e = error_of(from_frames_case(frames, wall));
  EXPECT_NE(e.find("'walls.1.point'"), std::string::npos) << e;
  EXPECT_NE(e.find("outside wall \"cut\""), std::string::npos) << e;
  EXPECT_NE(e.find("case.toml:"), std::string::npos) << e;
  // A wall half a radius into the leftmost grain: no grain outside, one cut by 50 %.
  const io::Frame f = io::read_frame(frames.string(), -1);
  std::size_t left = 0;
  for (std::size_t i = 0; i < f.position.size(); ++i)
    if (f.position[i].x < f.position[left].x) left = i;
  std::ostringstream cut;
  cut.precision(17);
  cut << "\n[[walls]]\nname = \"cut\"\npoint = [" << f.position[left].x - 0.5 * f.radius[left]
      << ", 0.0, 0.0]\nnormal = [1.0, 0.0, 0.0]\n";
  const std::string o = error_of(from_frames_case(frames, cut.str()));
  EXPECT_NE(o.find("'walls.1.point'"), std::string::npos) << o;
  EXPECT_NE(o.find("grain " + std::to_string(left) + " "), std::string::npos) << o;
  EXPECT_NE(o.find("overlaps wall \"cut\" by 50"), std::string::npos) << o;
  // The same wall clear of every grain is accepted.
  std::ostringstream clear;
  clear.precision(17);
  clear << "\n[[walls]]\nname = \"cut\"\npoint = [" << f.position[left].x - 1.01 * f.radius[left]
        << ", 0.0, 0.0]\nnormal = [1.0, 0.0, 0.0]\n";
  EXPECT_EQ(error_of(from_frames_case(frames, clear.str())), "");
  std::filesystem::remove_all(frames.parent_path().parent_path());
}

TEST(CaseFile, MacroStepBelowTheMechanicsStep) {
  const std::string file = std::string(TPD_SOURCE_DIR) + "/tests/cases/column_expansion.toml";
  try {
    io::load_case(file, {"coupling.macro_step=1e-12"});
    FAIL() << "accepted a macro-step of 1e-12 s";
  } catch (const io::CaseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'coupling.macro_step'"), std::string::npos) << m;
    EXPECT_NE(m.find("below the mechanics time step"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(io::load_case(file, {}));
}

// With expansion but no [coupling] table the defaults apply, and the macro-step check must not need the
// table (found by the fuzz test under UBSan).
TEST(CaseFile, ExpansionWithoutACouplingTable) {
  std::ifstream in(std::string(TPD_SOURCE_DIR) + "/tests/cases/column_expansion.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  const auto from = t.find("[coupling]"), to = t.find("[[stages]]");
  ASSERT_NE(from, std::string::npos);
  t.erase(from, to - from);
  EXPECT_EQ(error_of(t), "");
}

TEST(CaseFile, AnEarlierRunIsReplacedOnlyWithForce) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tpd_force_test";
  const auto frames = base_frames(dir);
  const auto written = std::filesystem::last_write_time(frames);
  app::RunOptions o;
  o.case_file = (dir / "base.toml").string();
  o.out_dir = (dir / "run").string();
  o.quiet = true;
  EXPECT_EQ(app::run_case(o), 2);  // the earlier run is in the way
  EXPECT_EQ(std::filesystem::last_write_time(frames), written);
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "summary.json"));
  o.force = true;
  EXPECT_EQ(app::run_case(o), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "summary.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tpd::test
