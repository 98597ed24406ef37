// The quasi-static relaxation (mechanics/relaxation.hpp) of a bed that every MPI rank holds whole, shared out
// over the ranks: FIRE and the damped method run on the bed decomposed in space (mechanics/domain_mechanics.hpp),
// their tests, FIRE's power and its mixing norms summed (in rank order) or maximised over the ranks, so that
// every rank takes the same branches; Newton's global steps run on the whole bed on every rank (the same
// bits everywhere: they need the whole stiffness matrix), its FIRE finish decomposed. The relaxed bed is
// gathered back into the whole on every rank.
#pragma once
#include "mechanics/mechanics_system.hpp"
#include "mechanics/relaxation.hpp"

namespace tpd::mechanics {

// Collective over MPI_COMM_WORLD (one rank without MPI); `whole` must be the same on every rank. A bed
// without effect contact has nothing to decompose: relaxed whole, as relax does.
RelaxResult relax_on_ranks(MechanicsSystem& whole, const RelaxOptions& options);

}  // namespace tpd::mechanics
