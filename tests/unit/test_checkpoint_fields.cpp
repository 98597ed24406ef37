// Checkpoint fields named once (io/checkpoint_archive.hpp): a scene of tests/cases/column_expansion.toml
// (conduction, expansion, a load-driven lid) after its stages is captured, restored into a fresh scene of
// the same case and captured again: the two captures hold the same entries with the same bits. A file
// that names the coupling statistics split/* (before they were coupling/*) and holds five counts is read,
// the later counts left at zero; an entry of the wrong size is refused with its name.
#include <gtest/gtest.h>

#include <cstring>

#include "coupling/checkpoint.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "io/case_error.hpp"
#include "io/case_file.hpp"

namespace tpd::test {
namespace {

const char* column_case = TPD_SOURCE_DIR "/tests/cases/column_expansion.toml";

// Bit for bit (NaN equals NaN).
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

class CheckpointFields : public ::testing::Test {
 protected:
  void SetUp() override {
    c = io::load_case(column_case);
    coupling::Scene scene = coupling::build_scene(c);
    coupling::run_stages(scene, c, {});
    ASSERT_GT(scene.coupling->stats.macro_steps, 0);
    coupling::capture_scene(scene, saved);
  }
  io::Case c;
  io::CheckpointData saved;
};

TEST_F(CheckpointFields, RestoreThenCaptureGivesTheSameEntries) {
  coupling::Scene fresh = coupling::build_scene(c);
  coupling::restore_scene(fresh, saved);
  io::CheckpointData again;
  coupling::capture_scene(fresh, again);
  ASSERT_EQ(again.reals.size(), saved.reals.size());
  ASSERT_EQ(again.integers.size(), saved.integers.size());
  for (const auto& [name, values] : saved.reals) EXPECT_TRUE(same_bits(values, again.real(name))) << name;
  for (const auto& [name, values] : saved.integers) EXPECT_EQ(values, again.integer(name)) << name;
  EXPECT_GT(saved.real("thermal/temperature").size(), 0u);
  EXPECT_EQ(saved.integer("coupling/counts").size(), 9u);
}

TEST_F(CheckpointFields, OlderNamesAndShorterCountsAreRead) {
  io::CheckpointData old = saved;
  std::vector<std::int64_t> counts = old.integers.at("coupling/counts");
  counts.resize(5);  // before the relaxation methods came
  old.integers.erase("coupling/counts");
  old.integers["split/counts"] = counts;
  old.reals["split/values"] = old.reals.at("coupling/values");
  old.reals.erase("coupling/values");
  coupling::Scene fresh = coupling::build_scene(c);
  coupling::restore_scene(fresh, old);
  const coupling::CouplingStats& st = fresh.coupling->stats;
  EXPECT_EQ(st.macro_steps, saved.integer("coupling/counts")[0]);
  EXPECT_EQ(st.thermal_steps, saved.integer("coupling/counts")[4]);
  EXPECT_EQ(st.relaxations, 0);
  EXPECT_EQ(st.max_step, saved.real("coupling/values")[2]);
}

TEST_F(CheckpointFields, AnEntryOfTheWrongSizeIsRefusedByName) {
  io::CheckpointData bad = saved;
  bad.reals["particles/radius"].pop_back();
  coupling::Scene fresh = coupling::build_scene(c);
  try {
    coupling::restore_scene(fresh, bad);
    FAIL() << "a short particles/radius was accepted";
  } catch (const io::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("particles/radius"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tpd::test
