// Head-on collision of two equal spheres against Hertz theory: contact time
// t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5) (v: approach speed), restitution 1 without damping and the
// set e with it.
#include <gtest/gtest.h>

#include <cmath>

#include "mechanics/verlet_stepper.hpp"
#include "test_support.hpp"

namespace tpd::test {
namespace {

using namespace mechanics;

struct CollisionResult {
  double contact_time = 0.0;  // [s]
  double restitution = 0.0;   // [-]
};

CollisionResult collide(double e, double approach_speed, bool friction) {
  const Material m = glass();
  MechanicsSystem s = make_system(m, e, m.friction, ForceModel{3, friction, false});
  const double r = 1e-3;
  s.particles.add({-r - 1e-6, 0, 0}, r, m.density, 0);
  s.particles.add({r + 1e-6, 0, 0}, r, m.density, 0);
  s.particles.velocity[0] = {0.5 * approach_speed, 0, 0};
  s.particles.velocity[1] = {-0.5 * approach_speed, 0, 0};
  s.dt = 1e-9;
  CollisionResult out;
  bool touching = false;
  double t_start = 0.0;
  for (int k = 0; k < 2000000; ++k) {
    advance(s, 1);
    const double gap = s.particles.position[1].x - s.particles.position[0].x - 2 * r;
    if (!touching && gap < 0) {
      touching = true;
      t_start = s.time;
    } else if (touching && gap >= 0) {
      out.contact_time = s.time - t_start;
      break;
    }
  }
  const double v_after = s.particles.velocity[1].x - s.particles.velocity[0].x;
  out.restitution = v_after / approach_speed;
  return out;
}

double hertz_contact_time(double approach_speed) {
  const Material m = glass();
  const double r = 1e-3;
  const double mass = m.density * 4.0 / 3.0 * M_PI * r * r * r;
  const double m_star = mass / 2, r_star = r / 2;
  const double e_star = 1.0 / (2 * (1 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus);
  return 2.87 * std::pow(m_star * m_star / (r_star * e_star * e_star * approach_speed), 0.2);
}

TEST(HertzCollision, ContactTimeMatchesHertzWithin2Percent) {
  for (double v : {0.1, 1.0}) {
    const CollisionResult c = collide(1.0, v, false);
    EXPECT_NEAR(c.contact_time / hertz_contact_time(v), 1.0, 0.02) << "approach speed " << v;
  }
}

TEST(HertzCollision, ElasticRestitutionIsOne) {
  const CollisionResult c = collide(1.0, 0.5, true);
  EXPECT_NEAR(c.restitution, 1.0, 1e-3);
}

TEST(HertzCollision, DampedRestitutionMatchesSetValueWithin2Percent) {
  for (double e : {0.5, 0.7, 0.9}) {
    for (double v : {0.1, 1.0}) {
      const CollisionResult c = collide(e, v, true);
      EXPECT_NEAR(c.restitution / e, 1.0, 0.02) << "e = " << e << ", v = " << v;
    }
  }
}

}  // namespace
}  // namespace tpd::test
