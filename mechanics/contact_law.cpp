// Combination rules of physics.md section 2: E* = [(1-nu_a^2)/E_a + (1-nu_b^2)/E_b]^-1,
// G* = [2(2-nu_a)(1+nu_a)/E_a + 2(2-nu_b)(1+nu_b)/E_b]^-1, damping from the restitution e.
//
// Deviation from physics.md, on purpose: the factor -2 sqrt(5/6) b with b = ln e / sqrt(ln^2 e + pi^2)
// comes from the linear spring-dashpot; on a Hertz contact it gives a restitution that does not depend
// on the impact speed but is not e (0.55 for a set 0.5, 0.72 for 0.7; tests/unit/test_hertz_collision).
// In units where the overlap obeys s'' = -s^(3/2) - c sqrt(3/2) s^(1/4) s' (s(0) = 0, s'(0) = 1) the
// restitution depends on the factor c alone, so we solve that equation for the c that gives e exactly,
// starting from the formula's value.
#include "mechanics/contact_law.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>

namespace tpd::mechanics {

double restitution_of_damping_factor(double c) {
  // RK4 on (s, u = s') of the dimensionless collision; the force is clamped at zero like the kernel's.
  const double k = c * std::sqrt(1.5);
  auto accel = [k](double s, double u) {
    if (s <= 0.0) return 0.0;
    const double f = -s * std::sqrt(s) - k * std::sqrt(std::sqrt(s)) * u;
    return f < 0.0 ? f : 0.0;
  };
  const double h = 2e-4;
  double s = 0.0, u = 1.0;
  for (int n = 0; n < 1000000; ++n) {
    const double k1s = u, k1u = accel(s, u);
    const double k2s = u + 0.5 * h * k1u, k2u = accel(s + 0.5 * h * k1s, u + 0.5 * h * k1u);
    const double k3s = u + 0.5 * h * k2u, k3u = accel(s + 0.5 * h * k2s, u + 0.5 * h * k2u);
    const double k4s = u + h * k3u, k4u = accel(s + h * k3s, u + h * k3u);
    const double s_new = s + h / 6.0 * (k1s + 2 * k2s + 2 * k3s + k4s);
    const double u_new = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (n > 0 && s_new <= 0.0) return -u_new;  // the separation speed over the approach speed
    if (std::abs(u_new) < 1e-12 && accel(s_new, u_new) == 0.0) return 0.0;  // stuck: e = 0
    s = s_new;
    u = u_new;
  }
  return 0.0;
}

static double solve_damping_factor(double e);

double damping_factor_from_restitution(double e) {
  if (e >= 1.0) return 0.0;
  // About 60 collision integrations: a scene asks once per pair law with the same e, so remember them.
  static std::mutex mutex;
  static std::map<double, double> known;  // e -> c
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = known.find(e); it != known.end()) return it->second;
  }
  const double c = solve_damping_factor(e);
  const std::lock_guard<std::mutex> lock(mutex);
  known.emplace(e, c);
  return c;
}

static double solve_damping_factor(double e) {
  // The restitution falls monotonically with c: bisect on [0, c_hi], c_hi grown until e(c_hi) < e.
  double lo = 0.0, hi = 1.0;
  while (restitution_of_damping_factor(hi) > e && hi < 1e3) hi *= 2.0;
  for (int it = 0; it < 60 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitution_of_damping_factor(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

PairLaw combine(const Material* a, const Material* b, double restitution, double friction) {
  auto inv_e = [](const Material* m) {
    return m ? (1.0 - m->poisson_ratio * m->poisson_ratio) / m->youngs_modulus : 0.0;
  };
  auto inv_g = [](const Material* m) {
    return m ? 2.0 * (2.0 - m->poisson_ratio) * (1.0 + m->poisson_ratio) / m->youngs_modulus : 0.0;
  };
  PairLaw law;
  law.e_star = 1.0 / (inv_e(a) + inv_e(b));
  law.g_star = 1.0 / (inv_g(a) + inv_g(b));
  law.friction = friction;
  law.damping_factor = damping_factor_from_restitution(restitution);
  return law;
}

double rayleigh_time(double radius, double density, double shear_modulus, double poisson_ratio) {
  return std::numbers::pi * radius * std::sqrt(density / shear_modulus) / (0.1631 * poisson_ratio + 0.8766);
}

}  // namespace tpd::mechanics
