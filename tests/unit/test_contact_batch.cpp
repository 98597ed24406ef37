// The batched contact kernel (mechanics/contact_batch.hpp) against the scalar law hertz_mindlin of
// mechanics/contact_law.hpp, contact by contact: touching pairs of random overlap, velocity, spin and
// spring, with sticking, sliding and separating contacts among them. Same formulas, other rounding:
// forces, torques and springs agree to 1e-12 of their size.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mechanics/contact_batch.hpp"
#include "mechanics/contact_law.hpp"
#include "mechanics/material.hpp"

namespace tpd::mechanics {
namespace {

double rel(const Vec3& a, const Vec3& b, double scale) { return norm(a - b) / scale; }

TEST(ContactBatch, EqualsTheScalarLawLaneByLane) {
  Material glass;
  glass.youngs_modulus = 68.9e9;
  glass.poisson_ratio = 0.23;
  glass.density = 2500.0;
  const PairLaw law = combine(&glass, &glass, 0.5, 0.3);
  const LawLane lane = law_lane(law);
  const double dt = 1e-7;  // [s]
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  int sliding = 0, separating = 0, sticking = 0;
  for (int round = 0; round < 20; ++round) {
    ContactBatch b;
    b.size = ContactBatch::capacity - static_cast<std::size_t>(round % 5);  // full and partial batches
    struct Pair { double ri, rj, overlap, mi, mj; Vec3 n, dv, wi, wj, h; };
    std::vector<Pair> pairs(b.size);
    for (std::size_t l = 0; l < b.size; ++l) {
      Pair& q = pairs[l];
      q.ri = 1e-3 * (0.5 + pos(rng)), q.rj = 1e-3 * (0.5 + pos(rng));  // [m]
      q.overlap = 1e-6 * pos(rng) + 1e-9;                             // [m]
      q.mi = 2500.0 * 4.0 / 3.0 * M_PI * q.ri * q.ri * q.ri, q.mj = 2500.0 * 4.0 / 3.0 * M_PI * q.rj * q.rj * q.rj;
      q.n = Vec3{u(rng), u(rng), u(rng)};
      q.n *= 1.0 / norm(q.n);
      const double speed = l % 7 == 0 ? 2.0 : 0.01;  // [m/s] some contacts fly apart: fn clamped at 0
      q.dv = speed * Vec3{u(rng), u(rng), u(rng)};
      q.wi = 10.0 * Vec3{u(rng), u(rng), u(rng)}, q.wj = 10.0 * Vec3{u(rng), u(rng), u(rng)};  // [rad/s]
      // Springs: none, small (sticking) and large (sliding), not in the tangent plane.
      const double spring = l % 3 == 0 ? 0.0 : l % 3 == 1 ? 1e-9 : 1e-6;  // [m]
      q.h = spring * Vec3{u(rng), u(rng), u(rng)};
      const double dist = q.ri + q.rj - q.overlap;
      const double m_star = q.mi * q.mj / (q.mi + q.mj);
      b.i[l] = 0, b.j[l] = 1, b.k[l] = static_cast<std::uint32_t>(l);
      b.dx[l] = dist * q.n.x, b.dy[l] = dist * q.n.y, b.dz[l] = dist * q.n.z;
      b.dist2[l] = b.dx[l] * b.dx[l] + b.dy[l] * b.dy[l] + b.dz[l] * b.dz[l];
      b.r_i[l] = q.ri, b.r_j[l] = q.rj;
      b.damping[l] = law.damping_factor * std::sqrt(2.0 * law.e_star * m_star);
      b.e_star[l] = lane.e_star, b.g_star[l] = lane.g_star, b.friction[l] = lane.friction;
      b.tangential_ratio[l] = lane.tangential_ratio;
      b.dvx[l] = q.dv.x, b.dvy[l] = q.dv.y, b.dvz[l] = q.dv.z;
      b.wix[l] = q.wi.x, b.wiy[l] = q.wi.y, b.wiz[l] = q.wi.z;
      b.wjx[l] = q.wj.x, b.wjy[l] = q.wj.y, b.wjz[l] = q.wj.z;
      b.hx[l] = q.h.x, b.hy[l] = q.h.y, b.hz[l] = q.h.z;
    }
    evaluate<true>(b, dt);
    for (std::size_t l = 0; l < b.size; ++l) {
      const Pair& q = pairs[l];
      // The scalar path, as the at-rest pass and the walls call it.
      const Vec3 d = Vec3{b.dx[l], b.dy[l], b.dz[l]};
      const double dist = std::sqrt(b.dist2[l]);
      const Vec3 n = (1.0 / dist) * d;
      const double overlap = q.ri + q.rj - dist;
      const double arm_i = q.ri - 0.5 * overlap, arm_j = q.rj - 0.5 * overlap;
      const Vec3 v_rel = q.dv + cross(q.wj, -arm_j * n) - cross(q.wi, arm_i * n);
      Vec3 spring = q.h;
      const ContactForce c = hertz_mindlin<true>(law, overlap, q.ri * q.rj / (q.ri + q.rj), q.mi * q.mj / (q.mi + q.mj), n,
                                                 v_rel, dt, &spring);
      const double f_scale = norm(c.on_i) + 1e-30;
      EXPECT_LT(rel(Vec3{b.fx[l], b.fy[l], b.fz[l]}, c.on_i, f_scale), 1e-12) << "lane " << l;
      EXPECT_LT(rel(Vec3{b.cx[l], b.cy[l], b.cz[l]}, cross(n, c.tangential_on_i), f_scale), 1e-12) << "lane " << l;
      EXPECT_LT(rel(Vec3{b.hx[l], b.hy[l], b.hz[l]}, spring, norm(spring) + 1e-30), 1e-12) << "lane " << l;
      EXPECT_NEAR(b.arm_i[l], arm_i, 1e-15);
      EXPECT_NEAR(b.arm_j[l], arm_j, 1e-15);
      const double fn = -dot(c.on_i, n);
      if (fn == 0.0) ++separating;
      else if (norm(c.tangential_on_i) >= (1.0 - 1e-12) * law.friction * fn) ++sliding;
      else ++sticking;
    }
  }
  // The draw covers all three regimes.
  EXPECT_GT(sliding, 50);
  EXPECT_GT(sticking, 50);
  EXPECT_GT(separating, 20);
}

TEST(ContactBatch, FrictionlessLanesHaveNoTangentialForce) {
  Material steel;
  steel.youngs_modulus = 200e9;
  steel.poisson_ratio = 0.29;
  steel.density = 7800.0;
  const PairLaw law = combine(&steel, &steel, 0.7, 0.0);
  const LawLane lane = law_lane(law);
  const double ri = 1e-3, m = 7800.0 * 4.0 / 3.0 * M_PI * 1e-9;  // [m], [kg]
  const Vec3 n = (1.0 / std::sqrt(3.0)) * Vec3{1.0, -1.0, 1.0};     // a normal off every axis
  ContactBatch b;
  b.size = 3;
  Vec3 expected[3];
  for (std::size_t l = 0; l < b.size; ++l) {
    const double overlap = 1e-6 * static_cast<double>(l + 1);  // [m]
    const double dist = 2.0 * ri - overlap;
    b.dx[l] = dist * n.x, b.dy[l] = dist * n.y, b.dz[l] = dist * n.z;
    b.dist2[l] = b.dx[l] * b.dx[l] + b.dy[l] * b.dy[l] + b.dz[l] * b.dz[l];
    b.r_i[l] = b.r_j[l] = ri;
    b.damping[l] = law.damping_factor * std::sqrt(2.0 * law.e_star * 0.5 * m);
    b.e_star[l] = lane.e_star;
    // Sliding sideways (along a tangent) and approaching along n.
    const Vec3 v = 0.1 * Vec3{1.0, 1.0, 0.0} - 0.01 * static_cast<double>(l) * n;  // [m/s]
    b.dvx[l] = v.x, b.dvy[l] = v.y, b.dvz[l] = v.z;
    const Vec3 d{b.dx[l], b.dy[l], b.dz[l]};
    const double exact = std::sqrt(b.dist2[l]);
    expected[l] = hertz_mindlin<false>(law, 2.0 * ri - exact, 0.5 * ri, 0.5 * m, (1.0 / exact) * d, v, 1e-7, nullptr).on_i;
  }
  evaluate<false>(b, 1e-7);
  for (std::size_t l = 0; l < b.size; ++l) {
    const Vec3 f{b.fx[l], b.fy[l], b.fz[l]};
    EXPECT_LT(norm(f - expected[l]), 1e-12 * norm(expected[l])) << "lane " << l;
    EXPECT_LT(norm(cross(f, n)), 1e-12 * norm(f)) << "lane " << l;  // along the normal only
    EXPECT_LT(dot(f, n), 0.0) << "lane " << l;                        // pushes i away from j
  }
}

}  // namespace
}  // namespace tpd::mechanics
