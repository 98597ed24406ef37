// The 2D monolayer: centres stay in the plane z = 0 and grains spin about z only, whatever the
// collisions; the contacts are still sphere (Hertz) contacts.
#include <gtest/gtest.h>

#include <random>

#include "mechanics/verlet_stepper.hpp"
#include "test_support.hpp"

namespace tpd::test {
namespace {

using namespace mechanics;

TEST(TwoD, MotionStaysInThePlane) {
  const Material m = steel();
  MechanicsSystem s = make_system(m, 0.5, m.friction, ForceModel{2, true, true}, 1);
  s.walls.planes.push_back(plane("bottom", {0, 0, 0}, {0, 1, 0}, 1));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 40; ++i) {
    s.particles.add({2.2e-3 * (i % 10), 2e-3 + 2.2e-3 * (i / 10), 0}, 1e-3 * (1 + 0.05 * u(rng)), m.density, 0);
    s.particles.velocity.back() = {0.3 * u(rng), 0.3 * u(rng), 0.0};
  }
  s.gravity = {0, -9.81, 0};
  s.dt = 1e-7;
  advance(s, 50000);
  double max_spin = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    EXPECT_EQ(s.particles.position[i].z, 0.0);
    EXPECT_EQ(s.particles.velocity[i].z, 0.0);
    EXPECT_EQ(s.particles.angular_velocity[i].x, 0.0);
    EXPECT_EQ(s.particles.angular_velocity[i].y, 0.0);
    max_spin = std::max(max_spin, std::abs(s.particles.angular_velocity[i].z));
  }
  EXPECT_GT(max_spin, 1.0);  // friction did spin them, about z
}

}  // namespace
}  // namespace tpd::test
