// A mutation fuzz test of the files tpd reads back: a frames.h5 (particles.from_frames) and a
// checkpoint.h5 (--resume), each mutated at random (an entry set to NaN, inf, a negative or a huge number,
// cut short or lengthened, or removed), and the arguments of analyze, fit and study. Every mutant must be
// read, or refused with a CaseError naming the file, or (a resume) end with one of tpd's exit codes; a
// crash, an abort or any other exception fails, and under ASan/UBSan so does any out-of-bounds access.
#include <gtest/gtest.h>

#include "io/h5.hpp"

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "app/analyze_command.hpp"
#include "app/fit_command.hpp"
#include "app/run_command.hpp"
#include "coupling/stop_request.hpp"
#include "coupling/scene.hpp"
#include "io/case_error.hpp"
#include "io/case_file.hpp"
#include "io/checkpoint_file.hpp"
#include "io/frames_reader.hpp"
#include "run_support.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

const fs::path base = fs::temp_directory_path() / "tpd_file_fuzz_test";

std::size_t pick(std::mt19937_64& rng, std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); }

double bad_value(std::mt19937_64& rng) {
  static const double values[] = {NAN, INFINITY, -INFINITY, -1.0, 0.0, 1e308, -1e308, 1e-300, 4294967296.0, -3e9};
  return values[pick(rng, std::size(values))];
}

class FileFuzz : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(base);
    coupling::clear_stop_request();
    ASSERT_EQ(app::run_case(short_settle_run(base / "settle")), 0);
    // A heat run with grains expanding, stopped at its second checkpoint: the checkpoint to mutate.
    app::RunOptions heat = heat_options((base / "settle" / "frames.h5").string(), base / "heat");
    heat.stop_after_checkpoints = 2;
    ASSERT_EQ(app::run_case(heat), 130);
    coupling::clear_stop_request();
  }
  static app::RunOptions heat_options(const std::string& frames, const fs::path& out) {
    app::RunOptions o;
    o.case_file = TPD_SOURCE_DIR "/cases/paper2007/heat_2d_steel_fixed_dT100.toml";
    o.out_dir = out.string();
    o.quiet = true;
    o.overrides = {"particles.from_frames=" + frames, "stages.0.max_time=300.0", "stages.0.check_interval=30.0",
                   "output.frame_interval=100.0"};
    return o;
  }
};

// One random change to a dataset of a frames file.
void mutate_frames(const fs::path& file, std::mt19937_64& rng) {
  static const char* sets[] = {"time", "position", "velocity", "radius", "wall_point", "contacts/offset",
                               "contacts/pair", "contacts/normal_force"};
  const std::string name = sets[pick(rng, std::size(sets))];
  namespace h5 = io::h5;
  const h5::Handle f = h5::open_file(file.string(), true);
  h5::Handle d = h5::open_dataset(f.id(), name);
  const std::vector<hsize_t> dims = h5::dims_of(d);
  const int rank = static_cast<int>(dims.size());
  hsize_t count = 1;
  for (hsize_t n : dims) count *= n;
  switch (pick(rng, 3)) {
    case 0: {  // one value
      if (count == 0) return;
      const bool integer = name == "contacts/offset" || name == "contacts/pair";
      std::vector<double> all(count);
      h5::read_all(d, H5T_NATIVE_DOUBLE, all.data());
      const double v = bad_value(rng);
      all[pick(rng, count)] = integer && !std::isfinite(v) ? 1e12 : v;
      h5::write_all(d, H5T_NATIVE_DOUBLE, all.data());
      return;
    }
    case 1: {  // a dimension shorter or longer (the chunked datasets allow it along their unlimited axis)
      const std::size_t axis = pick(rng, static_cast<std::size_t>(rank));
      std::vector<hsize_t> grown = dims;
      grown[axis] = pick(rng, 2) ? dims[axis] + 1 + pick(rng, 5) : dims[axis] / 2;
      H5Dset_extent(d.id(), grown.data());  // refused beyond a fixed axis: then the file stays as it was
      H5Eclear2(H5E_DEFAULT);
      return;
    }
    default:  // gone
      d.reset();
      H5Ldelete(f.id(), name.c_str(), H5P_DEFAULT);
      return;
  }
}

TEST_F(FileFuzz, MutatedFramesAreReadOrRefusedWithTheFileNamed) {
  io::h5::quiet();
  std::mt19937_64 rng(2021);
  int refused = 0, read = 0;
  for (int k = 0; k < 120; ++k) {
    const fs::path frames = base / ("frames_" + std::to_string(k) + ".h5");
    fs::copy_file(base / "settle" / "frames.h5", frames, fs::copy_options::overwrite_existing);
    for (std::size_t m = 0, n = 1 + pick(rng, 2); m < n; ++m) mutate_frames(frames, rng);
    try {
      const io::Case c = io::load_case(TPD_SOURCE_DIR "/tests/cases/heat_2d_steel_small.toml",
                                       {"particles.from_frames=" + frames.string()});
      const coupling::Scene scene = coupling::build_scene(c);
      (void)io::read_frame(frames.string(), 0);
      ++read;
    } catch (const io::CaseError& e) {
      ++refused;
      // Named: the frames file, or the case key its contents break (a grain outside a wall).
      const std::string m = e.what();
      EXPECT_TRUE(m.find(frames.string()) != std::string::npos || m.find("heat_2d_steel_small.toml") != std::string::npos) << m;
    }
    fs::remove(frames);
  }
  EXPECT_GT(refused, 30);
  std::cout << "frames mutants: " << read << " read, " << refused << " refused\n";
}

TEST_F(FileFuzz, MutatedCheckpointsResumeOrAreRefused) {
  std::mt19937_64 rng(2022);
  const io::CheckpointData original = io::read_checkpoint((base / "heat" / "checkpoint.h5").string());
  std::vector<std::string> reals, integers;
  for (const auto& [name, v] : original.reals) reals.push_back(name);
  for (const auto& [name, v] : original.integers) integers.push_back(name);
  int codes[256] = {};
  for (int k = 0; k < 40; ++k) {
    const fs::path dir = base / ("resume_" + std::to_string(k));
    fs::remove_all(dir);
    fs::copy(base / "heat", dir);
    io::CheckpointData d = original;
    const bool real = pick(rng, 2) == 0;
    const std::string& name = real ? reals[pick(rng, reals.size())] : integers[pick(rng, integers.size())];
    auto mutate = [&](auto& v, auto value) {
      switch (pick(rng, 3)) {
        case 0:
          if (!v.empty()) v[pick(rng, v.size())] = value;
          break;
        case 1: v.resize(v.size() / 2); break;
        default: v.resize(v.size() + 1 + pick(rng, 3), value); break;
      }
    };
    if (real) mutate(d.reals[name], bad_value(rng));
    else mutate(d.integers[name], static_cast<std::int64_t>(pick(rng, 2) ? -7 : 1000000007));
    io::write_checkpoint((dir / "checkpoint.h5").string(), d);
    app::RunOptions resume;
    resume.resume_dir = dir.string();
    resume.quiet = true;
    coupling::clear_stop_request();
    const int code = app::run_case(resume);
    EXPECT_TRUE(code == 0 || code == 1 || code == 2 || code == 3) << name << ": exit " << code;
    ++codes[code & 255];
    fs::remove_all(dir);
  }
  std::cout << "checkpoint mutants: exit 0 " << codes[0] << ", 1 " << codes[1] << ", 2 " << codes[2] << ", 3 " << codes[3]
            << "\n";
}

TEST_F(FileFuzz, RandomArgumentsOfAnalyzeAndFitAreAnsweredWithACode) {
  std::mt19937_64 rng(2023);
  for (int k = 0; k < 40; ++k) {
    app::AnalyzeOptions a;
    a.run_dir = pick(rng, 3) ? (base / "settle").string() : (base / "missing").string();
    a.bins = static_cast<int>(bad_value(rng) > 0 ? 1 + pick(rng, 40) : -static_cast<int>(pick(rng, 5)));
    for (std::size_t t = 0, n = pick(rng, 3); t < n; ++t) a.times.push_back(pick(rng, 2) ? 0.001 * pick(rng, 20) : bad_value(rng));
    const int code = app::analyze_run(a);
    EXPECT_TRUE(code == 0 || code == 2) << "analyze exit " << code;
  }
  for (int k = 0; k < 40; ++k) {
    const fs::path csv = base / ("fit_" + std::to_string(k) + ".csv");
    {
      std::ofstream out(csv);
      out << "cycle,phi\n";
      for (int row = 0, n = static_cast<int>(pick(rng, 8)); row < n; ++row)
        out << row << "," << (pick(rng, 4) ? 0.6 + 0.01 * (1.0 - std::exp(-row)) : bad_value(rng)) << "\n";
    }
    app::FitOptions f;
    f.series = csv.string();
    f.out = (base / ("fit_" + std::to_string(k) + ".json")).string();
    const int code = app::fit_series(f);
    EXPECT_TRUE(code == 0 || code == 2) << "fit exit " << code;
  }
}

}  // namespace
}  // namespace tpd::test
