// Dynamics shared out over the ranks (mechanics/domain_advance.hpp): the decomposition is made from the whole
// bed at the start and gathered back at the end; between the two, only the ranks' parts move.
#include "mechanics/domain_advance.hpp"

#include "mechanics/domain_mechanics.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::mechanics {

void advance_on_ranks(MechanicsSystem& whole, std::uint64_t n, const RadiusRamp* ramp) {
  if (!whole.model.contact) {
    if (ramp) advance_ramped(whole, *ramp, n);
    else advance(whole, n);
    return;
  }
  DomainMechanics domain(whole);
  if (ramp) domain.advance_ramped(*ramp, n);
  else domain.advance(n);
  domain.gather(whole);
}

}  // namespace tpd::mechanics
