// FIRE 2.0 (Guenole et al., Comput. Mater. Sci. 175, 109584, 2020) on the DEM state: translations,
// rotations and load-driven walls advanced by semi-implicit Euler with the contact forces of
// mechanics/contact_forces.hpp (the tangential springs carried as in any DEM step), and
//   P = sum F.v + T.w + F_w v_w;  P > 0 for more than N_delay steps: dt <- min(f_inc dt, dt_max), alpha <- f_alpha alpha;
//   P <= 0: dt <- max(f_dec dt, dt_min) (not within the first N_delay steps), alpha <- alpha_start, the half-step
//           correction x <- x - dt/2 v (the springs taken back with it), v <- 0;
//   mixing after the velocity update: v <- (1 - alpha) v + alpha |v~| / |F~| M^-1 F in mass-weighted
//   coordinates (v~ = M^1/2 v, F~ = M^-1/2 F; translations with walls, and rotations, each with its own norms),
//   FIRE's rule for unequal inertia, which density scaling (mechanics/density_scaling.hpp) makes very unequal.
// Stops on the equilibrium test (every 20 steps), at max_substeps, or after 2000 uphill steps in a row.
#pragma once
#include "mechanics/relaxation.hpp"

namespace tpd::mechanics {

// `substep_budget`: DEM steps it may take (options.max_substeps for FIRE on its own).
RelaxResult relax_fire(MechanicsSystem& s, const RelaxOptions& options, std::uint64_t substep_budget);

}  // namespace tpd::mechanics
