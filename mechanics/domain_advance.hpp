// Real-time dynamics of a bed that every MPI rank holds whole (a heat stage's dynamic response), shared out
// over the ranks: the bed is decomposed in space (mechanics/domain_mechanics.hpp), advanced by n velocity-Verlet
// steps, with the radii of a dynamic expansion response ramped (mechanics/radius_ramp.hpp), and gathered back
// into the whole on every rank.
#pragma once
#include <cstdint>

#include "mechanics/mechanics_system.hpp"
#include "mechanics/radius_ramp.hpp"

namespace tpd::mechanics {

// Collective over MPI_COMM_WORLD (one rank without MPI); `whole` must be the same on every rank. `ramp`:
// null, or the radii to ramp over the n steps. A bed without effect contact has nothing to decompose: it is
// advanced whole, as serially.
void advance_on_ranks(MechanicsSystem& whole, std::uint64_t n, const RadiusRamp* ramp);

}  // namespace tpd::mechanics
