// A relaxation shared out over the ranks (mechanics/domain_relaxation.hpp): the decomposition is made from the
// whole bed at the start and gathered back at the end; between the two, only the ranks' parts move.
#include "mechanics/domain_relaxation.hpp"

#include "mechanics/contact_forces.hpp"
#include "mechanics/domain_mechanics.hpp"
#include "mechanics/newton_relaxation.hpp"

namespace tpd::mechanics {

RelaxResult relax_on_ranks(MechanicsSystem& whole, const RelaxOptions& options) {
  if (!whole.model.contact) return relax(whole, options);
  RelaxResult r;
  RelaxOptions rest_of_it = options;
  if (options.method == RelaxMethod::newton) {
    // The global steps on every rank's whole bed; relax's end (at rest, the clock unchanged) if they finish.
    if (newton_steps(whole, options, r)) {
      r.method = RelaxMethod::newton;
      compute_forces(whole);  // relax's end: the at-rest forces in place (the steps leave the grains at rest)
      return r;
    }
    rest_of_it = newton_finish_options(options);
  }
  DomainMechanics domain(whole);
  const RelaxResult decomposed = domain.relax(rest_of_it);
  domain.gather(whole);
  if (options.method != RelaxMethod::newton) return decomposed;
  add_newton_finish(r, decomposed);
  r.method = RelaxMethod::newton;
  return r;
}

}  // namespace tpd::mechanics
