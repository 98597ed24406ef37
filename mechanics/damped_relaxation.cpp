// Damped velocity Verlet to equilibrium; the substep may follow the contacts' stability limit.
#include "mechanics/damped_relaxation.hpp"

#include <algorithm>

#include "mechanics/density_scaling.hpp"
#include "mechanics/verlet_stepper.hpp"
#include <optional>

namespace tpd::mechanics {

RelaxResult relax_damped(MechanicsSystem& s, const RelaxOptions& options, std::uint64_t substep_budget) {
  StepHalo* const halo = options.halo;
  RelaxResult r;
  RestForces rest;
  const double dt = s.dt;
  const StepOptions damping{options.local_damping};
  std::optional<DensityScaling> scaling;
  if (options.density_scaling) {
    scaling.emplace(s, halo);
    s.dt = scaling->step();
    s.forces_valid = false;
  }
  if (!s.forces_valid) advance(s, 0, damping, halo);
  while (true) {
    if (options.contact_step_fraction > 0.0 && !scaling)
      s.dt = std::min(options.max_step_ratio * dt, std::max(dt, options.contact_step_fraction * relaxation_time_step(s, halo)));
    if (balance_reached_or_stopped(s, options, rest, r) || r.substeps >= substep_budget) break;
    if (scaling) scaling->rescale(rest);
    advance(s, options.check_every, damping, halo);
    r.substeps += options.check_every;
  }
  s.dt = dt;
  return r;
}

}  // namespace tpd::mechanics
