// Static equilibrium by Newton steps on the tangent stiffness of the current contacts
// (mechanics/contact_stiffness.hpp), then FIRE: with R the generalised at-rest force,
//   (K + lambda D) q = R,   lambda = 1e-6 min_i K_ii / D_ii over the coordinates that touch something,
// D the generalised mass (lambda keeps K's mechanisms finite without touching the load-bearing ones; a grain
// touching fewer than two bodies is held). q is limited grain by grain: no grain moves more than a quarter of
// the skin, and no gap closes by more than itself plus the overlap that would carry the force driving the
// pair. The steps go on while each halves the largest ratio of the skeleton (grains touching two bodies or
// more with more than 20 weights on their contacts, and the load-driven walls); the light grains, whose
// overlaps of nanometres no linearisation of the bed holds, the sliding contacts and the falls are left to
// FIRE with density scaling (mechanics/fire_relaxation.hpp), which ends on the common test.
// Measured (docs/accuracy.md): the global steps take the skeleton of a pressed bed to 1e-3..1e-2 in one or
// two factorisations, and the FIRE that follows needs about as many steps as FIRE from the start.
#pragma once
#include "mechanics/relaxation.hpp"

namespace tpd::mechanics {

RelaxResult relax_newton(MechanicsSystem& s, const RelaxOptions& options);

// Its two parts. The global steps, counted into r: true when they end the relaxation (balanced, or asked to
// stop), false when FIRE is to finish. The FIRE finish's options (density scaling on), and what its result
// adds to the global steps' r.
bool newton_steps(MechanicsSystem& s, const RelaxOptions& options, RelaxResult& r);
RelaxOptions newton_finish_options(const RelaxOptions& options);
void add_newton_finish(RelaxResult& r, const RelaxResult& finish);

}  // namespace tpd::mechanics
