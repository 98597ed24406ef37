// The quasi-static relaxation shared out over MPI ranks (mechanics/domain_relaxation.hpp), run by ctest on 1-4
// ranks: fallen and relaxed beds (tests/unit/domain_bed_support.hpp) grow by 3e-4 in radius and are relaxed
// again on the ranks and serially, by FIRE, the damped method and Newton; the gathered bed passes the serial
// equilibrium test with the ranks' U, and its packing is the serial one's within 10 times the branch floor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <string>

#include "domain_bed_support.hpp"
#include "mechanics/contact_forces.hpp"
#include "mechanics/domain_relaxation.hpp"
#include "mechanics/equilibrium.hpp"
#include "mechanics/relaxation.hpp"
#include "numerics/mpi_session.hpp"
#include "numerics/rank_collectives.hpp"

namespace tpd::test {
namespace {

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

}  // namespace
}  // namespace tpd::test
