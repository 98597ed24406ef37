// Grains kept in spatial order (mechanics/spatial_sort.hpp) change no physics: a pour of 200 grains
// into a rough-walled cylinder (glued grains on the floor and the side, friction, gravity) advanced with
// its grains shuffled and sorted equals the same pour advanced as built, grain by grain through the ids,
// to round-off (the sums run in another order) over 400 steps with a sort every 100; and the sorted order
// does follow the cells. (A pair whose grains swap roles must have its spring reversed: without that,
// the forces differed by 2 % after one step.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "coupling/scene.hpp"
#include "io/case_file.hpp"
#include "mechanics/contact_forces.hpp"
#include "mechanics/spatial_sort.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::mechanics {
namespace {

MechanicsSystem pour() {
  const io::Case c = io::load_case(TPD_SOURCE_DIR "/tests/cases/cycling_3d_glass_rough_small.toml");
  MechanicsSystem s = coupling::build_scene(c).mechanics;
  while (s.time < 0.08) advance(s, 1000);  // [s] the grains fall onto the floor and each other: contacts and springs
  return s;
}

// Where grain `id` sits in s.
std::vector<std::size_t> slots(const Particles& p) {
  std::vector<std::size_t> at(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) at[p.id[k]] = k;
  return at;
}

TEST(SpatialSort, ShuffledAndSortedGrainsMoveAsTheBuiltOnes) {
  MechanicsSystem built = pour();
  MechanicsSystem sorted = built;
  const std::size_t n = built.particles.size(), mobile = built.particles.mobile;
  ASSERT_GT(built.particles.glued(), 0u);
  std::size_t springs = 0;
  for (const Vec3& h : built.neighbors.history) springs += dot(h, h) > 0.0;
  ASSERT_GT(springs, 20u);  // the pour has sticking contacts whose springs must move with their pairs
  // Shuffle the moving and the glued grains among themselves, then sort.
  std::vector<std::uint32_t> shuffle(n);
  std::iota(shuffle.begin(), shuffle.end(), 0u);
  std::mt19937 rng(3);
  std::shuffle(shuffle.begin(), shuffle.begin() + static_cast<long>(mobile), rng);
  std::shuffle(shuffle.begin() + static_cast<long>(mobile), shuffle.end(), rng);
  apply_order(sorted, shuffle);
  sort_spatially(sorted);
  EXPECT_NE(sorted.particles.id, built.particles.id);
  for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(k >= mobile, sorted.particles.id[k] >= mobile) << "slot " << k;

  for (int block = 0; block < 4; ++block) {
    advance(built, 100);
    advance(sorted, 100);
    sort_spatially(sorted);  // every so often, as a run would
  }
  const Particles& a = built.particles;
  const Particles& b = sorted.particles;
  const std::vector<std::size_t> at = slots(b);
  double v_max = 0.0, f_max = 0.0;  // [m/s], [N]
  for (std::size_t i = 0; i < n; ++i) v_max = std::max(v_max, norm(a.velocity[i])), f_max = std::max(f_max, norm(a.force[i]));
  ASSERT_GT(v_max, 1e-3);  // still moving: the comparison means something
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = at[i];
    ASSERT_EQ(b.id[k], a.id[i]);
    EXPECT_LT(norm(a.position[i] - b.position[k]), 1e-12) << "grain " << i;  // [m] of a d = 3 mm grain
    EXPECT_LT(norm(a.velocity[i] - b.velocity[k]), 1e-9 * v_max) << "grain " << i;
    EXPECT_LT(norm(a.force[i] - b.force[k]), 1e-9 * f_max) << "grain " << i;
    EXPECT_EQ(a.radius[i], b.radius[k]);
  }
  for (std::size_t w = 0; w < built.walls.count(); ++w)
    EXPECT_LT(norm(built.walls.force(w) - sorted.walls.force(w)), 1e-9 * f_max) << "wall " << w;
}

TEST(SpatialSort, SortedGrainsFollowTheCellsRowByRow) {
  MechanicsSystem s = pour();
  sort_spatially(s);
  const Particles& p = s.particles;
  const double edge = 0.5 * (2.0 * *std::max_element(p.radius.begin(), p.radius.end()) + s.neighbors.skin());  // [m] the bins
  double lo_z = p.position[0].z;
  for (const Vec3& x : p.position) lo_z = std::min(lo_z, x.z);
  // Among the moving grains (and among the glued ones) the cell layer z never decreases.
  for (std::size_t k = 1; k < p.size(); ++k) {
    if (k == p.mobile) continue;
    EXPECT_LE(std::floor((p.position[k - 1].z - lo_z) / edge), std::floor((p.position[k].z - lo_z) / edge)) << "slot " << k;
  }
}

}  // namespace
}  // namespace tpd::mechanics
