// Sparse symmetric positive definite solvers A x = r, shared by the heat side (C + gamma L of an
// implicit step) and the mechanics (the tangent stiffness K + lambda D of the static solve): Eigen's
// SimplicialLDLT (symbolic analysis kept while the pattern does not change), CHOLMOD's supernodal
// Cholesky, conjugate gradients with an incomplete-Cholesky preconditioner, and hypre's conjugate gradients
// with an algebraic-multigrid preconditioner (numerics/hypre_solver.hpp).
#pragma once
#include <Eigen/Sparse>
#include <memory>

namespace tpd::numerics {

enum class SpdSolverKind { ldlt, cholmod, pcg, hypre };

class SpdSolver {
 public:
  virtual ~SpdSolver() = default;
  // Factorises (or prepares) A (its lower triangle is read); `same_pattern` says A has the pattern of the
  // previous call. Throws std::runtime_error when A is not positive definite to the solver.
  virtual void factorize(const Eigen::SparseMatrix<double>& A, bool same_pattern) = 0;
  virtual void solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) = 0;
  virtual long iterations() const { return 0; }
};

// pcg_tolerance: relative residual of the conjugate-gradient solve (pcg and hypre).
std::unique_ptr<SpdSolver> make_spd_solver(SpdSolverKind kind, double pcg_tolerance);

}  // namespace tpd::numerics
