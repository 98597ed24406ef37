// Single grains against walls: the static Hertz overlap d = (3 m g / (4 E* sqrt(r)))^(2/3) on a plane
// and on the cylinder, exact free fall, the incline (a non-rotating grain sticks for tan(theta) < mu and
// slides with a = g (sin - mu cos) above; a rolling one rolls without slip, a = 5/7 g sin, while
// tan(theta) < 7/2 mu), and the moving and load-driven plane walls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mechanics/verlet_stepper.hpp"
#include "test_support.hpp"

namespace tpd::test {
namespace {

using namespace mechanics;

constexpr double g = 9.81;  // [m/s^2]

double static_overlap(const Material& m, double r, double force) {
  const double e_star = 1.0 / ((1 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus);  // rigid wall
  return std::pow(3.0 * force / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
}

TEST(WallContact, RestingSphereHasStaticHertzOverlap) {
  const Material m = steel();
  MechanicsSystem s = make_system(m, 0.3, m.friction, ForceModel{3, true, true}, 1);
  s.walls.planes.push_back(plane("bottom", {0, 0, 0}, {0, 0, 1}, 1));
  const double r = 1.5e-3;
  s.particles.add({0, 0, r}, r, m.density, 0);
  s.gravity = {0, 0, -g};
  s.dt = 1e-7;
  advance(s, 200000, StepOptions{0.5});
  const double overlap = r - s.particles.position[0].z;
  const double expected = static_overlap(m, r, s.particles.mass[0] * g);
  EXPECT_NEAR(overlap / expected, 1.0, 1e-4);
  EXPECT_NEAR(-dot(s.walls.planes[0].force, s.walls.planes[0].normal), s.particles.mass[0] * g, 1e-6 * s.particles.mass[0] * g);
}

TEST(WallContact, SpherePressedIntoCylinderHasStaticHertzOverlap) {
  const Material m = glass();
  MechanicsSystem s = make_system(m, 0.3, m.friction, ForceModel{3, true, true}, 1);
  CylinderWall cyl;
  cyl.name = "drum";
  cyl.radius = 10e-3;
  cyl.law_index = 1;
  s.walls.cylinders.push_back(cyl);
  const double r = 1e-3;
  s.particles.add({9e-3, 0, 0}, r, m.density, 0);
  s.gravity = {g, 0, 0};  // pushes the grain radially outwards onto the wall
  s.dt = 1e-7;
  advance(s, 200000, StepOptions{0.5});
  const double overlap = s.particles.position[0].x + r - cyl.radius;
  EXPECT_NEAR(overlap / static_overlap(m, r, s.particles.mass[0] * g), 1.0, 1e-4);
}

TEST(WallContact, FreeFallIsExact) {
  const Material m = glass();
  MechanicsSystem s = make_system(m, 0.5, m.friction, ForceModel{3, true, true});
  s.particles.add({0, 0, 1.0}, 1e-3, m.density, 0);
  s.particles.velocity[0] = {0.1, 0, 0.5};
  s.gravity = {0, 0, -g};
  s.dt = 1e-5;
  advance(s, 10000);
  const double t = s.time;
  EXPECT_NEAR(s.particles.position[0].z, 1.0 + 0.5 * t - 0.5 * g * t * t, 1e-12);
  EXPECT_NEAR(s.particles.position[0].x, 0.1 * t, 1e-12);
  EXPECT_NEAR(s.particles.velocity[0].z, 0.5 - g * t, 1e-12);
}

// A grain on a horizontal wall under gravity tilted by theta; returns the mean acceleration along the slope.
double slope_acceleration(double theta, bool rotation_locked, double* slip_speed = nullptr) {
  const Material m = steel();
  MechanicsSystem s = make_system(m, 0.3, m.friction, ForceModel{3, true, true}, 1);
  s.walls.planes.push_back(plane("slope", {0, 0, 0}, {0, 0, 1}, 1));
  const double r = 1e-3;
  s.gravity = {g * std::sin(theta), 0, -g * std::cos(theta)};
  const double mass = m.density * 4.0 / 3.0 * M_PI * r * r * r;
  s.particles.add({0, 0, r - static_overlap(m, r, mass * g * std::cos(theta))}, r, m.density, 0);
  s.dt = 1e-7;
  for (int k = 0; k < 20000; ++k) {  // let the contact come to rest
    advance(s, 1);
    if (rotation_locked) s.particles.angular_velocity[0] = {};
  }
  const double x0 = s.particles.position[0].x, v0 = s.particles.velocity[0].x, t0 = s.time;
  for (int k = 0; k < 100000; ++k) {
    advance(s, 1);
    if (rotation_locked) s.particles.angular_velocity[0] = {};  // a block that cannot roll
  }
  const double t = s.time - t0;
  if (slip_speed) *slip_speed = s.particles.velocity[0].x - s.particles.angular_velocity[0].y * r;
  return 2.0 * (s.particles.position[0].x - x0 - v0 * t) / (t * t);
}

TEST(WallContact, NonRotatingGrainSticksBelowFrictionAngleAndSlidesAbove) {
  const double mu = steel().friction;
  const double stick = std::atan(0.8 * mu), slide = std::atan(1.2 * mu);
  EXPECT_LT(std::abs(slope_acceleration(stick, true)), 1e-3 * g);
  const double a = slope_acceleration(slide, true);
  EXPECT_NEAR(a / (g * (std::sin(slide) - mu * std::cos(slide))), 1.0, 0.02);
}

TEST(WallContact, RollingGrainRollsWithoutSlipBelowSevenHalvesMu) {
  const double mu = steel().friction;
  const double theta = std::atan(2.0 * mu);  // above mu, below 7/2 mu
  double slip = 1.0;
  const double a = slope_acceleration(theta, false, &slip);
  EXPECT_NEAR(a / (5.0 / 7.0 * g * std::sin(theta)), 1.0, 0.02);
  EXPECT_LT(std::abs(slip), 1e-4);
}

TEST(WallContact, VelocityWallMovesAtItsSpeed) {
  const Material m = steel();
  MechanicsSystem s = make_system(m, 0.3, m.friction, ForceModel{3, true, false}, 1);
  PlaneWall w = plane("piston", {0, 0, 0}, {0, 0, 1}, 1);
  w.motion = WallMotion::velocity;
  w.speed = 0.2;
  s.walls.planes.push_back(w);
  s.particles.add({0, 0, 1.0}, 1e-3, m.density, 0);
  s.dt = 1e-6;
  advance(s, 1000);
  EXPECT_NEAR(s.walls.planes[0].point.z, 0.2 * s.time, 1e-12);
}

TEST(WallContact, ApproachingWallFromBeyondTheSkinPushesTheGrain) {
  // The walls' candidate lists (mechanics/wall_neighbors.hpp) are built once per neighbour list; a piston
  // that starts 3 skins away from a free grain must still meet it: the grain, at rest and alone (its
  // neighbour list never breaks), is pushed to the piston's speed (2 v for an elastic collision with a
  // wall of infinite mass, rebounding at e v + v in the wall's frame) and never overlaps more than the
  // Hertz overlap of the impact, d = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5).
  const Material m = steel();
  const double skin = 1e-4, r = 1e-3, v = 0.2;  // [m], [m], [m/s]
  MechanicsSystem s = make_system(m, 0.9, 0.0, ForceModel{3, false, false}, 1, skin);
  PlaneWall w = plane("piston", {0, 0, 0}, {0, 0, 1}, 1);
  w.motion = WallMotion::velocity;
  w.speed = v;
  s.walls.planes.push_back(w);
  s.particles.add({0, 0, r + 3 * skin}, r, m.density, 0);
  s.dt = 1e-8;
  double deepest = 0.0;  // [m]
  for (int k = 0; k < 20000; ++k) {  // 2 ms: the piston travels 4 skins
    advance(s, 10);
    deepest = std::max(deepest, r - (s.particles.position[0].z - s.walls.planes[0].point.z));
  }
  const double e_star = m.youngs_modulus / (1 - m.poisson_ratio * m.poisson_ratio);
  const double d_impact = std::pow(15.0 * s.particles.mass[0] * v * v / (16.0 * e_star * std::sqrt(r)), 0.4);
  EXPECT_GT(s.particles.velocity[0].z, 1.5 * v);  // pushed off and moving away faster than the piston
  EXPECT_GT(deepest, 0.5 * d_impact);
  EXPECT_LT(deepest, 1.01 * d_impact);
}

TEST(WallContact, LoadDrivenWallComesToRestOnTheLoad) {
  // One grain between a fixed bottom and a load-driven top wall: both contacts carry the load (no gravity).
  const Material m = steel();
  MechanicsSystem s = make_system(m, 0.3, m.friction, ForceModel{3, true, false}, 2);
  s.walls.planes.push_back(plane("bottom", {0, 0, 0}, {0, 0, 1}, 1));
  PlaneWall top = plane("top", {0, 0, 2e-3}, {0, 0, -1}, 2);
  top.motion = WallMotion::load;
  top.load = 50.0;
  top.mass = 0.01;
  s.walls.planes.push_back(top);
  const double r = 1e-3;
  s.particles.add({0, 0, r}, r, m.density, 0);
  s.dt = 5e-8;
  advance(s, 400000, StepOptions{0.5});
  const double d = static_overlap(m, r, 50.0);
  EXPECT_NEAR((r - s.particles.position[0].z) / d, 1.0, 1e-3);
  EXPECT_NEAR(-dot(s.walls.planes[1].force, s.walls.planes[1].normal), 50.0, 1e-3);
  EXPECT_NEAR(s.walls.planes[1].point.z, 2 * r - 2 * d, 1e-3 * d);
}

}  // namespace
}  // namespace tpd::test
