// CVODE on the ranks of MPI_COMM_WORLD: the network heat equation C dT/dt = b - L T with grain i's row
// owned by the rank whose block [lo, hi) holds i (blocks of equal size in rank order; grains in spatial
// order make each block a slab of the bed). The state is an NVECTOR_PARALLEL of the owned rows; each RHS
// exchanges the temperatures of the neighbours other ranks own (the halo, MPI_Alltoallv); the Newton
// systems (C + gamma L) x = C r are solved by hypre's PCG + BoomerAMG on the same row blocks; the wall heat
// quadrature sums the ranks' shares (MPI_Allreduce). Every rank holds the whole operator (the contact graph
// is not distributed yet) and gets the whole temperature field back at the end of each advance.
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "thermal/thermal_integrator.hpp"

namespace tpd::thermal {

// The first row of rank r's block when n rows are cut into blocks for R ranks: n r / R.
int block_first(std::size_t n, int r, int ranks);
// The rows outside lo <= i < hi that the rows of the block couple to through L (the ghosts whose
// temperatures the block receives at each RHS), sorted.
std::vector<int> block_ghosts(const HeatOperator& op, int lo, int hi);

// Collective over MPI_COMM_WORLD in every call. Throws std::runtime_error in a build without MPI.
std::unique_ptr<ThermalIntegrator> make_cvode_ranks_integrator(const IntegratorSpec& spec);

}  // namespace tpd::thermal
