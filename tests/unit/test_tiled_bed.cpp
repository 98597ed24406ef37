// The scaling benchmark's bed (bench/tiled_bed.hpp): a small poured block (tests/cases/scaling_block_small.toml)
// mirrored into 2 x 2 blocks keeps its contacts per grain exactly (each side-wall contact becomes the
// contact with the grain's mirror image), and every copy of a grain feels the mirror image of the block
// grain's force, to round-off: two grains have half a rigid wall's E*, R* = r/2 and twice the overlap.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "app/run_command.hpp"
#include "bench/tiled_bed.hpp"
#include "coupling/stop_request.hpp"
#include "mechanics/contact_graph.hpp"

namespace tpd::test {
namespace {

namespace fs = std::filesystem;

double coordination(const mechanics::MechanicsSystem& s) {
  const mechanics::ContactGraph g = mechanics::build_contact_graph(s);
  return static_cast<double>(2 * g.pairs + (g.i.size() - g.pairs)) / static_cast<double>(s.particles.size());
}

TEST(TiledBed, MirroredBlocksKeepTheContactsAndMirrorTheForces) {
  const fs::path out = fs::temp_directory_path() / "tpd_tiled_bed";
  coupling::clear_stop_request();
  app::RunOptions o;
  o.case_file = TPD_SOURCE_DIR "/tests/cases/scaling_block_small.toml";
  o.out_dir = out.string();
  o.quiet = true;
  o.force = true;
  ASSERT_EQ(app::run_case(o), 0);
  const std::string frames = (out / "frames.h5").string();

  EXPECT_EQ(bench::block_grid(1), (std::pair<std::size_t, std::size_t>{1, 1}));
  EXPECT_EQ(bench::block_grid(10), (std::pair<std::size_t, std::size_t>{5, 2}));
  EXPECT_EQ(bench::block_grid(1000), (std::pair<std::size_t, std::size_t>{40, 25}));
  const mechanics::MechanicsSystem block = bench::tiled_bed(frames, 1);
  const mechanics::MechanicsSystem tiled = bench::tiled_bed(frames, 4);
  const std::size_t n = block.particles.size();
  ASSERT_EQ(n, 64u);
  ASSERT_EQ(tiled.particles.size(), 4 * n);
  // The block leans on its side walls: the mirrors have contacts to replace.
  std::size_t side = 0;
  for (std::size_t w = 1; w < block.walls.count(); ++w) side += mechanics::norm(block.walls.force(w)) > 0.0;
  ASSERT_EQ(side, 4u);
  EXPECT_DOUBLE_EQ(coordination(tiled), coordination(block));
  EXPECT_GT(coordination(block), 2.0);

  double f_max = 0.0;  // [N]
  for (const mechanics::Vec3& f : block.particles.force) f_max = std::max(f_max, mechanics::norm(f));
  for (std::size_t b = 0; b < 2; ++b)
    for (std::size_t a = 0; a < 2; ++a)
      for (std::size_t i = 0; i < n; ++i) {
        mechanics::Vec3 f = block.particles.force[i];
        if (a == 1) f.x = -f.x;
        if (b == 1) f.y = -f.y;
        const std::size_t k = (b * 2 + a) * n + i;
        EXPECT_LT(mechanics::norm(tiled.particles.force[k] - f), 1e-9 * f_max) << "block (" << a << ", " << b << ") grain " << i;
      }
}

}  // namespace
}  // namespace tpd::test
