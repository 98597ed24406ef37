// Solvers for the SPD systems (C + gamma L) x = r of an implicit step: Eigen's SimplicialLDLT
// (symbolic analysis kept while the pattern does not change), CHOLMOD's supernodal Cholesky, and
// conjugate gradients with an incomplete-Cholesky preconditioner.
#pragma once
#include <Eigen/Sparse>
#include <memory>

#include "thermal/thermal_integrator.hpp"

namespace tpd::thermal {

class SpdSolver {
 public:
  virtual ~SpdSolver() = default;
  // Factorises (or prepares) A; `same_pattern` says A has the pattern of the previous call.
  virtual void factorize(const Eigen::SparseMatrix<double>& A, bool same_pattern) = 0;
  virtual void solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) = 0;
  virtual long iterations() const { return 0; }
};

// kind: ldlt, cholmod or pcg.
std::unique_ptr<SpdSolver> make_spd_solver(LinearSolverKind kind, double pcg_tolerance);

// A = C + gamma L with L's pattern, assembled in place so the pattern (and any symbolic analysis) is kept.
class ShiftedLaplacian {
 public:
  void assemble(const HeatOperator& op, double gamma);
  const Eigen::SparseMatrix<double>& matrix() const { return a_; }
  bool same_pattern_as_before() const { return same_pattern_; }

 private:
  Eigen::SparseMatrix<double> a_;
  std::vector<Eigen::Index> diagonal_;
  const Eigen::SparseMatrix<double>* source_ = nullptr;
  std::vector<int> outer_, inner_;
  bool same_pattern_ = false;
};

}  // namespace tpd::thermal
