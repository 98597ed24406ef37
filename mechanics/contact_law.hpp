// Hertz-Mindlin contact law with restitution-based damping (physics.md section 2), as a stateless
// kernel of plain values. For overlap d, a = sqrt(R* d):
//   F_n = 4/3 E* a d - gamma_n v_n,   gamma_n = c sqrt(S_n m*),  S_n = 2 E* a
//   F_t = k_t xi + gamma_t v_t,        k_t = 8 G* a,  gamma_t = c sqrt(k_t m*),  |F_t| <= mu F_n
// with c set so a collision rebounds with the stated restitution e (physics.md gives
// c = -2 sqrt(5/6) ln e / sqrt(ln^2 e + pi^2), which misses e; see contact_law.cpp), and xi the
// incremental tangential displacement kept per contact.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "mechanics/material.hpp"
#include "mechanics/vec3.hpp"

namespace tpd::mechanics {

// Material constants of one pair of materials, combined once per run.
struct PairLaw {
  double e_star = 0.0;          // [Pa] effective Young's modulus E*
  double g_star = 0.0;          // [Pa] effective shear modulus G*
  double friction = 0.0;        // [-] Coulomb mu
  double damping_factor = 0.0;  // [-] -2 sqrt(5/6) b >= 0; zero without damping (e = 1)
};

// The damping factor c (gamma_n = c sqrt(S_n m*)) whose Hertz collision rebounds with restitution e.
// physics.md's c = -2 sqrt(5/6) ln e / sqrt(ln^2 e + pi^2) misses e on a Hertz contact; see contact_law.cpp.
double damping_factor_from_restitution(double restitution);
// The restitution a Hertz contact with damping factor c gives (independent of impact speed).
double restitution_of_damping_factor(double c);

// PairLaw for materials a and b; a null pointer stands for a rigid wall (its 1/E term is zero).
PairLaw combine(const Material* a, const Material* b, double restitution, double friction);

// The law of every ordered pair of law indices: materials 0..M-1 and, at index M, the rigid wall.
class ContactTable {
 public:
  ContactTable() = default;
  ContactTable(std::size_t count, std::vector<PairLaw> laws) : count_(count), laws_(std::move(laws)) {}
  const PairLaw& operator()(std::size_t a, std::size_t b) const { return laws_[a * count_ + b]; }
  PairLaw& at(std::size_t a, std::size_t b) { return laws_[a * count_ + b]; }
  std::size_t count() const { return count_; }

 private:
  std::size_t count_ = 0;
  std::vector<PairLaw> laws_;
};

// Output of one contact evaluation: the force on body i (j gets its negative), the elastic part of
// the normal force and the tangential force (for the torques).
struct ContactForce {
  Vec3 on_i;               // [N]
  Vec3 tangential_on_i;    // [N]
  double normal_elastic;   // [N]
};

// The stored tangential displacement xi [m] rotated into the tangent plane of the normal n, keeping its
// length (a zero spring stays zero: the projection leaves it and the scale is 1). Selects, not branches: a
// mispredicted branch here costs more than the root it would save.
inline Vec3 into_tangent_plane(Vec3 h, const Vec3& n) {
  const double h2_old = dot(h, h);
  h -= dot(h, n) * n;
  const double h2_new = dot(h, h);
  h *= (h2_old > 0.0 && h2_new > 0.0) ? std::sqrt(h2_old / h2_new) : 1.0;
  return h;
}

// One contact. n: unit normal from i towards j; v_rel: velocity of j's contact point relative to
// i's [m/s]; xi: the tangential history [m], updated in place when Friction is on.
template <bool Friction>
inline ContactForce hertz_mindlin(const PairLaw& law, double overlap, double r_star, double m_star,
                                  const Vec3& n, const Vec3& v_rel, double dt, Vec3* xi) {
  const double a = std::sqrt(r_star * overlap);                       // [m] contact radius
  const double fn_el = (4.0 / 3.0) * law.e_star * a * overlap;        // [N]
  const double s_n = 2.0 * law.e_star * a;                            // [N/m]
  const double gamma_n = law.damping_factor * std::sqrt(s_n * m_star);  // [kg/s]
  const double v_n = dot(v_rel, n);                                   // [m/s] < 0 approaching
  double fn = fn_el - gamma_n * v_n;
  fn = fn < 0.0 ? 0.0 : fn;  // no adhesion: damping never pulls the grains together
  ContactForce out{-fn * n, Vec3{}, fn_el};
  if constexpr (Friction) {
    const Vec3 v_t = v_rel - v_n * n;
    Vec3 h = into_tangent_plane(*xi, n);
    h += dt * v_t;
    const double k_t = 8.0 * law.g_star * a;                            // [N/m]
    const double gamma_t = law.damping_factor * std::sqrt(k_t * m_star);  // [kg/s]
    Vec3 ft = k_t * h + gamma_t * v_t;
    const double cap = law.friction * fn;
    const double ft2 = dot(ft, ft);
    if (ft2 > cap * cap) {
      // Sliding (rare in a bed at rest, so a well-predicted branch): F_t on the Coulomb cone, and the
      // spring set so that it alone would give that force.
      ft *= cap / std::sqrt(ft2);
      h = (1.0 / k_t) * (ft - gamma_t * v_t);
    }
    *xi = h;
    out.on_i += ft;
    out.tangential_on_i = ft;
  }
  return out;
}

// Rayleigh time dt_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766) of a grain of radius r [m] -> [s]: the
// time scale of the contact's surface waves, which the mechanics step is a fraction of.
double rayleigh_time(double radius, double density, double shear_modulus, double poisson_ratio);

}  // namespace tpd::mechanics
