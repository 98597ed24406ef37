// A heat stage's mechanics on MPI ranks, with one decomposition in space (mechanics/domain_mechanics.hpp) kept
// over the stage's macro-steps: its dynamic responses (n velocity-Verlet steps, the radii of the expansion
// ramped: mechanics/radius_ramp.hpp) and its quasi-static relaxations (FIRE or damped on the ranks' parts,
// as mechanics/domain_relaxation.hpp makes them) run on the ranks' parts, which only the first call cuts from
// the whole bed. After each call the whole gets the grains' motion and radii (what the heat side's contact
// graph reads); complete() brings the rest (forces, springs) when the outputs or a check read the whole.
#pragma once
#include <cstdint>
#include <optional>

#include "mechanics/domain_mechanics.hpp"
#include "mechanics/mechanics_system.hpp"
#include "mechanics/radius_ramp.hpp"
#include "mechanics/relaxation.hpp"

namespace tpd::mechanics {

// Every call is collective over MPI_COMM_WORLD (one rank without MPI), and `whole` must be the same on every
// rank. After advance() or relax() the whole holds the grains' positions, velocities, spins and radii, its
// clock, and contact lists brought up to date; its forces and springs are stale (forces_valid = false) until
// complete(). The ranks' parts are cut from the whole at the first call, and again when the whole has changed
// since the last gather (its state_revision: a force evaluation, a restore, a new grain order; the whole
// must then be complete). A bed without effect contact has nothing to decompose: it runs whole, as serially.
class StageDecomposition {
 public:
  // n steps of `whole` at its dt from its clock. `ramp`: null, or the radii to ramp over the n steps.
  void advance(MechanicsSystem& whole, std::uint64_t n, const RadiusRamp* ramp);
  // A relaxation of `whole` after its radii were set there (a quasi-static expansion): the ranks' parts take
  // the new radii and relax (fire, damped). Newton's global steps need the whole bed: the whole is completed
  // and handed to relax_on_ranks, and the next call cuts again. The same result on every rank.
  RelaxResult relax(MechanicsSystem& whole, const RelaxOptions& options);
  // The whole's forces, springs and lists from the ranks' parts, if the last call left them stale: what a
  // sample, a frame, a checkpoint or the end of the stage reads. The whole's clock is kept. Returns whether
  // it gathered (the whole's positions and radii are the same as before; its state_revision is new).
  bool complete(MechanicsSystem& whole);
  // The whole's state_revision while it holds only the grains' motion from the last call (what a contact
  // graph built from it was built from); ~0 when the whole is complete.
  std::uint64_t motion_revision() const { return stale_ ? gathered_at_ : ~std::uint64_t{0}; }
  // [-] how many times the ranks' parts were cut from the whole (1 for a stage whose whole nobody else touched).
  std::size_t cuts() const { return cuts_; }

 private:
  DomainMechanics& part(MechanicsSystem& whole);  // the decomposition, cut again if the whole changed
  void hand_back(MechanicsSystem& whole);         // the motion and radii into the whole, its lists refreshed

  std::optional<DomainMechanics> domain_;
  std::uint64_t gathered_at_ = 0;  // the whole's state_revision after the last gather
  bool stale_ = false;             // the whole's forces and springs are older than its grains' motion
  std::size_t cuts_ = 0;
};

}  // namespace tpd::mechanics
