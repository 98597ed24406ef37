// A heat stage's dynamic response on MPI ranks (mechanics/domain_advance.hpp), run by ctest on 1-3 ranks:
// tests/cases/heat_2d_dynamic_small.toml's bed, settled serially, is heated for 5 ms with the grains growing
// in real time over each macro-step's DEM steps; the run decomposed in space (Scene::decomposed) gives the
// serial run's grains, radii and temperatures: the same bits on one rank; on several, positions within
// 1e-12 m, radii within 1e-13 m and temperatures within the case's CVODE tolerance (5e-6 K).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "coupling/checkpoint.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "numerics/mpi_session.hpp"
#include "numerics/rank_collectives.hpp"

namespace tpd::test {
namespace {

using mechanics::Vec3;

const char* case_file = TPD_SOURCE_DIR "/tests/cases/heat_2d_dynamic_small.toml";

struct Heated {
  std::vector<Vec3> position;      // [m] by slot
  std::vector<double> radius;      // [m]
  std::vector<double> temperature; // [K]
  std::vector<coupling::StageResult> results;
  long substeps = 0, macro_steps = 0;  // the response's DEM steps, the split's macro-steps
};

// The settled bed (stage 0 run serially, the same bits on every rank) and the settle's result.
struct Settled {
  io::CheckpointData state;
  std::vector<coupling::StageResult> results;
};

Settled settle(const io::Case& c) {
  io::Case settle_only = c;
  settle_only.stages.resize(1);
  coupling::Scene scene = coupling::build_scene(c);
  Settled s;
  s.results = coupling::run_stages(scene, settle_only, coupling::silent_observer());
  coupling::capture_scene(scene, s.state);
  return s;
}

Heated heat(const io::Case& c, const Settled& settled, bool decomposed) {
  coupling::Scene scene = coupling::build_scene(c);
  coupling::restore_scene(scene, settled.state);
  scene.decomposed = decomposed;
  coupling::StageCursor at_heat;
  at_heat.stage = 1;
  at_heat.start_time = scene.mechanics.time;
  Heated h;
  h.results = coupling::run_stages(scene, c, coupling::silent_observer(), &at_heat, settled.results);
  const mechanics::Particles& p = scene.mechanics.particles;
  h.position = p.position;
  h.radius = p.radius;
  h.temperature.assign(scene.thermal->temperature.data(), scene.thermal->temperature.data() + scene.thermal->temperature.size());
  h.substeps = scene.coupling->stats.substeps;
  h.macro_steps = scene.coupling->stats.macro_steps;
  return h;
}

double largest_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max({m, std::abs(a[i].x - b[i].x), std::abs(a[i].y - b[i].y), std::abs(a[i].z - b[i].z)});
  return m;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

TEST(DomainResponse, AHeatStagesDynamicResponseOnRanksIsTheSerialOne) {
  if (numerics::launched_by_mpirun()) numerics::ensure_mpi();
  const io::Case c = io::load_case(case_file);
  const Settled settled = settle(c);
  const Heated serial = heat(c, settled, false), ranks = heat(c, settled, true);
  ASSERT_EQ(serial.results.size(), 2u);
  ASSERT_EQ(ranks.results.size(), 2u);
  EXPECT_EQ(ranks.results[1].ended_by, serial.results[1].ended_by);
  // The same macro-steps and DEM steps, ending on the same clock (the ranks' clock, a sum of their steps,
  // must not leak into the stage loop's: it once added a macro-step of one DEM step at the end).
  EXPECT_EQ(ranks.substeps, serial.substeps);
  EXPECT_EQ(ranks.macro_steps, serial.macro_steps);
  EXPECT_EQ(ranks.results[1].end_time, serial.results[1].end_time);
  EXPECT_EQ(ranks.results[1].steps, serial.results[1].steps);
  // The response happened: the heated grains grew by far more than the differences allowed below.
  double growth = 0.0;  // [m] the largest growth over the heat stage
  const std::vector<double> settled_radius = [&] {
    coupling::Scene scene = coupling::build_scene(c);
    coupling::restore_scene(scene, settled.state);
    return scene.mechanics.particles.radius;
  }();
  for (std::size_t i = 0; i < serial.radius.size(); ++i) growth = std::max(growth, serial.radius[i] - settled_radius[i]);
  const double dx = largest_difference(serial.position, ranks.position);
  const double dr = largest_difference(serial.radius, ranks.radius);
  const double dT = largest_difference(serial.temperature, ranks.temperature);
  if (numerics::world_rank() == 0)
    std::printf("%d ranks: growth %.3g m, %ld DEM steps; positions %.3g m, radii %.3g m, temperatures %.3g K apart\n",
                numerics::world_size(), growth, serial.substeps, dx, dr, dT);
  EXPECT_GT(growth, 1e-7);
  if (numerics::world_size() == 1) {
    EXPECT_EQ(dx, 0.0);
    EXPECT_EQ(dr, 0.0);
    EXPECT_EQ(dT, 0.0);
  } else {
    // Measured on 2 ranks: 1.0e-13 m, 8.6e-15 m, 3.3e-7 K (on 3 and 4 ranks this bed's sums happen to keep
    // their order: the same bits). The temperatures are held to the case's CVODE tolerance, rtol 1e-8 of
    // the hottest 500 K: a contact's conductance goes as the square root of its overlap (about 1e-7 m),
    // so round-off in the positions moves the heat flows by more than it moves the grains.
    EXPECT_LE(dx, 1e-12);
    EXPECT_LE(dr, 1e-13);
    EXPECT_LE(dT, 5e-6);
  }
}

}  // namespace
}  // namespace tpd::test
