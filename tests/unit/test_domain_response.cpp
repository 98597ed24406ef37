// A heat stage's mechanics on MPI ranks (mechanics/stage_decomposition.hpp), run by ctest on 1-3 ranks:
// tests/cases/heat_2d_dynamic_small.toml's bed, settled serially, is heated for 5 ms with the grains growing
// in real time over each macro-step's DEM steps; the run decomposed in space (Scene::decomposed) gives the
// serial run's grains, radii and temperatures: the same bits on one rank; on several, positions within
// 1e-12 m, radii within 1e-13 m and temperatures within the case's CVODE tolerance (5e-6 K). The same for
// tests/cases/column_expansion.toml's quasi-static relaxations (FIRE, damped) at 4 macro-steps. And the
// stage's one decomposition (mechanics/stage_decomposition.hpp) over relaxations and steps: one cut.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "coupling/checkpoint.hpp"
#include "domain_bed_support.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "mechanics/contact_forces.hpp"
#include "mechanics/stage_decomposition.hpp"
#include "numerics/mpi_session.hpp"
#include "numerics/rank_collectives.hpp"

namespace tpd::test {
namespace {

struct Heated {
  std::vector<Vec3> position;      // [m] by grain id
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
  // By grain id (the slots' order is each run's own).
  const mechanics::Particles& p = scene.mechanics.particles;
  const Eigen::VectorXd& T = scene.thermal->temperature;
  h.position.resize(p.size());
  h.radius.resize(p.size());
  h.temperature.assign(T.data(), T.data() + T.size());  // the grains' nodes first, by slot
  for (std::size_t i = 0; i < p.size(); ++i) {
    h.position[p.id[i]] = p.position[i];
    h.radius[p.id[i]] = p.radius[i];
    h.temperature[p.id[i]] = T[static_cast<Eigen::Index>(i)];
  }
  h.substeps = scene.coupling->stats.substeps;
  h.macro_steps = scene.coupling->stats.macro_steps;
  return h;
}

// The heat stages' mechanics on ranks against the serial run's: a case, its overrides, and what the
// differences on several ranks are held to (one rank: the same bits).
struct StageCase {
  std::string name, file;
  std::vector<std::string> sets;
  double position, radius, temperature;  // [m], [m], [K]
  double growth;                         // [m] the least growth of the largest grain's radius: the response happened
  bool same_substeps;  // dynamic: the macro-steps' DEM steps; a relaxation's substeps depend on its sums' order
};

std::ostream& operator<<(std::ostream& os, const StageCase& c) { return os << c.name; }

class DomainResponse : public ::testing::TestWithParam<StageCase> {
 protected:
  void SetUp() override {
    if (numerics::launched_by_mpirun()) numerics::ensure_mpi();
  }
};

TEST_P(DomainResponse, HeatStagesOnRanksGiveTheSerialRun) {
  const StageCase& sc = GetParam();
  const io::Case c = io::load_case(std::string(TPD_SOURCE_DIR) + "/tests/cases/" + sc.file, sc.sets);
  const Settled settled = settle(c);
  const Heated serial = heat(c, settled, false), ranks = heat(c, settled, true);
  ASSERT_EQ(serial.results.size(), c.stages.size());
  ASSERT_EQ(ranks.results.size(), c.stages.size());
  // The same macro-steps and DEM steps, ending on the same clock (the ranks' clock, a sum of their steps,
  // must not leak into the stage loop's: it once added a macro-step of one DEM step at the end).
  if (sc.same_substeps || numerics::world_size() == 1) {
    EXPECT_EQ(ranks.substeps, serial.substeps);
  }
  EXPECT_EQ(ranks.macro_steps, serial.macro_steps);
  for (std::size_t k = 1; k < c.stages.size(); ++k) {
    EXPECT_EQ(ranks.results[k].ended_by, serial.results[k].ended_by) << k;
    EXPECT_EQ(ranks.results[k].end_time, serial.results[k].end_time) << k;
    EXPECT_EQ(ranks.results[k].steps, serial.results[k].steps) << k;
  }
  // The response happened: the heated grains grew by far more than the differences allowed below.
  double growth = 0.0;  // [m] the largest growth over the heat stage
  const std::vector<double> settled_radius = [&] {
    coupling::Scene scene = coupling::build_scene(c);
    coupling::restore_scene(scene, settled.state);
    const mechanics::Particles& p = scene.mechanics.particles;
    std::vector<double> by_id(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) by_id[p.id[i]] = p.radius[i];
    return by_id;
  }();
  for (std::size_t i = 0; i < serial.radius.size(); ++i) growth = std::max(growth, serial.radius[i] - settled_radius[i]);
  const double dx = largest_difference(serial.position, ranks.position);
  const double dr = largest_difference(serial.radius, ranks.radius);
  const double dT = largest_difference(serial.temperature, ranks.temperature);
  if (numerics::world_rank() == 0)
    std::printf("%s, %d ranks: growth %.3g m, %ld DEM steps or substeps; positions %.3g m, radii %.3g m, temperatures %.3g K apart\n",
                sc.name.c_str(), numerics::world_size(), growth, serial.substeps, dx, dr, dT);
  EXPECT_GT(growth, sc.growth);
  if (numerics::world_size() == 1) {
    EXPECT_EQ(dx, 0.0);
    EXPECT_EQ(dr, 0.0);
    EXPECT_EQ(dT, 0.0);
  } else {
    EXPECT_LE(dx, sc.position);
    EXPECT_LE(dr, sc.radius);
    EXPECT_LE(dT, sc.temperature);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, DomainResponse,
    ::testing::Values(
        // Measured on 2 ranks with a cut per macro-step: 1.0e-13 m, 8.6e-15 m, 3.3e-7 K; with the stage's one
        // decomposition the same bits on 2 ranks, 1.7e-18 m on 3 and 4. The temperatures are held to the case's
        // CVODE tolerance, rtol 1e-8 of the hottest 500 K: a contact's conductance goes as the square root of its
        // overlap (about 1e-7 m), so round-off in the positions moves the heat flows by more than the grains.
        StageCase{"dynamic", "heat_2d_dynamic_small.toml", {}, 1e-12, 1e-13, 5e-6, 1e-7, true},
        // Strang's split with CVODE started again after every new network, so that a network rebuilt on the
        // ranks where the serial run keeps its own shows (the completed whole must not look new to the heat
        // side): without that, one rank ended 6.3 K and 6.9e-7 m from the serial run. Here round-off grows
        // about a thousandfold per millisecond (2 ranks: 8e-16 m at 3 ms, 7.8e-13 m at 4 ms), so 2, 3 and 4
        // ranks all end 1.76e-9 m, 3.0e-10 m and 0.012 K from the serial run (the same figures on each, as a
        // discrete event would give: a contact made a step earlier; the same with the whole gathered at
        // every macro-step, and under Strang alone, with CVODE carrying on). Held to 10 times that.
        StageCase{"dynamic_strang_reinit", "heat_2d_dynamic_small.toml",
                  {"coupling.splitting=strang", "coupling.cvode_after_rebuild=reinit"}, 2e-8, 3e-9, 0.12, 1e-7, true},
        // Checks every 1 ms: the whole completed there, the grains put in spatial order when due (serially
        // and on the ranks alike, where a new order makes the decomposition cut again). Measured: the same
        // bits on 1 and 2 ranks, 1.8e-15 m on 3.
        StageCase{"dynamic_checked", "heat_2d_dynamic_small.toml", {"stages.1.check_interval=1e-3"}, 1e-12, 1e-13, 5e-6,
                  1e-7, true},
        // The column's relaxation (FIRE with density scaling to 1e-9 of every grain's load) at each of 4
        // macro-steps, and the damped method's. Measured on 2-4 ranks: FIRE 1.9e-15 to 2.9e-15 m, 3e-17 to
        // 3e-16 m, 3.5e-9 to 3.5e-8 K (its substeps differ from the serial ones); damped the same bits. Held to
        // mpi_run's bounds for this case's frames.
        StageCase{"quasi_static_fire", "column_expansion.toml", {}, 1e-12, 1e-13, 1e-6, 1e-6, false},
        StageCase{"quasi_static_damped", "column_expansion.toml", {"coupling.relaxation=damped"}, 1e-12, 1e-13, 1e-6, 1e-6, false}),
    [](const auto& info) { return info.param.name; });

// StageDecomposition itself: the column, settled, grows three times by 1e-4 of its radii and is relaxed
// after each (as a quasi-static heat stage does), serially and on one decomposition kept over the three; then
// 200 DEM steps with a ramp. One cut for all of it; the grains where the serial ones are (1e-12 m); after
// complete(), the serial forces (1e-9 of the largest); a force pass on the whole makes the next call cut again.
TEST(StageDecomposition, KeepsOneCutOverAStagesRelaxationsAndSteps) {
  if (numerics::launched_by_mpirun()) numerics::ensure_mpi();
  const io::Case c = io::load_case(std::string(TPD_SOURCE_DIR) + "/tests/cases/column_expansion.toml");
  const Settled settled = settle(c);
  coupling::Scene scene = coupling::build_scene(c);
  coupling::restore_scene(scene, settled.state);
  mechanics::MechanicsSystem serial = scene.mechanics, whole = scene.mechanics;
  mechanics::RelaxOptions o;
  o.method = mechanics::RelaxMethod::fire;
  o.density_scaling = true;
  o.force_tolerance = 1e-9;
  mechanics::StageDecomposition ranks;
  auto grow = [](mechanics::MechanicsSystem& s, double by) {
    for (std::size_t i = 0; i < s.particles.mobile; ++i) s.particles.set_radius(i, (1.0 + by) * s.particles.radius[i]);
    s.forces_valid = false;
  };
  for (int k = 0; k < 3; ++k) {
    grow(serial, 1e-4);
    grow(whole, 1e-4);
    const mechanics::RelaxResult a = mechanics::relax(serial, o), b = ranks.relax(whole, o);
    EXPECT_TRUE(a.converged) << k;
    EXPECT_TRUE(b.converged) << k;
    EXPECT_FALSE(whole.forces_valid) << "the whole's forces are the ranks' until complete()";
    EXPECT_LE(largest_difference(serial.particles.position, whole.particles.position), 1e-12) << k;
    EXPECT_EQ(whole.particles.radius, serial.particles.radius) << k;
  }
  mechanics::RadiusRamp ramp;  // by grain id
  const mechanics::Particles& sp = serial.particles;
  ramp.from.resize(sp.mobile);
  ramp.to.resize(sp.mobile);
  for (std::size_t i = 0; i < sp.mobile; ++i) {
    ramp.from[sp.id[i]] = sp.radius[i];
    ramp.to[sp.id[i]] = (1.0 + 1e-5) * sp.radius[i];
  }
  mechanics::advance_ramped(serial, ramp, 200);
  ranks.advance(whole, 200, &ramp);
  EXPECT_EQ(ranks.cuts(), 1u);
  ranks.complete(whole);
  EXPECT_TRUE(whole.forces_valid);
  EXPECT_EQ(whole.time, serial.time);
  EXPECT_EQ(whole.steps, serial.steps);
  EXPECT_LE(largest_difference(serial.particles.position, whole.particles.position), 1e-12);
  double fmax = 0.0;
  for (const Vec3& f : serial.particles.force) fmax = std::max({fmax, std::abs(f.x), std::abs(f.y), std::abs(f.z)});
  EXPECT_LE(largest_difference(serial.particles.force, whole.particles.force), 1e-9 * fmax);
  // The whole changed behind the decomposition's back (a force pass): the next call cuts it again.
  mechanics::compute_forces(whole);
  grow(whole, 1e-4);
  ranks.relax(whole, o);
  EXPECT_EQ(ranks.cuts(), 2u);
}

}  // namespace
}  // namespace tpd::test
