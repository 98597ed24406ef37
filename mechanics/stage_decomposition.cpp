// A heat stage's mechanics on the ranks with one decomposition (mechanics/stage_decomposition.hpp): cut from
// the whole bed at the first call and kept; after each call the grains' motion goes back into the whole.
#include "mechanics/stage_decomposition.hpp"

#include <stdexcept>

#include "mechanics/contact_forces.hpp"
#include "mechanics/domain_relaxation.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::mechanics {

DomainMechanics& StageDecomposition::part(MechanicsSystem& whole) {
  if (!domain_ || whole.state_revision != gathered_at_) {
    if (stale_) throw std::logic_error("StageDecomposition: the whole changed while its springs were the ranks' (complete() first)");
    domain_.reset();  // one decomposition at a time
    domain_.emplace(whole);
    ++cuts_;
  }
  domain_->set_clock(whole.time, whole.dt);
  return *domain_;
}

void StageDecomposition::hand_back(MechanicsSystem& whole) {
  domain_->gather_motion(whole);
  refresh_contact_lists(whole);  // the lists the contact graph reads, for the grains where they are now
  gathered_at_ = whole.state_revision;
  stale_ = true;
}

void StageDecomposition::advance(MechanicsSystem& whole, std::uint64_t n, const RadiusRamp* ramp) {
  if (!whole.model.contact) {
    if (ramp) advance_ramped(whole, *ramp, n);
    else mechanics::advance(whole, n);
    return;
  }
  DomainMechanics& d = part(whole);
  if (ramp) d.advance_ramped(*ramp, n);
  else d.advance(n);
  hand_back(whole);
}

RelaxResult StageDecomposition::relax(MechanicsSystem& whole, const RelaxOptions& options) {
  if (!whole.model.contact) return mechanics::relax(whole, options);
  if (options.method == RelaxMethod::newton) {
    if (stale_) domain_->take_radii(whole);  // the expansion's radii, which the gather would overwrite
    complete(whole);
    domain_.reset();
    return relax_on_ranks(whole, options);
  }
  const bool fresh = !domain_ || whole.state_revision != gathered_at_;
  DomainMechanics& d = part(whole);
  if (!fresh) d.take_radii(whole);  // a fresh cut has them already
  const RelaxResult r = d.relax(options);
  hand_back(whole);
  return r;
}

bool StageDecomposition::complete(MechanicsSystem& whole) {
  if (!stale_) return false;
  if (whole.state_revision != gathered_at_)
    throw std::logic_error("StageDecomposition::complete: the whole changed since the ranks' motion was gathered");
  const double time = whole.time;  // [s] the stage loop's clock, which the ranks' sums of dt may miss by round-off
  domain_->gather(whole);
  whole.time = time;
  gathered_at_ = whole.state_revision;
  stale_ = false;
  return true;
}

}  // namespace tpd::mechanics
