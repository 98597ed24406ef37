// Energy balance of a granular gas in a closed box under gravity: without damping or friction the
// total E = sum (1/2 m v^2 + 1/2 I w^2 + m g z) + sum_contacts (2/5) F_n d (the Hertz potential
// 8/15 E* sqrt(R*) d^(5/2)) is conserved; with friction and damping it never grows.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mechanics/contact_graph.hpp"
#include "mechanics/observables.hpp"
#include "mechanics/verlet_stepper.hpp"
#include "test_support.hpp"

namespace tpd::test {
namespace {

using namespace mechanics;

MechanicsSystem gas(double e, bool friction) {
  const Material m = glass();
  MechanicsSystem s = make_system(m, e, m.friction, ForceModel{3, friction, true}, 6, 2e-4);
  const double L = 12e-3;
  s.walls.planes.push_back(plane("z0", {0, 0, 0}, {0, 0, 1}, 1));
  s.walls.planes.push_back(plane("z1", {0, 0, L}, {0, 0, -1}, 2));
  s.walls.planes.push_back(plane("x0", {0, 0, 0}, {1, 0, 0}, 3));
  s.walls.planes.push_back(plane("x1", {L, 0, 0}, {-1, 0, 0}, 4));
  s.walls.planes.push_back(plane("y0", {0, 0, 0}, {0, 1, 0}, 5));
  s.walls.planes.push_back(plane("y1", {0, L, 0}, {0, -1, 0}, 6));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> v(-0.5, 0.5);
  const double r = 1e-3;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        s.particles.add({1.6e-3 + 2.9e-3 * i, 1.6e-3 + 2.9e-3 * j, 1.6e-3 + 2.9e-3 * k}, r * (0.9 + 0.05 * ((i + j + k) % 3)),
                        m.density, 0);
        s.particles.velocity.back() = {v(rng), v(rng), v(rng)};
        s.particles.angular_velocity.back() = {100 * v(rng), 100 * v(rng), 100 * v(rng)};
      }
  s.gravity = {0, 0, -9.81};
  s.dt = 0.05 * rayleigh_time(0.9 * r, m.density, m.shear_modulus(), m.poisson_ratio);
  return s;
}

double total_energy(const MechanicsSystem& s) {
  double e = kinetic_energy(s);
  for (std::size_t i = 0; i < s.particles.size(); ++i) e -= s.particles.mass[i] * dot(s.gravity, s.particles.position[i]);
  const ContactGraph g = build_contact_graph(s);
  for (std::size_t k = 0; k < g.size(); ++k) e += 0.4 * g.normal_force[k] * g.overlap[k];
  return e;
}

TEST(Energy, ConservedWithoutDampingOrFriction) {
  MechanicsSystem s = gas(1.0, false);
  advance(s, 0);
  const double e0 = total_energy(s);
  const double ke0 = kinetic_energy(s);
  double worst = 0.0;
  int collisions_seen = 0;
  for (int k = 0; k < 200; ++k) {
    advance(s, 500);
    worst = std::max(worst, std::abs(total_energy(s) - e0));
    collisions_seen += build_contact_graph(s).size() == 0 ? 0 : 1;
  }
  EXPECT_GT(collisions_seen, 10);  // the gas really collides (contacts in 19 of 200 snapshots)
  EXPECT_LT(worst / ke0, 1e-4) << "relative to the initial kinetic energy " << ke0 << " J";
}

TEST(Energy, NeverGrowsWithFrictionAndDamping) {
  MechanicsSystem s = gas(0.6, true);
  advance(s, 0);
  double previous = total_energy(s);
  const double e0 = previous, ke0 = kinetic_energy(s);
  for (int k = 0; k < 200; ++k) {
    advance(s, 500);
    const double e = total_energy(s);
    EXPECT_LT(e, previous + 1e-4 * ke0) << "step block " << k;
    previous = e;
  }
  EXPECT_LT(e0 - previous, ke0 * 1.01);          // it cannot lose more than there was to lose
  EXPECT_GT(e0 - previous, 0.1 * ke0);           // and it does dissipate
}

}  // namespace
}  // namespace tpd::test
