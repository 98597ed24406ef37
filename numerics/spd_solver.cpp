// The SPD solvers of Eigen and CHOLMOD; hypre's is in numerics/hypre_solver.cpp.
#include "numerics/spd_solver.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include "numerics/hypre_solver.hpp"
#include <stdexcept>
#include <string>

namespace tpd::numerics {
namespace {

class LdltSolver : public SpdSolver {
 public:
  void factorize(const Eigen::SparseMatrix<double>& A, bool same_pattern) override {
    if (!analysed_ || !same_pattern) {
      ldlt_.analyzePattern(A);
      analysed_ = true;
    }
    ldlt_.factorize(A);
    if (ldlt_.info() != Eigen::Success) throw std::runtime_error("SimplicialLDLT: factorisation failed (matrix not positive definite)");
  }
  void solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) override { x = ldlt_.solve(r); }

 private:
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
  bool analysed_ = false;
};

class CholmodSolver : public SpdSolver {
 public:
  void factorize(const Eigen::SparseMatrix<double>& A, bool same_pattern) override {
    if (!analysed_ || !same_pattern) {
      llt_.analyzePattern(A);
      analysed_ = true;
    }
    llt_.factorize(A);
    if (llt_.info() != Eigen::Success) throw std::runtime_error("CHOLMOD: factorisation failed (matrix not positive definite)");
  }
  void solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) override { x = llt_.solve(r); }

 private:
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt_;
  bool analysed_ = false;
};

class PcgSolver : public SpdSolver {
 public:
  explicit PcgSolver(double tolerance) { cg_.setTolerance(tolerance); }
  void factorize(const Eigen::SparseMatrix<double>& A, bool same_pattern) override {
    if (!analysed_ || !same_pattern) {
      cg_.analyzePattern(A);
      analysed_ = true;
    }
    cg_.factorize(A);  // builds the incomplete-Cholesky preconditioner
    if (cg_.info() != Eigen::Success) throw std::runtime_error("PCG: incomplete Cholesky failed");
  }
  void solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) override {
    x = cg_.solveWithGuess(r, x.size() == r.size() ? x : Eigen::VectorXd::Zero(r.size()));
    iterations_ += cg_.iterations();
    if (cg_.info() != Eigen::Success)
      throw std::runtime_error("PCG: no convergence in " + std::to_string(cg_.iterations()) + " iterations");
  }
  long iterations() const override { return iterations_; }

 private:
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>
      cg_;
  bool analysed_ = false;
  long iterations_ = 0;
};

}  // namespace

std::unique_ptr<SpdSolver> make_spd_solver(SpdSolverKind kind, double pcg_tolerance) {
  switch (kind) {
    case SpdSolverKind::ldlt: return std::make_unique<LdltSolver>();
    case SpdSolverKind::cholmod: return std::make_unique<CholmodSolver>();
    case SpdSolverKind::pcg: return std::make_unique<PcgSolver>(pcg_tolerance);
    case SpdSolverKind::hypre: return make_hypre_solver(pcg_tolerance);
  }
  throw std::logic_error("make_spd_solver: not an SPD solver kind");
}

}  // namespace tpd::numerics
