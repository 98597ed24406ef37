// frames.h5 and checkpoint.h5 written collectively from MPI ranks (io/frames_writer.hpp,
// app/run_checkpoint.hpp, parallel HDF5), run by ctest on 1-3 ranks: tests/cases/heat_2d_dynamic_small.toml's
// bed (100 grains, friction, conduction, expansion) is settled and heated on every rank alike, and each
// frame is written by all ranks together into one file and by rank 0 alone into another; then both, and a
// copy of the serial one on all ranks (a run begun on one rank resumed on R), are reopened at a
// checkpoint's count (a resume: the last frame dropped) and one more frame is appended. Every dataset of
// the three files holds the same bytes in the same shapes, the attributes agree, and the XDMF indexes are
// the same text but for the file's name. The checkpoint of that bed written by all ranks is the one rank
// 0 writes alone, byte for byte; rank 0's own lists (run/*) reach every rank, which writes its block of
// them (its texts are attributes, which parallel HDF5 takes from rank 0 anyway); it reads back as what was
// captured; and ranks whose states differ refuse to write one. On one rank (and without MPI) both writers
// take the serial path: that checks the resume and the files' contents, not the collective writes.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/run_checkpoint.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/frame_heat.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "io/case_file.hpp"
#include "io/checkpoint_bytes.hpp"
#include "io/frames_writer.hpp"
#include "io/h5.hpp"
#include "mechanics/contact_graph.hpp"
#include "numerics/fnv_digest.hpp"
#include "numerics/mpi_session.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;
namespace h5 = io::h5;

// Both writers of one frame: the shared one on every rank, the lone one on rank 0.
struct Writers {
  std::optional<io::FramesWriter> shared, alone;
  coupling::FrameHeatBuffers buffers;
  void write(const coupling::Scene& sc) {
    const mechanics::ContactGraph& g = mechanics::current_contacts(sc.mechanics);
    const io::FrameHeat heat = coupling::frame_heat(sc, g, buffers);
    shared->write(sc.mechanics, g, &heat);
    if (alone) alone->write(sc.mechanics, g, &heat);
  }
};

// A dataset's bytes as the file stores them, and its shape.
std::pair<std::vector<unsigned char>, std::vector<hsize_t>> bytes_of(const h5::Handle& file, const std::string& name) {
  const h5::Handle set = h5::open_dataset(file.id(), name);
  const h5::Handle type(H5Dget_type(set.id()), H5Tclose);
  const std::vector<hsize_t> dims = h5::dims_of(set);
  std::size_t values = 1;
  for (hsize_t n : dims) values *= n;
  std::vector<unsigned char> bytes(values * H5Tget_size(type.id()));
  if (values) h5::read_all(set, type.id(), bytes.data());
  return {bytes, dims};
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every dataset of a group of two HDF5 files holds the same bytes in the same shape.
void expect_same_datasets(const h5::Handle& a, const h5::Handle& b, const std::string& group, int ranks) {
  const h5::Handle ag = h5::open_group(a.id(), group), bg = h5::open_group(b.id(), group);
  ASSERT_EQ(h5::members(ag.id()), h5::members(bg.id())) << group;
  for (const std::string& name : h5::members(ag.id())) {
    const auto [x, xdims] = bytes_of(ag, name);
    const auto [y, ydims] = bytes_of(bg, name);
    EXPECT_EQ(xdims, ydims) << group << "/" << name;
    EXPECT_TRUE(x == y) << group << "/" << name << " holds other bytes when written from " << ranks << " ranks";
  }
}

struct RankFolder {
  int rank = 0, ranks = 1;
  fs::path dir;
  explicit RankFolder(const std::string& name) {
    numerics::ensure_mpi();
    rank = numerics::world_rank();
    ranks = numerics::world_size();
    dir = fs::temp_directory_path() / (name + "_" + std::to_string(ranks));
    if (rank == 0) {
      fs::remove_all(dir);
      fs::create_directories(dir);
    }
    numerics::max_over_ranks({0});  // the folder exists before any rank opens a file in it
  }
};

// The bed heated briefly, the same bits on every rank (each runs the stages serially).
io::Case short_heating() {
  io::Case c = io::load_case(std::string(TPD_SOURCE_DIR) + "/tests/cases/heat_2d_dynamic_small.toml");
  c.stages[1].duration = 2e-3;  // [s] a short heating: two macro-steps' growth
  return c;
}

TEST(FramesOnRanks, TheCollectiveFileIsTheSerialOneByteForByte) {
  const RankFolder folder("tpd_frames_ranks");
  const int rank = folder.rank, ranks = folder.ranks;
  const fs::path& dir = folder.dir;
  const io::Case c = short_heating();
  coupling::Scene scene = coupling::build_scene(c);
  const io::RankShare share{rank, ranks};
  const auto path = [&](const char* name, const char* ext) { return (dir / (std::string(name) + ext)).string(); };
  Writers w;
  w.shared.emplace(path("shared", ".h5"), path("shared", ".xmf"), scene.mechanics, true, share);
  if (rank == 0) w.alone.emplace(path("alone", ".h5"), path("alone", ".xmf"), scene.mechanics, true);
  // Every rank runs the same stages serially (the same bits everywhere), and writes each frame.
  coupling::StageObserver observer = coupling::silent_observer();
  observer.frame = [&w](const coupling::Scene& sc) { w.write(sc); };
  coupling::run_stages(scene, c, observer);
  const std::size_t frames = w.shared->frames();
  ASSERT_GE(frames, 3u);
  EXPECT_GT(mechanics::current_contacts(scene.mechanics).size(), 100u);  // a bed's contacts to split
  w.shared.reset();
  w.alone.reset();
  // The serial file, resumed on all ranks (a run stopped on one rank goes on on R): a copy of it.
  if (rank == 0) fs::copy_file(path("alone", ".h5"), path("from_one", ".h5"));
  numerics::max_over_ranks({0});
  // A resume at the checkpoint before the last frame: that frame goes, and the bed's last state follows.
  w.shared.emplace(path("shared", ".h5"), path("shared", ".xmf"), scene.mechanics, true, frames - 1, share);
  std::optional<io::FramesWriter> from_one;
  from_one.emplace(path("from_one", ".h5"), path("from_one", ".xmf"), scene.mechanics, true, frames - 1, share);
  if (rank == 0) w.alone.emplace(path("alone", ".h5"), path("alone", ".xmf"), scene.mechanics, true, frames - 1);
  scene.mechanics.time += 1e-3;  // [s] a later frame of the same bed
  w.write(scene);
  {
    const mechanics::ContactGraph& g = mechanics::current_contacts(scene.mechanics);
    const io::FrameHeat heat = coupling::frame_heat(scene, g, w.buffers);
    from_one->write(scene.mechanics, g, &heat);
  }
  EXPECT_EQ(w.shared->frames(), frames);
  w.shared.reset();
  w.alone.reset();
  from_one.reset();
  numerics::max_over_ranks({0});  // every rank has closed the shared files
  if (rank != 0) return;

  const h5::Handle a = h5::open_file(path("alone", ".h5"), false), b = h5::open_file(path("shared", ".h5"), false),
                   one = h5::open_file(path("from_one", ".h5"), false);
  EXPECT_EQ(h5::members(a.id()), h5::members(b.id()));
  const h5::Handle ac = h5::open_group(a.id(), "contacts"), bc = h5::open_group(b.id(), "contacts");
  EXPECT_EQ(h5::members(ac.id()), h5::members(bc.id()));
  std::vector<std::string> names;
  for (const std::string& m : h5::members(a.id()))
    if (m != "contacts") names.push_back(m);
  for (const std::string& m : h5::members(ac.id())) names.push_back("contacts/" + m);
  EXPECT_GE(names.size(), 17u);
  for (const std::string& name : names) {
    const auto [x, xdims] = bytes_of(a, name);
    const auto [y, ydims] = bytes_of(b, name);
    EXPECT_EQ(xdims, ydims) << name;
    EXPECT_TRUE(x == y) << name << " holds other bytes when written from " << ranks << " ranks";
    const auto [z, zdims] = bytes_of(one, name);
    EXPECT_EQ(xdims, zdims) << name;
    EXPECT_TRUE(x == z) << name << " holds other bytes when a serial file is resumed on " << ranks << " ranks";
  }
  EXPECT_EQ(h5::rows_of(h5::open_dataset(b.id(), "time")), frames);
  EXPECT_EQ(h5::text_attributes(a.id()), h5::text_attributes(b.id()));
  int dim_a = 0, dim_b = 0;
  h5::read_attribute(a.id(), "dimension", H5T_NATIVE_INT, &dim_a);
  h5::read_attribute(b.id(), "dimension", H5T_NATIVE_INT, &dim_b);
  EXPECT_EQ(dim_a, dim_b);
  double g_a[3], g_b[3];
  h5::read_attribute(a.id(), "gravity", H5T_NATIVE_DOUBLE, g_a);
  h5::read_attribute(b.id(), "gravity", H5T_NATIVE_DOUBLE, g_b);
  EXPECT_EQ(std::memcmp(g_a, g_b, sizeof g_a), 0);
  std::string index = text_of(path("shared", ".xmf"));
  for (std::size_t at = index.find("shared.h5"); at != std::string::npos; at = index.find("shared.h5", at))
    index.replace(at, 9, "alone.h5");
  EXPECT_EQ(index, text_of(path("alone", ".xmf")));
  fs::remove_all(dir);
}

// tpd's chunked datasets get their space as they grow (what writes from several ranks need); HDF5's
// default, which older frames.h5 files have, is refused by a resume on several ranks.
TEST(H5Datasets, AreAllocatedEarly) {
  const fs::path file = fs::temp_directory_path() / ("tpd_alloc_" + std::to_string(numerics::world_rank()) + ".h5");
  {
    const h5::Handle f = h5::create_file(file.string());
    EXPECT_TRUE(h5::allocated_early(h5::create_dataset(f.id(), "ours", H5T_NATIVE_DOUBLE, {0, 3}, {64, 3})));
    const h5::Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    const hsize_t dims[2] = {0, 3}, max[2] = {H5S_UNLIMITED, 3}, chunk[2] = {64, 3};
    H5Pset_chunk(props.id(), 2, chunk);
    const h5::Handle space(H5Screate_simple(2, dims, max), H5Sclose);
    const h5::Handle plain(H5Dcreate2(f.id(), "plain", H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, props.id(), H5P_DEFAULT),
                           H5Dclose);
    EXPECT_FALSE(h5::allocated_early(plain));
  }
  fs::remove(file);
}

// What rank 0 sends the others: every entry back as it was, and the digest is the bytes'.
TEST(CheckpointBytes, GoBackToTheSameEntriesAndDigestAsTheirBytes) {
  io::CheckpointData d;
  d.reals["a/b"] = {1.0, -0.0, 1e-300, 3.5};
  d.reals["empty"] = {};
  d.integers["n"] = {-1, 0, 1LL << 40};
  d.texts["case_text"] = std::string("two\nlines and a \0 inside", 25);
  d.texts["none"] = "";
  const std::vector<char> bytes = io::checkpoint_bytes(d);
  const io::CheckpointData back = io::checkpoint_from_bytes(bytes);
  EXPECT_EQ(back.reals, d.reals);
  EXPECT_EQ(back.integers, d.integers);
  EXPECT_EQ(back.texts, d.texts);
  numerics::Fnv1a h;
  h.mix(bytes.data(), bytes.size());
  EXPECT_EQ(io::checkpoint_digest(d), h.value());
  d.reals["a/b"][1] = 0.0;  // -0.0 and 0.0: other bits, another digest
  EXPECT_NE(io::checkpoint_digest(d), h.value());
  EXPECT_THROW(io::checkpoint_from_bytes(std::vector<char>(bytes.begin(), bytes.end() - 3)), std::invalid_argument);
}

TEST(CheckpointOnRanks, TheCollectiveFileIsTheSerialOneAndReadsBack) {
  const RankFolder folder("tpd_checkpoint_ranks");
  const int rank = folder.rank, ranks = folder.ranks;
  const io::Case c = short_heating();
  coupling::Scene scene = coupling::build_scene(c);
  const std::vector<coupling::StageResult> done = coupling::run_stages(scene, c, coupling::silent_observer());
  coupling::StageCursor cursor;
  cursor.stage = c.stages.size();
  // What only the recorder (rank 0) knows: the other ranks pass nothing and write rank 0's entries.
  io::CheckpointData own;
  if (rank == 0) {
    own.texts["case_text"] = "the case, as rank 0 read it";
    own.reals["run/values"] = {1.5, -2.0, 3.25};
    own.integers["run/counts"] = {7, 8, 9};
  }
  const fs::path shared = folder.dir / "shared", alone = folder.dir / "alone";
  if (rank == 0) fs::create_directories(shared), fs::create_directories(alone);
  numerics::max_over_ranks({0});
  app::write_run_checkpoint(shared, scene, cursor, done, own, {rank, ranks});
  if (rank == 0) app::write_run_checkpoint(alone, scene, cursor, done, own, {});
  numerics::max_over_ranks({0});
  if (rank == 0) {
    const h5::Handle a = h5::open_file((alone / "checkpoint.h5").string(), false),
                     b = h5::open_file((shared / "checkpoint.h5").string(), false);
    for (const char* group : {"reals", "integers"}) expect_same_datasets(a, b, group, ranks);
    const h5::Handle at = h5::open_group(a.id(), "texts"), bt = h5::open_group(b.id(), "texts");
    EXPECT_EQ(h5::text_attributes(at.id()), h5::text_attributes(bt.id()));
    EXPECT_FALSE(fs::exists(shared / "checkpoint.h5.tmp"));
    const io::CheckpointData back = io::read_checkpoint((shared / "checkpoint.h5").string());
    io::CheckpointData captured;
    coupling::capture_scene(scene, captured);
    EXPECT_EQ(back.real("particles/position"), captured.real("particles/position"));
    EXPECT_EQ(back.real("thermal/temperature"), captured.real("thermal/temperature"));
    EXPECT_EQ(back.text("case_text"), "the case, as rank 0 read it");
    EXPECT_EQ(back.integer("run/counts"), (std::vector<std::int64_t>{7, 8, 9}));
    EXPECT_GT(back.real("particles/position").size(), 200u);
  }
  if (ranks > 1) {
    // Rank 1's bed a little warmer: the ranks' states differ, and every rank refuses the checkpoint.
    scene.thermal->temperature[0] += rank == 1 ? 1e-9 : 0.0;
    EXPECT_THROW(app::write_run_checkpoint(folder.dir / "differ", scene, cursor, done, own, {rank, ranks}), std::logic_error);
  }
  numerics::max_over_ranks({0});
  if (rank == 0) fs::remove_all(folder.dir);
}

}  // namespace
}  // namespace tpd::test
