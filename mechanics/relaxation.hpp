// Quasi-static relaxation: advance with Cundall's local damping until the packing is in static
// equilibrium, judged by the unbalanced-force ratio (Yade's unbalancedForce):
//   U = mean_i |F_i| / mean_c |F_n,c|  (F_i: net force on grain i incl. gravity; F_n,c: contact forces)
// or, every grain on its own, U = max_i |F_i| / (m_i |g| + sum_c |F_n,c|) over the grain's contacts
// (a grain falling freely has U = 1, so no rattler is left floating: the mean criterion misses one that
// weighs 1e-5 of a contact force); plus, for load-driven walls, |load + F_wall . n| / load.
// Stops when U <= tolerance or at a cap.
#pragma once
#include <cstdint>

#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

enum class ForceCriterion { mean, every_grain };

struct RelaxOptions {
  double force_tolerance = 1e-4;     // [-] on U
  ForceCriterion criterion = ForceCriterion::mean;
  std::uint64_t max_substeps = 200000;
  double local_damping = 0.7;        // [-] Cundall alpha
  std::uint64_t check_every = 50;    // substeps between tests of U
  // > 0: the substep is this fraction of the contacts' own stability limit (see relaxation_time_step),
  // at most max_step_ratio times the mechanics step; 0: the mechanics step (a fraction of the Rayleigh time).
  double contact_step_fraction = 0.0;
  double max_step_ratio = 20.0;
};

struct RelaxResult {
  std::uint64_t substeps = 0;
  double unbalanced = 0.0;  // [-] U at the end
  bool converged = false;
};

double unbalanced_force_ratio(const MechanicsSystem& s, ForceCriterion criterion = ForceCriterion::mean);

// The stability limit of velocity Verlet on the current contacts [s]: min over grains of
// sqrt(m_eff / K_i), m_eff = m / 3.5 (a grain's translation and rotation together at a tangential
// contact: 1 / (1/m + r^2/I) with I = 2/5 m r^2) and K_i = 2 sum_c k_n,c (normal stiffness
// k_n = dF/dd = 3/2 F_n / d; the factor 2 covers the tangential spring, k_t / k_n = 2 (1 - nu) / (2 - nu) <= 1),
// and over load-driven walls of sqrt(M / sum_c k_n,c). Infinite without contacts. Under gravity alone the
// contacts are soft (overlaps of nanometres) and this is many times the Rayleigh-time step.
double relaxation_time_step(const MechanicsSystem& s);
// Relaxes to equilibrium; velocities are zeroed at the end (a quasi-static state has none).
// The mechanics clock (s.time) does not advance: relaxation is not physical time.
RelaxResult relax(MechanicsSystem& s, const RelaxOptions& options);

}  // namespace tpd::mechanics
