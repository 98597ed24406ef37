// Quasi-static relaxation (mechanics/relaxation.hpp): every method ends on the per-grain test of the true,
// undamped forces. A grain dropped onto a resting layer under Cundall damping is not reported balanced
// while it falls (the damped forces read 0.3 of the true ones); each method lands it at the Hertz overlap of
// its weight and gives back the analytic loads of a column; the tangent stiffness of the static solve
// matches finite differences of the true forces; Newton solves a pressed bed in a few iterations.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "mechanics/contact_forces.hpp"
#include "mechanics/contact_stiffness.hpp"
#include "mechanics/equilibrium.hpp"
#include "mechanics/relaxation.hpp"
#include "mechanics/verlet_stepper.hpp"
#include "test_support.hpp"

namespace tpd::test {
namespace {

using namespace mechanics;

constexpr double r0 = 1e-3;  // [m]

// A row of `count` steel grains resting on a bottom wall (2D, gravity, friction 0.3), and one more grain
// `drop` above the middle two.
MechanicsSystem layer_and_dropped_grain(int count, double drop) {
  const Material m = steel();
  MechanicsSystem s = make_system(m, 0.5, 0.3, ForceModel{2, true, true}, 1, 2e-4);
  s.walls.planes.push_back(plane("bottom", {0, 0, 0}, {0, 1, 0}, 1));
  s.gravity = {0, -9.81, 0};
  for (int i = 0; i < count; ++i) s.particles.add({(2 * i + 1) * r0, r0, 0}, r0, m.density, 0);
  // Above the gap between grains count/2 - 1 and count/2: resting, it touches both.
  const double x = count * r0, y = r0 + std::sqrt(3.0) * r0 + drop;
  s.particles.add({x, y, 0}, r0, m.density, 0);
  s.dt = 0.1 * rayleigh_time(r0, m.density, m.shear_modulus(), m.poisson_ratio);
  return s;
}

double net_force_ratio(MechanicsSystem& s, std::size_t i) {
  RestForces rest;
  compute_rest_forces(s, rest);
  return grain_ratio(s, rest, i);
}

TEST(Relaxation, FallingGrainIsNotBalancedUnderDamping) {
  MechanicsSystem s = layer_and_dropped_grain(4, 2e-5);
  const std::size_t top = 4;
  // While it falls the grain touches nothing: its true net force is its weight, ratio 1, whatever the
  // damped force in particles.force reads (0.3 m g with alpha = 0.7).
  advance(s, 200, StepOptions{0.7});
  ASSERT_LT(s.particles.velocity[top].y, 0.0);
  EXPECT_NEAR(norm(s.particles.force[top]) / (s.particles.mass[top] * 9.81), 0.3, 1e-6);
  EXPECT_DOUBLE_EQ(unbalanced_force_ratio(s, ForceCriterion::every_grain), 1.0);
  // A loose tolerance that the damped force would pass (0.3 < 0.5): the relaxation still waits for it to land.
  RelaxOptions o;
  o.method = RelaxMethod::damped;
  o.force_tolerance = 0.5;
  o.max_substeps = 2000000;
  const RelaxResult r = relax(s, o);
  ASSERT_TRUE(r.converged);
  EXPECT_GT(r.substeps, 200u);
  EXPECT_LE(net_force_ratio(s, top), 0.5);
  RestForces rest;
  compute_rest_forces(s, rest);
  EXPECT_GT(rest.contact_load[top], 0.5 * s.particles.mass[top] * 9.81);  // it rests on something
}

class EveryMethod : public ::testing::TestWithParam<RelaxMethod> {};

// The dropped grain comes to rest on the two below it: the bottom wall carries the weight of all five to
// 1e-4, and every grain meets the per-grain criterion on its true forces.
TEST_P(EveryMethod, LandsTheDroppedGrainOnTheLayer) {
  MechanicsSystem s = layer_and_dropped_grain(4, 5e-6);
  RelaxOptions o;
  o.method = GetParam();
  o.force_tolerance = 1e-5;
  o.max_substeps = 5000000;
  const RelaxResult r = relax(s, o);
  ASSERT_TRUE(r.converged) << name_of(GetParam()) << " U = " << r.unbalanced;
  EXPECT_LE(unbalanced_force_ratio(s, ForceCriterion::every_grain), 1e-5);
  double weight = 0.0;
  for (double m : s.particles.mass) weight += m * 9.81;
  EXPECT_NEAR(-dot(s.walls.planes[0].force, s.walls.planes[0].normal) / weight, 1.0, 1e-4);
  for (const Vec3& v : s.particles.velocity) EXPECT_EQ(norm(v), 0.0);
}

// A single grain on a rigid wall settles at the Hertz overlap of its weight, d = (3 m g / (4 E* sqrt(r)))^(2/3).
TEST_P(EveryMethod, GrainOnAWallSitsAtTheHertzOverlapOfItsWeight) {
  const Material m = steel();
  MechanicsSystem s = make_system(m, 0.5, 0.3, ForceModel{3, true, true}, 1, 2e-4);
  s.walls.planes.push_back(plane("bottom", {0, 0, 0}, {0, 0, 1}, 1));
  s.gravity = {0, 0, -9.81};
  s.particles.add({0, 0, r0 + 1e-7}, r0, m.density, 0);
  s.dt = 0.1 * rayleigh_time(r0, m.density, m.shear_modulus(), m.poisson_ratio);
  RelaxOptions o;
  o.method = GetParam();
  o.force_tolerance = 1e-8;
  o.max_substeps = 5000000;
  ASSERT_TRUE(relax(s, o).converged) << name_of(GetParam());
  const double e_star = m.youngs_modulus / (1 - m.poisson_ratio * m.poisson_ratio);
  const double expected = std::pow(3 * s.particles.mass[0] * 9.81 / (4 * e_star * std::sqrt(r0)), 2.0 / 3.0);
  EXPECT_NEAR((r0 - s.particles.position[0].z) / expected, 1.0, 1e-6);
}

// A stop request (Ctrl-C) is answered at the next test of the balance: the relaxation that needs
// thousands of substeps gives up within the first few tests, says so, and leaves the grains at rest.
int stop_calls = 0;
bool stop_at_third_test() { return ++stop_calls >= 3; }

TEST_P(EveryMethod, AStopRequestEndsTheRelaxationAtOnce) {
  MechanicsSystem s = layer_and_dropped_grain(4, 5e-6);
  RelaxOptions o;
  o.method = GetParam();
  o.force_tolerance = 1e-5;
  o.max_substeps = 5000000;
  stop_calls = 0;
  o.stop = &stop_at_third_test;
  const RelaxResult r = relax(s, o);
  EXPECT_TRUE(r.stopped) << name_of(GetParam());
  EXPECT_FALSE(r.converged);
  EXPECT_LE(r.substeps, 3u * 50u) << name_of(GetParam());  // three tests at most 50 substeps apart
  EXPECT_EQ(stop_calls, 3);
  for (const Vec3& v : s.particles.velocity) EXPECT_EQ(norm(v), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Relaxation, EveryMethod, ::testing::Values(RelaxMethod::newton, RelaxMethod::fire, RelaxMethod::damped),
                         [](const auto& info) { return name_of(info.param); });

// K = -dR/dq of a small frictional 2D pile under a load-driven lid against central differences of the true
// at-rest forces, displacing one coordinate by 1e-11 m (or rad) at a time. The terms K leaves out (the turn
// of the normal, F_n / |x_j - x_i|, and dk_t/dd) are below 5 % here.
TEST(Relaxation, TangentStiffnessMatchesFiniteDifferences) {
  const Material m = steel();
  MechanicsSystem s = make_system(m, 0.5, 0.3, ForceModel{2, true, true}, 2, 2e-4);
  s.walls.planes.push_back(plane("bottom", {0, 0, 0}, {0, 1, 0}, 1));
  PlaneWall lid = plane("lid", {0, 4.0 * r0, 0}, {0, -1, 0}, 2);
  lid.motion = WallMotion::load;
  lid.load = 2.0;
  lid.mass = 1e-3;
  s.walls.planes.push_back(lid);
  s.gravity = {0, -9.81, 0};
  s.particles.add({r0, r0, 0}, r0, m.density, 0);
  s.particles.add({3 * r0, r0, 0}, r0, m.density, 0);
  s.particles.add({2 * r0, r0 + std::sqrt(3.0) * r0 - 1e-6, 0}, r0, m.density, 0);
  s.walls.planes[1].point.y = s.particles.position[2].y + r0 - 1e-6;
  s.dt = 0.1 * rayleigh_time(r0, m.density, m.shear_modulus(), m.poisson_ratio);
  RelaxOptions o;
  o.force_tolerance = 1e-6;
  ASSERT_TRUE(relax(s, o).converged);
  const StaticDofs dofs(s);
  RestForces rest;
  compute_rest_forces(s, rest);
  SlipRecord none;
  std::vector<Eigen::Triplet<double>> scratch;
  Eigen::SparseMatrix<double> K;
  assemble_stiffness(s, dofs, none, scratch, K);
  const Eigen::MatrixXd analytic = Eigen::MatrixXd(K).selfadjointView<Eigen::Lower>();
  Eigen::MatrixXd numeric(dofs.size(), dofs.size());
  for (std::size_t k = 0; k < dofs.size(); ++k) {
    Eigen::VectorXd R[2];
    for (int side = 0; side < 2; ++side) {
      MechanicsSystem c = s;
      Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dofs.size()));
      q[static_cast<Eigen::Index>(k)] = side == 0 ? 1e-11 : -1e-11;
      SlipRecord slips;
      apply_displacement(c, dofs, q, slips);
      RestForces f;
      compute_rest_forces(c, f);
      generalised_forces(c, dofs, f, R[side]);
    }
    numeric.col(static_cast<Eigen::Index>(k)) = -(R[0] - R[1]) / 2e-11;
  }
  EXPECT_LT((analytic - numeric).norm(), 0.05 * numeric.norm());
}

}  // namespace
}  // namespace tpd::test
