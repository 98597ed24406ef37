// The threaded force computation (mechanics/contact_forces.cpp): with T threads the forces, torques and
// wall forces equal the one-thread ones to round-off (1e-12 of the largest), and a run with a given T
// repeats itself bit for bit. Beds: the lattices of tests/cases/cycling_3d_glass_small.toml (3D, a
// cylinder and a floor, friction) and settle_2d_steel_small.toml (2D, four planes) collapsed for a few
// milliseconds under 200 g, so that most grains touch. Also: the stepper's pass that starts the next force
// evaluation (MechanicsSystem::forces_started) gives the bits of the force computation's own start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "coupling/scene.hpp"
#include "mechanics/contact_forces.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::test {
namespace {

using mechanics::MechanicsSystem;
using mechanics::Vec3;

struct Bed {
  std::string case_file;
  std::string gravity;  // --set of a strong gravity
};

MechanicsSystem fallen_bed(const Bed& bed, double seconds) {
  const io::Case c = io::load_case(std::string(TPD_SOURCE_DIR) + "/tests/cases/" + bed.case_file, {bed.gravity});
  MechanicsSystem s = coupling::build_scene(c).mechanics;
  mechanics::advance(s, static_cast<std::uint64_t>(seconds / s.dt), mechanics::StepOptions{0.3});
  return s;
}

double largest(const std::vector<Vec3>& v) {
  double m = 0.0;
  for (const Vec3& a : v) m = std::max({m, std::abs(a.x), std::abs(a.y), std::abs(a.z)});
  return m;
}

void expect_near(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].x, b[i].x, tol) << i;
    EXPECT_NEAR(a[i].y, b[i].y, tol) << i;
    EXPECT_NEAR(a[i].z, b[i].z, tol) << i;
  }
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z) return false;
  return a.size() == b.size();
}

class ForceThreads : public ::testing::TestWithParam<Bed> {};

TEST_P(ForceThreads, ForcesMatchOneThreadToRoundOff) {
  MechanicsSystem one = fallen_bed(GetParam(), 4e-3);
  std::size_t touching = 0;
  for (const Vec3& h : one.neighbors.history) touching += h.x != 0.0 || h.y != 0.0 || h.z != 0.0;
  ASSERT_GT(touching, one.particles.size() / 2);  // a bed with contacts, not a cloud
  for (int threads : {2, 3, 7}) {
    MechanicsSystem many = one;
    one.threads = 1;
    many.threads = threads;
    mechanics::compute_forces(one);
    mechanics::compute_forces(many);
    const double f = largest(one.particles.force), t = largest(one.particles.torque);
    ASSERT_GT(f, 0.0);
    expect_near(many.particles.force, one.particles.force, 1e-12 * f);
    expect_near(many.particles.torque, one.particles.torque, 1e-12 * std::max(t, 1e-300));
    for (std::size_t w = 0; w < one.walls.planes.size(); ++w)
      expect_near({many.walls.planes[w].force}, {one.walls.planes[w].force}, 1e-12 * f);
    for (std::size_t w = 0; w < one.walls.cylinders.size(); ++w)
      expect_near({many.walls.cylinders[w].force}, {one.walls.cylinders[w].force}, 1e-12 * f);
    expect_near(many.neighbors.history, one.neighbors.history, 0.0);  // each pair's spring is updated once
  }
}

TEST_P(ForceThreads, ARunWithTwoThreadsRepeatsBitForBit) {
  const MechanicsSystem start = fallen_bed(GetParam(), 1e-3);
  MechanicsSystem a = start, b = start, serial = start;
  a.threads = b.threads = 2;
  mechanics::advance(a, 2000, mechanics::StepOptions{0.3});
  mechanics::advance(b, 2000, mechanics::StepOptions{0.3});
  mechanics::advance(serial, 2000, mechanics::StepOptions{0.3});
  EXPECT_TRUE(same_bits(a.particles.position, b.particles.position));
  EXPECT_TRUE(same_bits(a.particles.velocity, b.particles.velocity));
  EXPECT_TRUE(same_bits(a.particles.angular_velocity, b.particles.angular_velocity));
  // Against one thread the trajectories part only by round-off, grown over 2000 steps: well below 1e-9 d.
  expect_near(a.particles.position, serial.particles.position, 3e-12);
}

// advance(s, n) starts the forces of steps 2..n in its kick-kick-drift pass; n calls of advance(s, 1)
// never do (each ends on a plain kick). The two must be the same bits, with and without local damping.
TEST_P(ForceThreads, TheStepperStartingTheForcesChangesNoBit) {
  const MechanicsSystem start = fallen_bed(GetParam(), 1e-3);
  for (double damping : {0.0, 0.3}) {
    MechanicsSystem fused = start, apart = start;
    mechanics::advance(fused, 300, mechanics::StepOptions{damping});
    for (int k = 0; k < 300; ++k) mechanics::advance(apart, 1, mechanics::StepOptions{damping});
    EXPECT_FALSE(fused.forces_started);
    EXPECT_TRUE(same_bits(fused.particles.position, apart.particles.position)) << damping;
    EXPECT_TRUE(same_bits(fused.particles.velocity, apart.particles.velocity)) << damping;
    EXPECT_TRUE(same_bits(fused.particles.angular_velocity, apart.particles.angular_velocity)) << damping;
    EXPECT_TRUE(same_bits(fused.particles.force, apart.particles.force)) << damping;
    EXPECT_TRUE(same_bits(fused.particles.torque, apart.particles.torque)) << damping;
  }
}

INSTANTIATE_TEST_SUITE_P(Beds, ForceThreads,
                         ::testing::Values(Bed{"cycling_3d_glass_small.toml", "gravity.acceleration=[0.0, 0.0, -2000.0]"},
                                           Bed{"settle_2d_steel_small.toml", "gravity.acceleration=[0.0, -2000.0, 0.0]"}),
                         [](const auto& info) { return info.index == 0 ? std::string("glass_3d") : std::string("steel_2d"); });

}  // namespace
}  // namespace tpd::test
