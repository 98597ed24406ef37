// The small 2D steel bed (tests/cases/settle_2d_steel_small.toml): after settling and pressing with
// 100 N, the bottom wall carries the bed's weight plus the load within 1 % (side walls frictionless),
// and the load-driven top wall carries its load.
#include <gtest/gtest.h>

#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "mechanics/contact_graph.hpp"
#include "mechanics/observables.hpp"

namespace tpd::test {
namespace {

TEST(SettledBed, BottomWallCarriesWeightPlusLoad) {
  const io::Case c = io::load_case(TPD_SOURCE_DIR "/tests/cases/settle_2d_steel_small.toml");
  coupling::Scene scene = coupling::build_scene(c);
  const auto results = coupling::run_stages(scene, c, {});
  const mechanics::MechanicsSystem& s = scene.mechanics;
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].ended_by, coupling::StageEnd::ke_tolerance);
  EXPECT_EQ(results[1].ended_by, coupling::StageEnd::ke_tolerance);
  double weight = 0.0;  // [N]
  for (double m : s.particles.mass) weight += m * 9.81;
  const double load = 100.0;
  const auto& bottom = s.walls.planes[0];
  const auto& top = s.walls.planes[3];
  EXPECT_NEAR(-dot(bottom.force, bottom.normal) / (weight + load), 1.0, 0.01);
  EXPECT_NEAR(-dot(top.force, top.normal) / load, 1.0, 0.01);
  const mechanics::ContactGraph counts = mechanics::build_contact_graph(s);
  EXPECT_GT(counts.mean_coordination(), 2.5);  // a jammed 2D packing, not a loose pile
  EXPECT_LT(counts.mean_coordination(), 6.0);
}

}  // namespace
}  // namespace tpd::test
