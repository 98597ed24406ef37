// Real-time dynamics of a bed that every MPI rank holds whole (a heat stage's dynamic response), shared out
// over the ranks: the bed is decomposed in space (mechanics/domain_mechanics.hpp), advanced by n velocity-Verlet
// steps, with the radii of a dynamic expansion response ramped (mechanics/radius_ramp.hpp). The decomposition
// is kept from call to call (a heat stage's macro-steps): only the first call cuts it. After each call the
// whole gets the grains' motion and radii (what the heat side's contact graph reads); complete() brings the
// rest (forces, springs) when the outputs or a check read the whole.
#pragma once
#include <cstdint>
#include <optional>

#include "mechanics/domain_mechanics.hpp"
#include "mechanics/mechanics_system.hpp"
#include "mechanics/radius_ramp.hpp"

namespace tpd::mechanics {

class DynamicsOnRanks {
 public:
  // n steps of `whole` at its dt from its clock; then the whole holds the grains' positions, velocities,
  // spins and radii, its contact lists are brought up to date, and its forces and springs are stale
  // (forces_valid = false) until complete(). Collective over MPI_COMM_WORLD (one rank without MPI); `whole`
  // must be the same on every rank. `ramp`: null, or the radii to ramp over the n steps. The ranks' parts
  // are cut from the whole at the first call, and again when the whole has changed since the last gather
  // (its state_revision: a force evaluation, a restore, a new order; the whole must then be complete). A
  // bed without effect contact has nothing to decompose: advanced whole, as serially.
  void advance(MechanicsSystem& whole, std::uint64_t n, const RadiusRamp* ramp);
  // The whole's forces, springs and lists from the ranks' parts, if the last call left them stale: what a
  // sample, a frame, a checkpoint or the end of the stage reads. Collective.
  void complete(MechanicsSystem& whole);
  // [-] how many times the ranks' parts were cut from the whole (1 for a stage whose whole nobody else touched).
  std::size_t cuts() const { return cuts_; }

 private:
  std::optional<DomainMechanics> domain_;
  std::uint64_t gathered_at_ = 0;  // the whole's state_revision after the last gather
  bool stale_ = false;             // the whole's forces and springs are older than its grains' motion
  std::size_t cuts_ = 0;
};

}  // namespace tpd::mechanics
