// Relaxation by damped dynamics, the reference method: velocity Verlet with Cundall's local non-viscous
// damping F_k -= alpha |F_k| sign(v_k) (as in PFC and Yade's NewtonIntegrator), tested every check_every
// substeps on the undamped at-rest forces (mechanics/equilibrium.hpp), never on the damped ones.
#pragma once
#include "mechanics/relaxation.hpp"

namespace tpd::mechanics {

// `substep_budget`: DEM steps it may take (options.max_substeps on its own).
RelaxResult relax_damped(MechanicsSystem& s, const RelaxOptions& options, std::uint64_t substep_budget);

}  // namespace tpd::mechanics
