// `tpd run` end to end on the small 2D case, shortened with --set: the output folder holds
// summary.json, series.csv (a header with units, one row per interval) and frames.h5 with frames.xmf;
// a run stopped by Ctrl-C keeps what it wrote, says so in summary.json and exits with 130.
#include <gtest/gtest.h>

#include "io/h5.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/run_command.hpp"
#include "coupling/stop_request.hpp"
#include "run_support.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

app::RunOptions short_run(const fs::path& out) { return short_settle_run(out); }

std::vector<std::string> lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(RunOutput, WritesSummarySeriesAndFrames) {
  const fs::path out = fs::temp_directory_path() / "tpd_run_output_test";
  fs::remove_all(out);
  coupling::clear_stop_request();
  ASSERT_EQ(app::run_case(short_run(out)), 0);

  std::ifstream js(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["case"], "settle_2d_steel_small");
  EXPECT_EQ(j["counts"]["particles"], 100);
  EXPECT_EQ(j["effects"], nlohmann::json({"contact", "friction", "gravity"}));
  EXPECT_NEAR(j["simulated_time"].get<double>(), 0.014, 1e-5);
  EXPECT_FALSE(j["interrupted"].get<bool>());
  EXPECT_EQ(j["stages"].size(), 2u);
  for (const char* key : {"wall_time", "steps", "final_kinetic_energy", "walls", "contacts", "mean_coordination"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["walls"].contains("top"));

  const auto rows = lines(out / "series.csv");
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(rows[0].rfind("time [s],kinetic_energy [J],contacts [-]", 0), 0u) << rows[0];
  EXPECT_NE(rows[0].find("bottom_normal_force [N]"), std::string::npos);
  // t = 0, every 1 ms (in whole steps), and the end of each stage: 15 to 17 samples.
  EXPECT_GE(rows.size(), 1u + 15u);
  EXPECT_LE(rows.size(), 1u + 17u);
  EXPECT_EQ(rows[1].rfind("0,", 0), 0u);
  EXPECT_NEAR(std::stod(rows.back()), j["simulated_time"].get<double>(), 1e-12);

  const io::h5::Handle f = io::h5::open_file((out / "frames.h5").string(), false);
  const std::vector<hsize_t> dims = io::h5::dims_of(io::h5::open_dataset(f.id(), "position"));
  ASSERT_EQ(dims.size(), 3u);
  // t = 0, every 5 ms, and the end of each stage.
  EXPECT_GE(dims[0], 4u);
  EXPECT_LE(dims[0], 5u);
  EXPECT_EQ(dims[1], 100u);
  EXPECT_EQ(dims[2], 3u);
  const hsize_t offsets = io::h5::rows_of(io::h5::open_dataset(f.id(), "contacts/offset"));
  EXPECT_EQ(offsets, dims[0] + 1);
  std::vector<std::uint64_t> off(offsets);
  io::h5::read_all(io::h5::open_dataset(f.id(), "contacts/offset"), H5T_NATIVE_UINT64, off.data());
  EXPECT_GT(off.back(), off[1]);  // the settled frames have contacts
  const auto xmf = lines(out / "frames.xmf");
  std::size_t grains = 0, contacts = 0;  // per frame one grid of grains and one of contact lines
  for (const auto& l : xmf) {
    grains += l.find("<Grid Name=\"grains\" GridType=\"Uniform\"") != std::string::npos;
    contacts += l.find("<Grid Name=\"contacts\" GridType=\"Uniform\"") != std::string::npos;
  }
  EXPECT_EQ(grains, dims[0]);
  EXPECT_EQ(contacts, dims[0]);
  fs::remove_all(out);
}

TEST(RunOutput, InterruptedRunKeepsItsOutput) {
  const fs::path out = fs::temp_directory_path() / "tpd_run_interrupt_test";
  fs::remove_all(out);
  coupling::request_stop();
  EXPECT_EQ(app::run_case(short_run(out)), 130);
  coupling::clear_stop_request();
  std::ifstream js(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_TRUE(j["interrupted"].get<bool>());
  EXPECT_EQ(j["stages"].back()["ended_by"], "interrupted");
  EXPECT_LT(j["simulated_time"].get<double>(), 0.01);
  EXPECT_GE(lines(out / "series.csv").size(), 2u);
  EXPECT_TRUE(fs::exists(out / "frames.h5"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace tpd::test
