// Quasi-static relaxation: advance with Cundall's local damping until the packing is in static
// equilibrium, judged by the unbalanced-force ratio (Yade's unbalancedForce):
//   U = mean_i |F_i| / mean_c |F_n,c|  (F_i: net force on grain i incl. gravity; F_n,c: contact forces)
// plus, for load-driven walls, |load + F_wall . n| / load. Stops when U <= tolerance or at a cap.
#pragma once
#include <cstdint>

#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

struct RelaxOptions {
  double force_tolerance = 1e-4;     // [-] on U
  std::uint64_t max_substeps = 200000;
  double local_damping = 0.7;        // [-] Cundall alpha
  std::uint64_t check_every = 50;    // substeps between tests of U
};

struct RelaxResult {
  std::uint64_t substeps = 0;
  double unbalanced = 0.0;  // [-] U at the end
  bool converged = false;
};

double unbalanced_force_ratio(const MechanicsSystem& s);
// Relaxes to equilibrium; velocities are zeroed at the end (a quasi-static state has none).
// The mechanics clock (s.time) does not advance: relaxation is not physical time.
RelaxResult relax(MechanicsSystem& s, const RelaxOptions& options);

}  // namespace tpd::mechanics
