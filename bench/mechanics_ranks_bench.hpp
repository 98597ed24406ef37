// `tpd bench mechanics-ranks` (under `mpirun -np R`, or alone for R = 1): the mechanics step of the settled
// glass bed (bench/settled_bed.hpp) decomposed over R ranks (mechanics/domain_mechanics.hpp), per size the
// wall time of `steps` steps between barriers, particle-steps per second, and what the halo costs: ghosts,
// messages and bytes per step, time in the exchange and in the rebuilds. On one rank it also times the
// serial stepper on the same bed, so the decomposition's own overhead shows; and the time of one gather of
// the whole bed onto every rank (what `tpd run` does for a frame, a sample or a checkpoint) and of its motion alone.
#pragma once
#include <cstddef>
#include <vector>

namespace tpd::bench {

int run_mechanics_ranks_bench(const std::vector<std::size_t>& sizes, std::size_t steps);

}  // namespace tpd::bench
