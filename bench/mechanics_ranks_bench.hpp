// `tpd bench mechanics-ranks` (under `mpirun -np R`, or alone): the settled glass bed (bench/settled_bed.hpp)
// decomposed over R ranks (mechanics/domain_mechanics.hpp): per size the time of `steps` steps, particle-steps
// per second, the halo (ghosts, messages, bytes, time), one gather of the whole bed and of its motion; on one
// rank also the serial stepper on the same bed.
#pragma once
#include <cstddef>
#include <vector>

namespace tpd::bench {

int run_mechanics_ranks_bench(const std::vector<std::size_t>& sizes, std::size_t steps);

}  // namespace tpd::bench
