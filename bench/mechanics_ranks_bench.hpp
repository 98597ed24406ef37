// `tpd bench mechanics-ranks` (under `mpirun -np R`, or alone): the settled glass bed (bench/settled_bed.hpp)
// decomposed over R ranks (mechanics/domain_mechanics.hpp): per size the time of `steps` steps, particle-steps
// per second, the halo (ghosts, messages, bytes, time), one gather of the whole bed and of its motion; then a
// relaxation of the bed grown by 3e-4 in radius (mechanics/domain_relaxation.hpp: FIRE with density scaling),
// cut at `relax_substeps` substeps so that its rate is what is timed; and `response_macro_steps` macro-steps
// of a heat stage's dynamic response (100 DEM steps each, the grains growing; mechanics/stage_decomposition.hpp).
// On one rank also the serial stepper, relaxation and response on the same bed.
#pragma once
#include <cstddef>
#include <vector>

namespace tpd::bench {

int run_mechanics_ranks_bench(const std::vector<std::size_t>& sizes, std::size_t steps, std::size_t relax_substeps,
                              std::size_t response_macro_steps);

}  // namespace tpd::bench
