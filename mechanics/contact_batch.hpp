// A batch of touching grain-grain contacts in structure-of-arrays form and the Hertz-Mindlin law of
// mechanics/contact_law.hpp evaluated across it lane by lane, so that the compiler runs SIMD lanes over
// contacts: the same formulas as hertz_mindlin, with selects instead of branches and
// gamma_t = c sqrt(k_t m*) = gamma_n sqrt(4 G* / E*) (k_t / S_n = 4 G* / E*), one square root fewer.
#pragma once
#include <cstddef>
#include <cstdint>

#include "mechanics/contact_law.hpp"
#include "mechanics/vec3.hpp"

namespace tpd::mechanics {

// The per-law constants a lane reads (index = a pair's law row, see PairConstants).
struct LawLane {
  double e_star = 0.0;            // [Pa] E*
  double g_star = 0.0;            // [Pa] G*
  double friction = 0.0;          // [-] Coulomb mu
  double tangential_ratio = 0.0;  // [-] sqrt(4 G* / E*) = gamma_t / gamma_n
};
LawLane law_lane(const PairLaw& law);

struct ContactBatch {
  static constexpr std::size_t capacity = 64;
  std::size_t size = 0;
  // Which contact each lane is: grains i < j and the listed pair k (its spring).
  std::uint32_t i[capacity], j[capacity], k[capacity];
  // Inputs.
  alignas(64) double dx[capacity], dy[capacity], dz[capacity];  // [m] x_j - x_i
  alignas(64) double dist2[capacity];                           // [m^2] |x_j - x_i|^2
  alignas(64) double r_i[capacity], r_j[capacity];              // [m] radii
  alignas(64) double damping[capacity];  // [kg/(s m^(1/2))] c sqrt(2 E* m*): gamma_n = damping sqrt(a)
  alignas(64) double e_star[capacity], g_star[capacity], friction[capacity], tangential_ratio[capacity];
  alignas(64) double dvx[capacity], dvy[capacity], dvz[capacity];  // [m/s] v_j - v_i
  alignas(64) double wix[capacity], wiy[capacity], wiz[capacity];  // [rad/s] omega_i
  alignas(64) double wjx[capacity], wjy[capacity], wjz[capacity];  // [rad/s] omega_j
  alignas(64) double hx[capacity], hy[capacity], hz[capacity];     // [m] the spring in; the spring out
  // Outputs.
  alignas(64) double fx[capacity], fy[capacity], fz[capacity];     // [N] force on i (j gets minus it)
  alignas(64) double cx[capacity], cy[capacity], cz[capacity];     // [N] n x F_t: torque on i = r_i' (n x F_t)
  alignas(64) double arm_i[capacity], arm_j[capacity];             // [m] r' = r - d/2, centre to contact point
};

// Evaluates lanes 0..size-1: forces, torque arms and (with Friction) the updated springs.
template <bool Friction>
void evaluate(ContactBatch& b, double dt);

}  // namespace tpd::mechanics
