// A random bed (issue 17): tests/cases/pour_3d_glass_small.toml places its grains by random sequential
// insertion: no two overlap, every grain is inside the walls, the same seed gives the same bits and
// another seed another packing, and none is crystalline (ten Wolde). Settled under gravity (150 grains,
// to keep the test short) it ends at rest with overlaps under 1 % of a radius, compacted from the inserted
// phi_bed under 0.3 to that of a random bed this shallow (0.45-0.64: below random close packing; a bed of
// about four layers in a cylinder 8 d across is mostly wall and surface, so its phi_bed stays under the
// bulk's) and under 5 % crystalline grains. Too small a region is refused by key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/crystalline_order.hpp"
#include "analysis/cylinder_packing.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "io/case_error.hpp"
#include "io/case_file.hpp"
#include "case_error_support.hpp"

namespace tpd::test {
namespace {

using mechanics::Vec3;
const char* pour_case = TPD_SOURCE_DIR "/tests/cases/pour_3d_glass_small.toml";
constexpr double cylinder_radius = 0.012;  // [m] the case's

// The largest overlap between two grains, relative to the smaller radius (0 when none touch).
double worst_overlap(const std::vector<Vec3>& x, const std::vector<double>& r) {
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      worst = std::max(worst, (r[i] + r[j] - norm(x[j] - x[i])) / std::min(r[i], r[j]));
  return worst;
}

TEST(RandomBed, InsertionPlacesGrainsApartInsideTheWalls) {
  const io::Case c = io::load_case(pour_case);
  const io::InitialPacking& p = *c.packing;
  ASSERT_EQ(p.positions.size(), 300u);
  EXPECT_LE(worst_overlap(p.positions, p.radii), 0.0);
  for (std::size_t i = 0; i < p.positions.size(); ++i) {
    const Vec3& x = p.positions[i];
    EXPECT_GE(x.z, p.radii[i]);
    EXPECT_LE(std::hypot(x.x, x.y) + p.radii[i], cylinder_radius);
  }
  const io::Case again = io::load_case(pour_case);
  EXPECT_TRUE(std::equal(p.positions.begin(), p.positions.end(), again.packing->positions.begin(),
                         [](const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }));
  const io::Case other = io::load_case(pour_case, {"particles.seed=11"});
  EXPECT_NE(other.packing->positions.front().x, p.positions.front().x);
  EXPECT_EQ(analysis::crystalline_order(p.positions, p.radii).count, 0u);
}

TEST(RandomBed, TooSmallARegionIsRefusedByKey) {
  expect_case_error(
      [] { io::load_case(pour_case, {"particles.insert.region_max=[0.012, 0.012, 0.004]", "particles.insert.max_attempts=200"}); },
      {"particles.count", "region_max"}, "300 grains in a 4 mm layer");
}

TEST(RandomBed, SettledItIsARandomPackingAtRest) {
  const io::Case c = io::load_case(pour_case, {"particles.count=150", "particles.insert.region_max=[0.012, 0.012, 0.03]"});
  coupling::Scene scene = coupling::build_scene(c);
  const analysis::CylinderPacking inserted = analysis::cylinder_packing(c.packing->positions, c.packing->radii, 0.0, 0.0,
                                                                        cylinder_radius, 0.0, 6e-3);
  EXPECT_LT(inserted.phi_bed, 0.3);
  const auto results = coupling::run_stages(scene, c, {});
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results.front().ended_by, coupling::StageEnd::ke_tolerance);
  const mechanics::Particles& p = scene.mechanics.particles;
  EXPECT_LT(worst_overlap(p.position, p.radius), 0.01);
  double d_mean = 0.0;
  for (double r : p.radius) d_mean += 2.0 * r / static_cast<double>(p.size());
  const analysis::CylinderPacking bed = analysis::cylinder_packing(p.position, p.radius, 0.0, 0.0, cylinder_radius, 0.0, 2.0 * d_mean);
  EXPECT_GT(bed.phi_bed, 0.45);
  EXPECT_LT(bed.phi_bed, 0.64);
  const analysis::CrystallineOrder order = analysis::crystalline_order(p.position, p.radius);
  EXPECT_LT(static_cast<double>(order.count) / static_cast<double>(p.size()), 0.05);
  std::cout << "settled: phi_bed " << bed.phi_bed << ", crystalline " << order.count << " of " << p.size() << "\n";
}

}  // namespace
}  // namespace tpd::test
