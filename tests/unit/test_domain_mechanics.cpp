// The mechanics decomposed in space over MPI ranks (mechanics/domain_mechanics.hpp), run by ctest on 1-4
// ranks: collapsing 3D, rough-walled and load-pressed 2D beds give the serial stepper's state after 1500-2500
// steps (one rank: the same bits; several: 1e-10 of the largest force), a violently sliding bed 1e-7; the
// decomposed stage loop sees the serial loop's samples, frames and checkpoints; the bisection tiles space.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string>

#include "domain_bed_support.hpp"
#include "coupling/health_check.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "coupling/stop_request.hpp"
#include "mechanics/bisection.hpp"
#include "mechanics/contact_forces.hpp"
#include "mechanics/domain_mechanics.hpp"
#include "mechanics/verlet_stepper.hpp"
#include "numerics/mpi_session.hpp"
#include "numerics/rank_collectives.hpp"


namespace tpd::test {
namespace {

std::size_t sum_over_ranks(std::size_t mine) {
  double v[1] = {static_cast<double>(mine)};
  numerics::sum_over_ranks_in_place(v, numerics::world_size());
  return static_cast<std::size_t>(v[0]);
}

// Beds: the lattices of tests/cases/cycling_3d_glass_small.toml (a cylinder and a floor), its rough-walled
// twin (glued grains), both collapsing under 200 g, and settle_2d_steel_small.toml (four planes, the top one
// driven by a 100 N load; the lattice made tall, so the cuts are across the fall) under 2000 g: grains cross
// the cuts, lists are rebuilt, springs travel. The gathered state must match the serial stepper's: forces and
// torques within 1e-10 of the largest, positions within 1e-12 m, the walls' forces within 1e-10 relative, and
// 200 further steps of the gathered bed still agree. The same 2D bed driven sideways along its floor (grains
// slide across the cut in contact, with grain and wall springs): there the differences, round-off at first,
// grow about 30-fold per 250 steps (measured: 6e-11 to 6e-10 of the largest force after 1500 steps on 2-4
// ranks), so it is held to 1e-7; dropping the springs that travel with the migrants makes it 3e-2 to 2e-1
// on 3 and 4 ranks.
class DomainMechanics : public ::testing::TestWithParam<Bed> {
 protected:
  void SetUp() override {
    if (numerics::launched_by_mpirun()) numerics::ensure_mpi();
  }
};

TEST_P(DomainMechanics, GivesTheSerialStepperState) {
  const MechanicsSystem start = fallen_bed(GetParam());
  const std::uint64_t steps = GetParam().steps;
  MechanicsSystem serial = start;
  mechanics::advance(serial, steps);
  mechanics::DomainMechanics domain(start);
  domain.advance(steps);
  MechanicsSystem gathered = start;
  domain.gather(gathered);
  const mechanics::Particles &p = gathered.particles, &q = serial.particles;
  ASSERT_EQ(gathered.steps, serial.steps);
  const int ranks = domain.ranks();
  const mechanics::DomainStats st = domain.stats();
  const std::size_t migrated = sum_over_ranks(st.migrated);
  EXPECT_EQ(sum_over_ranks(st.owned), p.mobile);
  EXPECT_GT(st.rebuilds, 2u);  // the collapse rebuilds the lists
  if (ranks > 1) {
    EXPECT_GT(migrated, 0u);  // grains crossed the cuts, with their springs
    EXPECT_GT(st.ghosts, 0u);
  }
  if (ranks == 1) {
    EXPECT_TRUE(same_bits(p.position, q.position));
    EXPECT_TRUE(same_bits(p.velocity, q.velocity));
    EXPECT_TRUE(same_bits(p.force, q.force));
    EXPECT_TRUE(same_bits(p.torque, q.torque));
  }
  const double f_scale = largest(q.force), t_scale = largest(q.torque);
  if (numerics::world_rank() == 0)
    std::printf("%d ranks: |dF| %.2e of max |F|, |dT| %.2e of max |T|, |dx| %.2e m; rank 0: %zu owned, %zu ghosts, %zu "
                "rebuilds; %zu migrations over the ranks\n",
                ranks, largest_difference(p.force, q.force) / f_scale,
                t_scale > 0.0 ? largest_difference(p.torque, q.torque) / t_scale : 0.0,
                largest_difference(p.position, q.position), st.owned, st.ghosts, st.rebuilds, migrated);
  const double tol = GetParam().force_tolerance;
  EXPECT_LE(largest_difference(p.force, q.force), tol * f_scale) << f_scale;
  EXPECT_LE(largest_difference(p.torque, q.torque), tol * t_scale) << t_scale;
  EXPECT_LE(largest_difference(p.position, q.position), GetParam().position_tolerance);
  EXPECT_LE(largest_difference(p.angular_velocity, q.angular_velocity), tol * std::max(1.0, largest(q.angular_velocity)));
  for (std::size_t w = 0; w < serial.walls.count(); ++w) {
    const Vec3 a = gathered.walls.force(w), b = serial.walls.force(w);
    EXPECT_LE(norm(a - b), tol * std::max(norm(b), 1e-12)) << serial.walls.name(w);
  }
  for (std::size_t w = 0; w < serial.walls.planes.size(); ++w)
    EXPECT_NEAR(gathered.walls.planes[w].point.y, serial.walls.planes[w].point.y, 1e-13) << serial.walls.name(w);
  // The springs came back whole: the next steps of the gathered bed follow the serial ones.
  mechanics::advance(serial, 200);
  mechanics::advance(gathered, 200);
  EXPECT_LE(largest_difference(p.force, q.force), tol * largest(q.force));
  if (ranks == 1) {
    EXPECT_TRUE(same_bits(p.force, q.force));
  }
}

INSTANTIATE_TEST_SUITE_P(Beds, DomainMechanics,
                         ::testing::Values(Bed{"glass_3d", "cycling_3d_glass_small.toml", {"gravity.acceleration=[0.0, 0.0, -2000.0]"}},
                                           Bed{"rough_3d", "cycling_3d_glass_rough_small.toml", {"gravity.acceleration=[0.0, 0.0, -2000.0]"}},
                                           Bed{"steel_2d_loaded", "settle_2d_steel_small.toml",
                                               {"gravity.acceleration=[0.0, -20000.0, 0.0]", "particles.lattice.region_max=[0.02, 0.1, 0.0]"}, true, 0, 2500},
                                           Bed{"steel_2d_sliding", "settle_2d_steel_small.toml", {"gravity.acceleration=[-20000.0, -20000.0, 0.0]"}, false, 1500, 1500, 1e-7, 1e-10}),
                         [](const auto& info) { return info.param.name; });

// Every rank cuts its part from its own copy of the whole bed: copies that differ (here one grain moved by
// 1e-15 m on the last rank) are refused on every rank, not cut into boxes that lose or duplicate grains.
TEST(DomainMechanicsInput, RefusesWholeBedsThatDifferBetweenRanks) {
  if (numerics::launched_by_mpirun()) numerics::ensure_mpi();
  MechanicsSystem s = fallen_bed(Bed{"", "cycling_3d_glass_small.toml", {}, false, 0});
  { mechanics::DomainMechanics same(s); }  // the same copies: accepted
  if (numerics::world_size() == 1) GTEST_SKIP() << "needs several ranks";
  if (numerics::world_rank() == numerics::world_size() - 1) s.particles.position[7].x += 1e-15;
  EXPECT_THROW(mechanics::DomainMechanics differ(s), std::logic_error);
}

// The stage loop of a run on ranks (Scene::decomposed): a settle stage and a pressing stage of the 2D bed,
// decomposed, give the serial run's samples, frames and checkpoints (the whole bed gathered for each), the
// same stage ends and steps; a stop asked for at the same sample in both stops both at the same check with
// the same state. What the observers saw, at each step count, compared within 1e-12 m and 1e-9 N.
struct Seen {
  std::vector<std::pair<std::uint64_t, std::vector<Vec3>>> samples, frames, checkpoints;
  std::vector<coupling::StageResult> results;
};

Seen run_observed(bool decomposed, int stop_at_sample) {
  const io::Case c = io::load_case(std::string(TPD_SOURCE_DIR) + "/tests/cases/settle_2d_steel_small.toml",
                                   {"stages.0.max_time=0.01", "stages.0.min_time=0.01", "stages.1.max_time=0.0005",
                                    "stages.1.min_time=0.0005", "output.frame_interval=0.002", "output.series_interval=0.0005"});
  coupling::Scene scene = coupling::build_scene(c);
  scene.decomposed = decomposed;
  Seen seen;
  // The positions [m], then the forces [N] times 1e-3 m/N: the 1e-12 bound is 1e-9 N on a force (a checkpoint
  // or frame made from a stale whole would hold the forces of an earlier step).
  auto state = [](const coupling::Scene& sc) {
    std::vector<Vec3> v = sc.mechanics.particles.position;
    for (const Vec3& f : sc.mechanics.particles.force) v.push_back(1e-3 * f);
    return std::pair{sc.mechanics.steps, v};
  };
  coupling::StageObserver o = coupling::silent_observer();
  o.sample = [&](const coupling::Scene& sc) {
    seen.samples.push_back(state(sc));
    if (static_cast<int>(seen.samples.size()) == stop_at_sample) coupling::request_stop();
  };
  o.frame = [&](const coupling::Scene& sc) { seen.frames.push_back(state(sc)); };
  o.checkpoint = [&](const coupling::Scene& sc, const coupling::StageCursor&, const std::vector<coupling::StageResult>&, bool) {
    seen.checkpoints.push_back(state(sc));
  };
  // Every 7th check, and said by rank 0 alone (as the recorder's wall clock is): the ranks must agree on it.
  int asked = 0;
  o.checkpoint_due = [&] { return ++asked % 7 == 0 && numerics::world_rank() == 0; };
  seen.results = coupling::run_stages(scene, c, o);
  coupling::clear_stop_request();
  return seen;
}

// Every state in `part` is the state `all` holds at the same step count, within 1e-12 m.
void expect_seen_in(const std::vector<std::pair<std::uint64_t, std::vector<Vec3>>>& part,
                    const std::vector<std::pair<std::uint64_t, std::vector<Vec3>>>& all, const char* what) {
  for (const auto& [steps, x] : part) {
    const auto it = std::find_if(all.begin(), all.end(), [&](const auto& e) { return e.first == steps; });
    ASSERT_NE(it, all.end()) << what << " at step " << steps << " has no serial counterpart";
    EXPECT_LE(largest_difference(x, it->second), 1e-12) << what << " at step " << steps;
  }
}

// The agreement of a run on ranks (app/run_ranks.cpp's join_ranks): any rank's yes is every rank's.
bool any_rank(bool own) { return numerics::max_over_ranks({own ? 1 : 0})[0] != 0; }

TEST(DomainStages, ADecomposedRunSeesTheSerialRunsStates) {
  if (numerics::launched_by_mpirun()) numerics::ensure_mpi();
  coupling::share_stop_requests(any_rank);
  for (int stop_at : {0, 9}) {
    const Seen serial = run_observed(false, stop_at), ranks = run_observed(true, stop_at);
    ASSERT_EQ(serial.results.size(), ranks.results.size()) << stop_at;
    for (std::size_t k = 0; k < serial.results.size(); ++k) {
      EXPECT_EQ(serial.results[k].ended_by, ranks.results[k].ended_by) << k;
      EXPECT_EQ(serial.results[k].steps, ranks.results[k].steps) << k;
    }
    EXPECT_EQ(serial.samples.size(), ranks.samples.size());
    EXPECT_EQ(serial.frames.size(), ranks.frames.size());
    expect_seen_in(ranks.samples, serial.samples, "a sample");
    expect_seen_in(ranks.frames, serial.frames, "a frame");
    // The serial loop offers a checkpoint at every check, the decomposed one when it is due (or at a stop).
    EXPECT_GE(ranks.checkpoints.size(), stop_at ? 1u : 2u);
    expect_seen_in(ranks.checkpoints, serial.checkpoints, "a checkpoint");
    if (stop_at) {
      EXPECT_EQ(ranks.results.back().ended_by, coupling::StageEnd::interrupted);
      EXPECT_EQ(ranks.checkpoints.back().first, serial.checkpoints.back().first);
    }
  }
  coupling::share_stop_requests(nullptr);
}

// A grain shot down through the floor at 3e4 m/s, a finite state that passes the kinetic-energy test: the
// serial loop's health check (at every check, through the checkpoint) ends the run at the first check after
// it. The decomposed loop, whose checkpoints are rarer (here never due) and whose samples and frames come
// only at the stage's end, must end it at the same check: each rank checks its own part there.
std::string diverged_at(bool decomposed) {
  const io::Case c = io::load_case(std::string(TPD_SOURCE_DIR) + "/tests/cases/settle_2d_steel_small.toml",
                                   {"stages.0.max_time=0.01", "output.frame_interval=1.0", "output.series_interval=1.0"});
  coupling::Scene scene = coupling::build_scene(c);
  scene.decomposed = decomposed;
  mechanics::Particles& p = scene.mechanics.particles;
  std::size_t lowest = 0;
  for (std::size_t i = 0; i < p.mobile; ++i)
    if (p.position[i].y < p.position[lowest].y) lowest = i;
  p.velocity[lowest] = {0.0, -3e4, 0.0};  // [m/s]
  coupling::StageObserver o = coupling::silent_observer();
  o.checkpoint = [](const coupling::Scene&, const coupling::StageCursor&, const std::vector<coupling::StageResult>&, bool) {};
  o.checkpoint_due = [] { return false; };
  try {
    coupling::run_stages(scene, c, o);
  } catch (const coupling::Diverged& e) {
    return e.what();
  }
  return "";
}

TEST(DomainStages, ABrokenStateIsSeenAtTheCheckWhereItHappens) {
  if (numerics::launched_by_mpirun()) numerics::ensure_mpi();
  coupling::share_stop_requests(any_rank);
  const std::string serial = diverged_at(false), ranks = diverged_at(true);
  coupling::share_stop_requests(nullptr);
  if (numerics::world_rank() == 0) std::printf("serial: %s\nranks:  %s\n", serial.c_str(), ranks.c_str());
  ASSERT_NE(serial.find("the run diverged at t = "), std::string::npos) << serial;
  auto when = [](const std::string& what) { return what.substr(0, what.find(" in stage")); };
  EXPECT_EQ(when(ranks), when(serial));
}

TEST(Bisection, BoxesTileSpaceAndSplitEvenly) {
  std::vector<Vec3> x;
  for (int i = 0; i < 1000; ++i) x.push_back({std::fmod(i * 0.6180339887, 1.0), std::fmod(i * 0.7548776662, 1.0) * 3.0,
                                             std::fmod(i * 0.5698402910, 1.0) * 0.5});
  for (int ranks : {1, 2, 3, 4, 7}) {
    const mechanics::Bisection b(x, ranks, 3);
    ASSERT_EQ(b.ranks(), ranks);
    std::vector<std::size_t> count(static_cast<std::size_t>(ranks));
    for (const Vec3& p : x) {
      const int r = b.owner(p);
      ++count[static_cast<std::size_t>(r)];
      EXPECT_EQ(b.box(r).distance2(p), 0.0);  // in its owner's box
    }
    // Any point, inside the bed or far outside, lies in its owner's box.
    for (int i = 0; i < 200; ++i) {
      const Vec3 p{std::fmod(i * 0.37, 1.0) * 10.0 - 5.0, std::fmod(i * 0.91, 1.0) * 20.0 - 10.0, std::fmod(i * 0.13, 1.0) - 0.5};
      EXPECT_EQ(b.box(b.owner(p)).distance2(p), 0.0);
    }
    for (std::size_t c : count) EXPECT_NEAR(static_cast<double>(c), 1000.0 / ranks, 1.0) << ranks;
    EXPECT_LT(mechanics::imbalance(count), 1.01);
  }
  // The first cut of a bed three times as tall as wide is across y.
  const mechanics::Bisection two(x, 2, 3);
  EXPECT_LT(two.box(0).hi.y, 2.0);
  EXPECT_GT(two.box(0).hi.y, 1.0);
  // 2D: never across z.
  const mechanics::Bisection flat(x, 4, 2);
  for (int r = 0; r < 4; ++r) EXPECT_LT(flat.box(r).lo.z, -1e100);
}

}  // namespace
}  // namespace tpd::test
