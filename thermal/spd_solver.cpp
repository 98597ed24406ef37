// The three SPD solvers, and the in-place assembly of C + gamma L.
#include "thermal/spd_solver.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <stdexcept>

namespace tpd::thermal {
namespace {

class LdltSolver : public SpdSolver {
 public:
  void factorize(const Eigen::SparseMatrix<double>& A, bool same_pattern) override {
    if (!analysed_ || !same_pattern) {
      ldlt_.analyzePattern(A);
      analysed_ = true;
    }
    ldlt_.factorize(A);
    if (ldlt_.info() != Eigen::Success) throw std::runtime_error("SimplicialLDLT: factorisation of C + gamma L failed");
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
    if (llt_.info() != Eigen::Success) throw std::runtime_error("CHOLMOD: factorisation of C + gamma L failed");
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
    if (cg_.info() != Eigen::Success) throw std::runtime_error("PCG: incomplete Cholesky of C + gamma L failed");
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

std::unique_ptr<SpdSolver> make_spd_solver(LinearSolverKind kind, double pcg_tolerance) {
  switch (kind) {
    case LinearSolverKind::ldlt: return std::make_unique<LdltSolver>();
    case LinearSolverKind::cholmod: return std::make_unique<CholmodSolver>();
    case LinearSolverKind::pcg: return std::make_unique<PcgSolver>(pcg_tolerance);
    default: throw std::logic_error("make_spd_solver: not an SPD solver kind");
  }
}

void ShiftedLaplacian::assemble(const HeatOperator& op, double gamma) {
  const Eigen::SparseMatrix<double>& L = op.laplacian();
  const bool equal_pattern = static_cast<Eigen::Index>(outer_.size()) == L.outerSize() + 1 &&
                             static_cast<Eigen::Index>(inner_.size()) == L.nonZeros() &&
                             std::equal(outer_.begin(), outer_.end(), L.outerIndexPtr()) &&
                             std::equal(inner_.begin(), inner_.end(), L.innerIndexPtr());
  same_pattern_ = equal_pattern;
  if (!equal_pattern || source_ != &L) {
    a_ = L;
    outer_.assign(L.outerIndexPtr(), L.outerIndexPtr() + L.outerSize() + 1);
    inner_.assign(L.innerIndexPtr(), L.innerIndexPtr() + L.nonZeros());
    diagonal_.assign(static_cast<std::size_t>(L.outerSize()), -1);
    for (Eigen::Index c = 0; c < L.outerSize(); ++c)
      for (Eigen::Index k = L.outerIndexPtr()[c]; k < L.outerIndexPtr()[c + 1]; ++k)
        if (L.innerIndexPtr()[k] == c) diagonal_[static_cast<std::size_t>(c)] = k;
    source_ = &L;
  }
  const double* l = L.valuePtr();
  double* a = a_.valuePtr();
  for (Eigen::Index k = 0; k < L.nonZeros(); ++k) a[k] = gamma * l[k];
  const Eigen::VectorXd& c = op.capacity();
  for (std::size_t i = 0; i < diagonal_.size(); ++i) a[diagonal_[i]] += c[static_cast<Eigen::Index>(i)];
}

}  // namespace tpd::thermal
