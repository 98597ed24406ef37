// Dynamics shared out over the ranks (mechanics/domain_advance.hpp): the decomposition is made from the whole
// bed at the first call and kept; after each call the ranks' parts are gathered back into the whole.
#include "mechanics/domain_advance.hpp"

#include <stdexcept>
#include <cstdlib>

#include "mechanics/contact_forces.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::mechanics {

void DynamicsOnRanks::advance(MechanicsSystem& whole, std::uint64_t n, const RadiusRamp* ramp) {
  if (!whole.model.contact) {
    if (ramp) advance_ramped(whole, *ramp, n);
    else mechanics::advance(whole, n);
    return;
  }
  if (!domain_ || whole.state_revision != gathered_at_) {
    if (stale_) throw std::logic_error("DynamicsOnRanks: the whole changed while its springs were the ranks' (complete() first)");
    domain_.reset();  // one decomposition at a time
    domain_.emplace(whole);
    ++cuts_;
  }
  domain_->set_clock(whole.time, whole.dt);
  if (ramp) domain_->advance_ramped(*ramp, n);
  else domain_->advance(n);
  domain_->gather_motion(whole);
  refresh_contact_lists(whole);  // the lists the contact graph reads, for the grains where they are now
  gathered_at_ = whole.state_revision;
  stale_ = true;
  if (std::getenv("TPD_FULL")) complete(whole);
}

void DynamicsOnRanks::complete(MechanicsSystem& whole) {
  if (!stale_) return;
  if (whole.state_revision != gathered_at_)
    throw std::logic_error("DynamicsOnRanks::complete: the whole changed since the ranks' motion was gathered");
  const double time = whole.time;  // [s] the stage loop's clock, which the ranks' sums of dt may miss by round-off
  domain_->gather(whole);
  whole.time = time;
  gathered_at_ = whole.state_revision;
  stale_ = false;
}

}  // namespace tpd::mechanics
