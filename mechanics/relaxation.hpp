// Quasi-static relaxation: the packing's answer to a change of radii (or loads), brought to static
// equilibrium by one of three methods behind one slot, each ending on the same test of the true,
// undamped forces (mechanics/equilibrium.hpp):
//   newton: Newton steps on the tangent stiffness K of the current contacts (mechanics/newton_relaxation.hpp),
//           (K + lambda D) q = R, while they halve the skeleton's imbalance, then FIRE with density scaling;
//   fire:   FIRE 2.0 (Guenole et al., Comput. Mater. Sci. 175, 109584, 2020): the explicit DEM stepper with
//           velocity mixing and an adaptive step, driven to the nearest minimum; with density scaling
//           (mechanics/density_scaling.hpp) by default;
//   damped: velocity Verlet with Cundall's local damping F -= alpha |F| sign(v) (the reference).
// Velocities are zero at the end, and particles.force/torque and the walls' forces hold the at-rest forces.
// The mechanics clock (s.time, s.steps, s.dt) does not advance: relaxation is not physical time.
#pragma once
#include <cstdint>
#include <string>

#include "mechanics/equilibrium.hpp"
#include "mechanics/mechanics_system.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::mechanics {

enum class RelaxMethod { newton, fire, damped };
std::string name_of(RelaxMethod m);

struct RelaxOptions {
  RelaxMethod method = RelaxMethod::newton;
  double force_tolerance = 1e-4;  // [-] on U
  ForceCriterion criterion = ForceCriterion::every_grain;
  std::uint64_t max_substeps = 200000;  // fire and damped (and newton's FIRE finish): cap on DEM steps
  std::uint64_t max_iterations = 4;     // newton: cap on global steps before FIRE finishes
  double local_damping = 0.7;           // [-] damped: Cundall alpha
  std::uint64_t check_every = 50;       // damped: substeps between tests of U (fire tests every 20)
  // > 0: the substep (damped) or FIRE's first step is this fraction of the contacts' own stability limit
  // (see relaxation_time_step), at most max_step_ratio times the mechanics step; 0: the mechanics step.
  double contact_step_fraction = 0.0;
  double max_step_ratio = 20.0;
  // fire and damped: density scaling (mechanics/density_scaling.hpp), each grain's inertia raised to its
  // own contacts' stiffness so the step follows the softest contacts; contact_step_fraction is then unused.
  bool density_scaling = false;
  // Asked at every test of the balance (fire, damped, newton's FIRE finish): true gives up at once
  // (RelaxResult::stopped), so a Ctrl-C is answered within a few substeps, not at the end of a relaxation.
  bool (*stop)() = nullptr;
  // On a rank of a bed decomposed in space (mechanics/domain_mechanics.hpp: DomainMechanics::relax): the
  // ghosts' exchange around every force pass and the tests' sums over the ranks; nullptr: a whole bed.
  // Newton's global steps need the whole bed (DomainMechanics::relax runs them before it decomposes).
  StepHalo* halo = nullptr;
};

struct RelaxResult {
  RelaxMethod method = RelaxMethod::newton;  // the method asked for
  std::uint64_t substeps = 0;       // DEM steps (fire, damped, and FIRE finishing a Newton solve)
  std::uint64_t iterations = 0;     // Newton iterations
  std::uint64_t linear_solves = 0;  // factorisations of K + lambda D
  bool finished_by_fire = false;    // newton stalled and FIRE finished
  double unbalanced = 0.0;          // [-] U at the end
  std::size_t unbalanced_count = 0; // grains and load walls above the tolerance at the end
  bool converged = false;
  bool stopped = false;             // options.stop said so before the balance was reached
};

// The stability limit of velocity Verlet on the current contacts [s]: min over grains of
// sqrt(m_eff / K_i), m_eff = m / 3.5 (a grain's translation and rotation together at a tangential
// contact: 1 / (1/m + r^2/I) with I = 2/5 m r^2) and K_i = 2 sum_c k_n,c (normal stiffness
// k_n = dF/dd = 3/2 F_n / d; the factor 2 covers the tangential spring, k_t / k_n = 2 (1 - nu) / (2 - nu) <= 1),
// and over load-driven walls of sqrt(M / sum_c k_n,c). Infinite without contacts. Under gravity alone the
// contacts are soft (overlaps of nanometres) and this is many times the Rayleigh-time step. On a rank
// (halo): the minimum over every rank's grains, the walls' stiffness summed over the ranks.
double relaxation_time_step(const MechanicsSystem& s, StepHalo* halo = nullptr);

RelaxResult relax(MechanicsSystem& s, const RelaxOptions& options);

// The test every method makes between its steps: U of the packing at rest into r (ratio and count);
// true when the relaxation ends here, balanced (r.converged) or asked to stop (r.stopped).
bool balance_reached_or_stopped(MechanicsSystem& s, const RelaxOptions& options, RestForces& rest, RelaxResult& r);

}  // namespace tpd::mechanics
