// A x = r solved by hypre: conjugate gradients preconditioned by one BoomerAMG V-cycle, through hypre's
// IJ / ParCSR interface. The matrix object is kept while A's pattern holds (its values are set again in
// place); the AMG hierarchy is built again at each factorize, for the A of that call. As an SpdSolver it
// runs on one rank (MPI_COMM_SELF); HypreRowSolver solves on the ranks of a communicator, each owning a
// block of rows.
#pragma once
#include <Eigen/Sparse>
#include <memory>

#include "numerics/spd_solver.hpp"

#ifdef TPD_HAVE_MPI
#include <mpi.h>
#endif

namespace tpd::numerics {

// Throws std::runtime_error in a build without MPI and hypre (TPD_MPI=OFF).
std::unique_ptr<SpdSolver> make_hypre_solver(double tolerance);

#ifdef TPD_HAVE_MPI
// PCG + BoomerAMG on the ranks of `comm`: every rank holds the whole symmetric A (its lower triangle is
// read) and owns the rows lo <= i < hi, the ranks' blocks in rank order covering 0 .. n-1.
class HypreRowSolver {
 public:
  HypreRowSolver(MPI_Comm comm, double tolerance);  // tolerance: [-] relative residual ||r|| / ||b||
  ~HypreRowSolver();
  HypreRowSolver(const HypreRowSolver&) = delete;
  HypreRowSolver& operator=(const HypreRowSolver&) = delete;
  // Collective. same_pattern: A has the pattern (and the row blocks) of the previous call.
  void factorize(const Eigen::SparseMatrix<double>& A, bool same_pattern, int lo, int hi);
  // Collective: x[0 .. hi - lo) = the owned rows of A^-1 r, from the initial guess in x. Throws when PCG
  // does not converge.
  void solve(const double* r, double* x);
  long iterations() const;  // PCG iterations summed over the solves

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
#endif

}  // namespace tpd::numerics
