// `tpd bench heat-ranks` (under `mpirun -np R`, or alone for R = 1): the heat solve of the settled glass
// bed (bench/bed_heat.hpp) on R ranks by CVODE with hypre's PCG + BoomerAMG
// (thermal/cvode_ranks_integrator.hpp); per tolerance the wall time, CVODE's counts and <T> at the end,
// and the halo each rank exchanges per RHS. On one rank it also times the serial CVODE with hypre, with
// incomplete-Cholesky PCG and (N <= 2e4) with LDLT, for the solver comparison.
#pragma once
#include <cstddef>
#include <vector>

namespace tpd::bench {

int run_heat_ranks_bench(std::size_t n, const std::vector<double>& rtols);

}  // namespace tpd::bench
