// A x = r solved by hypre: conjugate gradients preconditioned by one BoomerAMG V-cycle, through hypre's
// IJ / ParCSR interface. The matrix object is kept while A's pattern holds (its values are set again in
// place); the AMG hierarchy is built again at each factorize, for the A of that call. One rank
// (MPI_COMM_SELF) here: the rows are all ours.
#pragma once
#include <memory>

#include "numerics/spd_solver.hpp"

namespace tpd::numerics {

// Throws std::runtime_error in a build without MPI and hypre (TPD_MPI=OFF).
std::unique_ptr<SpdSolver> make_hypre_solver(double tolerance);

}  // namespace tpd::numerics
