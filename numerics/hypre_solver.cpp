// hypre's PCG + BoomerAMG behind SpdSolver and HypreRowSolver (numerics/hypre_solver.hpp). The AMG
// settings are hypre's recommended ones for 3D diffusion-like problems: HMIS coarsening, extended+i
// interpolation truncated to 4 entries a row, one symmetric hybrid Gauss-Seidel sweep down and up (a
// symmetric preconditioner, as conjugate gradients need), strong threshold 0.5.
#include "numerics/hypre_solver.hpp"

#include <stdexcept>
#include <string>

#ifdef TPD_HAVE_MPI
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>

#include <cstdio>
#include <numeric>
#include <vector>

#include "numerics/mpi_session.hpp"
#endif

namespace tpd::numerics {

#ifdef TPD_HAVE_MPI
namespace {

// A failed hypre call throws on one rank; on several, the others would wait in the next collective, so
// it ends them all with the message.
void check(HYPRE_Int code, const char* what) {
  if (code != 0) {
    HYPRE_ClearAllErrors();
    const std::string message = std::string("hypre: ") + what + " failed (error " + std::to_string(code) + ")";
    if (world_size() > 1) {
      std::fprintf(stderr, "rank %d: %s\n", world_rank(), message.c_str());
      abort_other_ranks(1);
    }
    throw std::runtime_error(message);
  }
}

HYPRE_ParVector par(HYPRE_IJVector v) {
  void* object = nullptr;
  HYPRE_IJVectorGetObject(v, &object);
  return static_cast<HYPRE_ParVector>(object);
}

}  // namespace

// Eigen's column indices (int) go to hypre as they are: Debian's hypre has 32-bit HYPRE_BigInt.
static_assert(sizeof(HYPRE_BigInt) == sizeof(int) && sizeof(HYPRE_Int) == sizeof(int),
              "a hypre built with --enable-bigint or --enable-mixedint needs the column indices copied");

struct HypreRowSolver::Impl {
  MPI_Comm comm;
  double tolerance;  // [-] relative residual ||r|| / ||b||
  Eigen::SparseMatrix<double, Eigen::RowMajor> full;
  HYPRE_Int lo = 0, hi = 0;
  bool built = false;
  std::vector<HYPRE_BigInt> rows;  // lo .. hi-1
  std::vector<HYPRE_Int> row_sizes;
  std::vector<double> zeros;
  HYPRE_IJMatrix matrix = nullptr;
  HYPRE_ParCSRMatrix parcsr = nullptr;
  HYPRE_IJVector b = nullptr, x = nullptr;
  HYPRE_Solver amg = nullptr, pcg = nullptr;
  long iterations = 0;

  ~Impl() {
    release_solver();
    release_system();
  }

  HYPRE_Int local() const { return hi - lo; }

  void set_vector(HYPRE_IJVector v, const double* values) {
    check(HYPRE_IJVectorInitialize(v), "IJVectorInitialize");
    check(HYPRE_IJVectorSetValues(v, local(), rows.data(), values ? values : zeros.data()), "IJVectorSetValues");
    check(HYPRE_IJVectorAssemble(v), "IJVectorAssemble");
  }
  void build_system(HYPRE_Int first, HYPRE_Int last) {
    lo = first, hi = last;
    rows.resize(static_cast<std::size_t>(local()));
    std::iota(rows.begin(), rows.end(), lo);
    row_sizes.resize(static_cast<std::size_t>(local()));
    zeros.assign(static_cast<std::size_t>(local()), 0.0);
    fill_row_sizes();
    check(HYPRE_IJMatrixCreate(comm, lo, hi - 1, lo, hi - 1, &matrix), "IJMatrixCreate");
    check(HYPRE_IJMatrixSetObjectType(matrix, HYPRE_PARCSR), "IJMatrixSetObjectType");
    check(HYPRE_IJMatrixSetRowSizes(matrix, row_sizes.data()), "IJMatrixSetRowSizes");
    check(HYPRE_IJMatrixInitialize(matrix), "IJMatrixInitialize");
    for (HYPRE_IJVector* v : {&b, &x}) {
      check(HYPRE_IJVectorCreate(comm, lo, hi - 1, v), "IJVectorCreate");
      check(HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR), "IJVectorSetObjectType");
    }
    built = true;
  }
  void fill_row_sizes() {
    for (HYPRE_Int r = lo; r < hi; ++r) row_sizes[r - lo] = full.outerIndexPtr()[r + 1] - full.outerIndexPtr()[r];
  }
  void build_solver() {
    check(HYPRE_BoomerAMGCreate(&amg), "BoomerAMGCreate");
    HYPRE_BoomerAMGSetPrintLevel(amg, 0);
    HYPRE_BoomerAMGSetCoarsenType(amg, 10);  // HMIS
    HYPRE_BoomerAMGSetInterpType(amg, 6);    // extended+i
    HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
    HYPRE_BoomerAMGSetStrongThreshold(amg, 0.5);
    HYPRE_BoomerAMGSetRelaxType(amg, 6);  // symmetric hybrid Gauss-Seidel
    HYPRE_BoomerAMGSetNumSweeps(amg, 1);
    HYPRE_BoomerAMGSetMaxIter(amg, 1);  // one V-cycle per application
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    check(HYPRE_ParCSRPCGCreate(comm, &pcg), "ParCSRPCGCreate");
    HYPRE_PCGSetTol(pcg, tolerance);
    HYPRE_PCGSetMaxIter(pcg, 1000);
    HYPRE_PCGSetTwoNorm(pcg, 1);
    HYPRE_PCGSetPrintLevel(pcg, 0);
    check(HYPRE_ParCSRPCGSetPrecond(pcg, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, amg), "ParCSRPCGSetPrecond");
  }
  void release_solver() {
    if (pcg) HYPRE_ParCSRPCGDestroy(pcg);
    if (amg) HYPRE_BoomerAMGDestroy(amg);
    pcg = amg = nullptr;
  }
  void release_system() {
    if (matrix) HYPRE_IJMatrixDestroy(matrix);
    if (b) HYPRE_IJVectorDestroy(b);
    if (x) HYPRE_IJVectorDestroy(x);
    matrix = nullptr;
    b = x = nullptr;
    parcsr = nullptr;
    built = false;
  }

  void factorize(const Eigen::SparseMatrix<double>& A, bool same_pattern, HYPRE_Int first, HYPRE_Int last) {
    full = A.selfadjointView<Eigen::Lower>();
    if (!built || !same_pattern || first != lo || last != hi) {
      release_solver();
      release_system();
      build_system(first, last);
    } else {
      check(HYPRE_IJMatrixInitialize(matrix), "IJMatrixInitialize");
      fill_row_sizes();
    }
    const HYPRE_BigInt* cols = full.innerIndexPtr() + full.outerIndexPtr()[lo];
    const double* values = full.valuePtr() + full.outerIndexPtr()[lo];
    check(HYPRE_IJMatrixSetValues(matrix, local(), row_sizes.data(), rows.data(), cols, values), "IJMatrixSetValues");
    check(HYPRE_IJMatrixAssemble(matrix), "IJMatrixAssemble");
    void* object = nullptr;
    check(HYPRE_IJMatrixGetObject(matrix, &object), "IJMatrixGetObject");
    parcsr = static_cast<HYPRE_ParCSRMatrix>(object);
    release_solver();
    build_solver();
    set_vector(b, nullptr);
    set_vector(x, nullptr);
    check(HYPRE_ParCSRPCGSetup(pcg, parcsr, par(b), par(x)), "PCG / BoomerAMG setup");
  }

  void solve(const double* r, double* out) {
    if (!pcg) throw std::logic_error("hypre: solve() before factorize()");
    set_vector(b, r);
    set_vector(x, out);
    const HYPRE_Int code = HYPRE_ParCSRPCGSolve(pcg, parcsr, par(b), par(x));
    HYPRE_Int its = 0;
    double residual = 0.0;  // [-] ||r|| / ||b||
    double bb = 0.0;
    HYPRE_ParVectorInnerProd(par(b), par(b), &bb);  // collective, as the solve
    // For b = 0 hypre returns x = 0 at once and leaves the last solve's count in place.
    if (bb > 0.0) HYPRE_ParCSRPCGGetNumIterations(pcg, &its);
    HYPRE_ParCSRPCGGetFinalRelativeResidualNorm(pcg, &residual);
    iterations += its;
    if (code != 0) {
      HYPRE_ClearAllErrors();
      // Decided from global norms: every rank throws here alike.
      throw std::runtime_error("hypre PCG: failed (code " + std::to_string(code) + ") after " + std::to_string(its) +
                               " iterations, relative residual " + std::to_string(residual));
    }
    check(HYPRE_IJVectorGetValues(x, local(), rows.data(), out), "IJVectorGetValues");
  }
};

HypreRowSolver::HypreRowSolver(MPI_Comm comm, double tolerance) : impl_(std::make_unique<Impl>()) {
  ensure_mpi();
  impl_->comm = comm;
  impl_->tolerance = tolerance;
}
HypreRowSolver::~HypreRowSolver() = default;
void HypreRowSolver::factorize(const Eigen::SparseMatrix<double>& A, bool same_pattern, int lo, int hi) {
  impl_->factorize(A, same_pattern, lo, hi);
}
void HypreRowSolver::solve(const double* r, double* x) { impl_->solve(r, x); }
long HypreRowSolver::iterations() const { return impl_->iterations; }

namespace {

// The whole system on this rank alone.
class HypreSolver : public SpdSolver {
 public:
  explicit HypreSolver(double tolerance) : rows_(MPI_COMM_SELF, tolerance) {}
  void factorize(const Eigen::SparseMatrix<double>& A, bool same_pattern) override {
    rows_.factorize(A, same_pattern, 0, static_cast<int>(A.rows()));
  }
  void solve(const Eigen::VectorXd& r, Eigen::VectorXd& x) override {
    x = Eigen::VectorXd::Zero(r.size());  // from zero: the last solve's x (another right-hand side) took more iterations
    rows_.solve(r.data(), x.data());
  }
  long iterations() const override { return rows_.iterations(); }

 private:
  HypreRowSolver rows_;
};

}  // namespace

std::unique_ptr<SpdSolver> make_hypre_solver(double tolerance) { return std::make_unique<HypreSolver>(tolerance); }
#else
std::unique_ptr<SpdSolver> make_hypre_solver(double) {
  throw std::runtime_error("hypre: this tpd was built without MPI and hypre (configure with -DTPD_MPI=ON)");
}
#endif

}  // namespace tpd::numerics
