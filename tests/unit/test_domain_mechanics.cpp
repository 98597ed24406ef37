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

#include "coupling/health_check.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "coupling/stop_request.hpp"
#include "mechanics/bisection.hpp"
#include "mechanics/contact_forces.hpp"
#include "mechanics/domain_mechanics.hpp"
#include "mechanics/domain_relaxation.hpp"
#include "mechanics/equilibrium.hpp"
#include "mechanics/verlet_stepper.hpp"
#include "numerics/mpi_session.hpp"
#include "numerics/rank_collectives.hpp"


namespace tpd::test {
namespace {

using mechanics::MechanicsSystem;
using mechanics::Vec3;

struct Bed {
  std::string name, case_file;
  std::vector<std::string> sets;  // --set overrides: a strong gravity
  bool load_top = false;  // the 2D bed's top wall: pressed onto the bed by a load
  std::uint64_t fall_steps = 3000;  // [steps] of the collapse before the comparison starts
  std::uint64_t steps = 1500;       // [steps] compared
  // [-] forces and torques, relative to the largest; positions [m]: what round-off (the sums' order) may grow to
  double force_tolerance = 1e-10, position_tolerance = 1e-12;
};

MechanicsSystem fallen_bed(const Bed& bed) {
  const io::Case c = io::load_case(std::string(TPD_SOURCE_DIR) + "/tests/cases/" + bed.case_file, bed.sets);
  MechanicsSystem s = coupling::build_scene(c).mechanics;
  mechanics::advance(s, bed.fall_steps, mechanics::StepOptions{0.3});
  if (bed.load_top) {
    mechanics::PlaneWall& top = s.walls.planes.back();
    double highest = -1e300;
    for (std::size_t i = 0; i < s.particles.mobile; ++i)
      highest = std::max(highest, s.particles.position[i].y + s.particles.radius[i]);
    top.point.y = highest + 1e-5;
    top.motion = mechanics::WallMotion::load;
    top.load = 100.0;
    top.mass = 0.012;
    s.forces_valid = false;
  }
  return s;
}

double largest(const std::vector<Vec3>& v) {
  double m = 0.0;
  for (const Vec3& a : v) m = std::max({m, std::abs(a.x), std::abs(a.y), std::abs(a.z)});
  return m;
}

double largest_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max({m, std::abs(a[i].x - b[i].x), std::abs(a[i].y - b[i].y), std::abs(a[i].z - b[i].z)});
  return m;
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z) return false;
  return a.size() == b.size();
}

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

// The quasi-static relaxation shared out over the ranks (mechanics/domain_relaxation.hpp): each bed, fallen and
// relaxed, grows by 0.03 % in radius (a glass bed heated by about 33 K) and is relaxed again, on the ranks and
// serially. On one rank the decomposed relaxation is the serial one, bit for bit. On several, its sums (the
// tests, FIRE's power and mixing norms, each grain's forces) are added in another order. What must hold: the
// gathered bed passes the serial equilibrium test itself (every grain, and the load-driven lid, within the
// tolerance) with the U the ranks found; every rank reports the same result; the grains' own inertia is
// back; and the packing is the serial one's to within 10 times what the serial run's own sums in another
// order (two threads) move it by. Measured on 1-4 ranks: the 2D and the smooth 3D beds 6e-17 to 1.4e-15 m
// against a floor of 1e-16 to 1e-15 m.
struct Relaxation {
  std::string name;
  Bed bed;
  mechanics::RelaxMethod method = mechanics::RelaxMethod::fire;
  bool density_scaling = true;
  mechanics::ForceCriterion criterion = mechanics::ForceCriterion::every_grain;
  double tolerance = 1e-3;  // [-] U
  // The packing is the serial one's (within 10 times the branch floor). Not where the growth sets off an
  // avalanche: in the rough-walled bed grains fall by millimetres, and any change of the sums' order (two
  // threads: 3e-4 m) lands them elsewhere (ranks: 1.8e-3 m).
  bool same_packing = true;
};

void PrintTo(const Relaxation& c, std::ostream* os) { *os << c.name; }

const Bed loaded_2d{"", "settle_2d_steel_small.toml", {"gravity.acceleration=[0.0, -20000.0, 0.0]", "particles.lattice.region_max=[0.02, 0.1, 0.0]"},
                    true, 0, 2500};

class DomainRelaxation : public ::testing::TestWithParam<Relaxation> {
 protected:
  void SetUp() override {
    if (numerics::launched_by_mpirun()) numerics::ensure_mpi();
  }
};

// [-] how far the ranks' values of `mine` spread (0: every rank has the same).
double spread_over_ranks(double mine) {
  double v[2] = {mine, -mine};
  numerics::max_over_ranks_in_place(v, numerics::world_size());
  return v[0] + v[1];
}

TEST_P(DomainRelaxation, ReachesTheSerialEquilibrium) {
  const Relaxation& c = GetParam();
  // The rough bed's avalanche takes 3e4 substeps, each with four collectives: on 3 and 4 oversubscribed ranks
  // that is most of a minute under the sanitizers (the stepper's tests above run it on 1-4 ranks).
  if (!c.same_packing && numerics::world_size() > 2) GTEST_SKIP() << "the avalanche runs on 1 and 2 ranks";
  const double growth = 3e-4;  // [-] a glass bed heated by about 33 K
  MechanicsSystem start = fallen_bed(c.bed);
  mechanics::RelaxOptions o;
  o.max_substeps = 400000;
  o.density_scaling = true;
  o.force_tolerance = 1e-4;
  ASSERT_TRUE(mechanics::relax(start, o).converged);  // the bed at rest, as a heat stage's packing is
  for (std::size_t i = 0; i < start.particles.mobile; ++i) start.particles.set_radius(i, (1.0 + growth) * start.particles.radius[i]);
  start.forces_valid = false;
  o.method = c.method;
  o.density_scaling = c.density_scaling;
  o.criterion = c.criterion;
  o.force_tolerance = c.tolerance;
  MechanicsSystem serial = start, gathered = start;
  const mechanics::RelaxResult a = mechanics::relax(serial, o);
  const mechanics::RelaxResult b = mechanics::relax_on_ranks(gathered, o);
  // The branch floor: the serial relaxation with its force sums in another order (two threads' blocks).
  MechanicsSystem threaded = start;
  threaded.threads = 2;
  ASSERT_TRUE(mechanics::relax(threaded, o).converged);
  const double floor = largest_difference(threaded.particles.position, serial.particles.position);  // [m]
  ASSERT_TRUE(a.converged);
  EXPECT_TRUE(b.converged);
  EXPECT_EQ(b.method, c.method);
  const int ranks = numerics::world_size();
  const mechanics::Particles &p = gathered.particles, &q = serial.particles;
  const double dx = largest_difference(p.position, q.position);
  // The serial test of the gathered bed, and the same answer on every rank.
  const double u = mechanics::unbalanced_force_ratio(gathered, c.criterion);
  if (numerics::world_rank() == 0)
    std::printf("%s, %d ranks: serial %llu substeps (%llu Newton steps), U %.2e; ranks %llu substeps, U %.2e (%.2e "
                "judged whole); |dx| %.2e m against the serial run, whose 2 threads' |dx| is %.2e m\n",
                c.name.c_str(), ranks, static_cast<unsigned long long>(a.substeps), static_cast<unsigned long long>(a.iterations),
                a.unbalanced, static_cast<unsigned long long>(b.substeps), b.unbalanced, u, dx, floor);
  EXPECT_LE(u, c.tolerance);
  EXPECT_NEAR(b.unbalanced, u, 1e-9 * u);  // the ranks' sums and maxima are the whole bed's
  EXPECT_EQ(spread_over_ranks(b.unbalanced), 0.0);
  EXPECT_EQ(spread_over_ranks(static_cast<double>(b.substeps)), 0.0);
  EXPECT_EQ(gathered.time, start.time);  // relaxation is not physical time (the damped method steps)
  EXPECT_EQ(gathered.steps, start.steps);
  EXPECT_EQ(b.finished_by_fire, a.finished_by_fire);
  if (c.method == mechanics::RelaxMethod::newton) {
    EXPECT_TRUE(b.finished_by_fire);  // the FIRE finish ran on the ranks
  }
  // The gathered forces are the at-rest forces of the gathered state (its springs included).
  ASSERT_TRUE(gathered.forces_valid);
  MechanicsSystem fresh = gathered;
  mechanics::compute_forces(fresh);
  EXPECT_LE(largest_difference(fresh.particles.force, gathered.particles.force), 1e-10 * largest(fresh.particles.force));
  EXPECT_LE(largest_difference(fresh.particles.torque, gathered.particles.torque),
            1e-10 * std::max(largest(fresh.particles.torque), 1e-300));
  for (std::size_t i = 0; i < p.mobile; ++i) {
    ASSERT_EQ(p.inv_mass[i], p.true_inv_mass(i));  // the density scaling gave back every grain's own inertia (gathered)
    ASSERT_EQ(p.inv_inertia[i], p.true_inv_inertia(i));
    ASSERT_EQ(norm(p.velocity[i]), 0.0);
  }
  for (std::size_t w = 0; w < serial.walls.planes.size(); ++w)
    EXPECT_EQ(gathered.walls.planes[w].mass, serial.walls.planes[w].mass) << serial.walls.name(w);
  if (ranks == 1) {
    EXPECT_EQ(b.substeps, a.substeps);
    EXPECT_EQ(b.unbalanced, a.unbalanced);
    EXPECT_TRUE(same_bits(p.position, q.position));
    EXPECT_TRUE(same_bits(p.force, q.force));
  } else if (c.same_packing) {
    EXPECT_LE(dx, 10.0 * std::max(floor, 1e-12));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Beds, DomainRelaxation,
    ::testing::Values(
        Relaxation{"glass_3d_fire", Bed{"", "cycling_3d_glass_small.toml", {"gravity.acceleration=[0.0, 0.0, -2000.0]"}}},
        Relaxation{"rough_3d_fire", Bed{"", "cycling_3d_glass_rough_small.toml", {"gravity.acceleration=[0.0, 0.0, -2000.0]"}},
                   mechanics::RelaxMethod::fire, true, mechanics::ForceCriterion::every_grain, 1e-2, false},
        Relaxation{"glass_3d_damped_mean", Bed{"", "cycling_3d_glass_small.toml", {"gravity.acceleration=[0.0, 0.0, -2000.0]"}},
                   mechanics::RelaxMethod::damped, true, mechanics::ForceCriterion::mean},
        Relaxation{"steel_2d_loaded_fire", loaded_2d},
        Relaxation{"steel_2d_loaded_newton", loaded_2d, mechanics::RelaxMethod::newton}),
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
