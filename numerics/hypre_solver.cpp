// hypre's PCG + BoomerAMG behind SpdSolver (numerics/hypre_solver.hpp). The AMG settings are hypre's
// recommended ones for 3D diffusion-like problems: HMIS coarsening, extended+i interpolation truncated to
// 4 entries a row, one symmetric hybrid Gauss-Seidel sweep down and up (a symmetric preconditioner, as
// conjugate gradients need), strong threshold 0.5.
#include "numerics/hypre_solver.hpp"

#include <stdexcept>
#include <string>

#ifdef TPD_HAVE_MPI
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <numeric>
#include <vector>

#include "numerics/mpi_session.hpp"
#endif

namespace tpd::numerics {

#ifdef TPD_HAVE_MPI
namespace {

void check(HYPRE_Int code, const char* what) {
  if (code != 0) {
    HYPRE_ClearAllErrors();
    throw std::runtime_error(std::string("hypre: ") + what + " failed (error " + std::to_string(code) + ")");
  }
}

class HypreSolver : public SpdSolver {
 public:
  explicit HypreSolver(double tolerance) : tolerance_(tolerance) { ensure_mpi(); }
  ~HypreSolver() override {
    release_solver();
    release_system();
  }
  HypreSolver(const HypreSolver&) = delete;
  HypreSolver& operator=(const HypreSolver&) = delete;

  void factorize(const Eigen::SparseMatrix<double>& A, bool same_pattern) override {
    full_ = A.selfadjointView<Eigen::Lower>();
    const auto n = static_cast<HYPRE_Int>(full_.rows());
    if (!matrix_ || !same_pattern || n != n_) {
      release_solver();
      release_system();
      build_system(n);
    } else {
      check(HYPRE_IJMatrixInitialize(matrix_), "IJMatrixInitialize");
    }
    for (HYPRE_Int r = 0; r < n; ++r) row_sizes_[r] = full_.outerIndexPtr()[r + 1] - full_.outerIndexPtr()[r];
    check(HYPRE_IJMatrixSetValues(matrix_, n, row_sizes_.data(), rows_.data(), full_.innerIndexPtr(), full_.valuePtr()),
          "IJMatrixSetValues");
    check(HYPRE_IJMatrixAssemble(matrix_), "IJMatrixAssemble");
    void* object = nullptr;
    check(HYPRE_IJMatrixGetObject(matrix_, &object), "IJMatrixGetObject");
    parcsr_ = static_cast<HYPRE_ParCSRMatrix>(object);
    release_solver();
    build_solver();
    set_vector(b_, nullptr);
    set_vector(x_, nullptr);
    check(HYPRE_ParCSRPCGSetup(pcg_, parcsr_, par(b_), par(x_)), "PCG / BoomerAMG setup");
  }

  void solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) override {
    if (!pcg_) throw std::logic_error("hypre: solve() before factorize()");
    if (r.size() != n_) throw std::logic_error("hypre: right-hand side of another size");
    if (x.size() != n_) x = Eigen::VectorXd::Zero(n_);
    set_vector(b_, r.data());
    set_vector(x_, x.data());
    const HYPRE_Int code = HYPRE_ParCSRPCGSolve(pcg_, parcsr_, par(b_), par(x_));
    HYPRE_Int its = 0;
    double residual = 0.0;  // [-] ||r|| / ||b||
    HYPRE_ParCSRPCGGetNumIterations(pcg_, &its);
    HYPRE_ParCSRPCGGetFinalRelativeResidualNorm(pcg_, &residual);
    iterations_ += its;
    if (code != 0) {
      HYPRE_ClearAllErrors();
      throw std::runtime_error("hypre PCG: no convergence in " + std::to_string(its) + " iterations (relative residual " +
                               std::to_string(residual) + ")");
    }
    check(HYPRE_IJVectorGetValues(x_, n_, rows_.data(), x.data()), "IJVectorGetValues");
  }

  long iterations() const override { return iterations_; }

 private:
  static HYPRE_ParVector par(HYPRE_IJVector v) {
    void* object = nullptr;
    HYPRE_IJVectorGetObject(v, &object);
    return static_cast<HYPRE_ParVector>(object);
  }
  void set_vector(HYPRE_IJVector v, const double* values) {
    check(HYPRE_IJVectorInitialize(v), "IJVectorInitialize");
    if (values) check(HYPRE_IJVectorSetValues(v, n_, rows_.data(), values), "IJVectorSetValues");
    else check(HYPRE_IJVectorSetValues(v, n_, rows_.data(), zeros_.data()), "IJVectorSetValues");
    check(HYPRE_IJVectorAssemble(v), "IJVectorAssemble");
  }
  void build_system(HYPRE_Int n) {
    n_ = n;
    rows_.resize(static_cast<std::size_t>(n));
    std::iota(rows_.begin(), rows_.end(), 0);
    row_sizes_.resize(static_cast<std::size_t>(n));
    zeros_.assign(static_cast<std::size_t>(n), 0.0);
    for (HYPRE_Int r = 0; r < n; ++r) row_sizes_[r] = full_.outerIndexPtr()[r + 1] - full_.outerIndexPtr()[r];
    check(HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &matrix_), "IJMatrixCreate");
    check(HYPRE_IJMatrixSetObjectType(matrix_, HYPRE_PARCSR), "IJMatrixSetObjectType");
    check(HYPRE_IJMatrixSetRowSizes(matrix_, row_sizes_.data()), "IJMatrixSetRowSizes");
    check(HYPRE_IJMatrixInitialize(matrix_), "IJMatrixInitialize");
    for (HYPRE_IJVector* v : {&b_, &x_}) {
      check(HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, v), "IJVectorCreate");
      check(HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR), "IJVectorSetObjectType");
    }
  }
  void build_solver() {
    check(HYPRE_BoomerAMGCreate(&amg_), "BoomerAMGCreate");
    HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
    HYPRE_BoomerAMGSetCoarsenType(amg_, 10);  // HMIS
    HYPRE_BoomerAMGSetInterpType(amg_, 6);    // extended+i
    HYPRE_BoomerAMGSetPMaxElmts(amg_, 4);
    HYPRE_BoomerAMGSetStrongThreshold(amg_, 0.5);
    HYPRE_BoomerAMGSetRelaxType(amg_, 6);  // symmetric hybrid Gauss-Seidel
    HYPRE_BoomerAMGSetNumSweeps(amg_, 1);
    HYPRE_BoomerAMGSetMaxIter(amg_, 1);  // one V-cycle per application
    HYPRE_BoomerAMGSetTol(amg_, 0.0);
    check(HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &pcg_), "ParCSRPCGCreate");
    HYPRE_PCGSetTol(pcg_, tolerance_);
    HYPRE_PCGSetMaxIter(pcg_, 1000);
    HYPRE_PCGSetTwoNorm(pcg_, 1);
    HYPRE_PCGSetPrintLevel(pcg_, 0);
    check(HYPRE_ParCSRPCGSetPrecond(pcg_, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, amg_), "ParCSRPCGSetPrecond");
  }
  void release_solver() {
    if (pcg_) HYPRE_ParCSRPCGDestroy(pcg_);
    if (amg_) HYPRE_BoomerAMGDestroy(amg_);
    pcg_ = nullptr;
    amg_ = nullptr;
  }
  void release_system() {
    if (matrix_) HYPRE_IJMatrixDestroy(matrix_);
    if (b_) HYPRE_IJVectorDestroy(b_);
    if (x_) HYPRE_IJVectorDestroy(x_);
    matrix_ = nullptr;
    b_ = x_ = nullptr;
    parcsr_ = nullptr;
    n_ = 0;
  }

  double tolerance_;  // [-] relative residual ||r|| / ||b||
  Eigen::SparseMatrix<double, Eigen::RowMajor> full_;
  HYPRE_Int n_ = 0;
  std::vector<HYPRE_BigInt> rows_;
  std::vector<HYPRE_Int> row_sizes_;
  std::vector<double> zeros_;
  HYPRE_IJMatrix matrix_ = nullptr;
  HYPRE_ParCSRMatrix parcsr_ = nullptr;
  HYPRE_IJVector b_ = nullptr, x_ = nullptr;
  HYPRE_Solver amg_ = nullptr, pcg_ = nullptr;
  long iterations_ = 0;
};

}  // namespace

std::unique_ptr<SpdSolver> make_hypre_solver(double tolerance) { return std::make_unique<HypreSolver>(tolerance); }
#else
std::unique_ptr<SpdSolver> make_hypre_solver(double) {
  throw std::runtime_error("hypre: this tpd was built without MPI and hypre (configure with -DTPD_MPI=ON)");
}
#endif

}  // namespace tpd::numerics
