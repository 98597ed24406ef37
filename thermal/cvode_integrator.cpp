// CVODE wiring in SUNDIALS's order: context, vectors, CVodeCreate, CVodeInit, tolerances, user data,
// linear solver (+ linsys / Jacobian / J v), quadrature; then CVode to each interval's end with a stop
// time, and CVodeReInit when the operator or the state changed from outside.
#include "thermal/cvode_integrator.hpp"

#include <cvodes/cvodes_ls.h>
#include <sundials/sundials_math.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <cmath>
#include <stdexcept>

#include "numerics/spd_solver.hpp"
#include "thermal/shifted_laplacian.hpp"
#include "thermal/sundials_handles.hpp"

namespace tpd::thermal {
namespace {

using namespace sundials;

numerics::SpdSolverKind spd_kind_of(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::ldlt: return numerics::SpdSolverKind::ldlt;
    case LinearSolverKind::cholmod: return numerics::SpdSolverKind::cholmod;
    case LinearSolverKind::pcg: return numerics::SpdSolverKind::pcg;
    case LinearSolverKind::hypre: return numerics::SpdSolverKind::hypre;
    default: throw std::logic_error("CVODE: " + name_of(kind) + " is not one of our SPD solvers");
  }
}

class CvodeIntegrator : public ThermalIntegrator {
 public:
  explicit CvodeIntegrator(const IntegratorSpec& spec) : spec_(spec), context_(make_context()) {}

  // A fresh start or carrying on with CVODE's history: thermal/sundials_handles.hpp decides for both integrators.
  void changed(Change what) override {
    sundials::note_change(what, spec_.reinit_on_new_operator, needs_init_, graph_changed_);
  }

  std::string describe() const override {
    return "cvode/" + name_of(resolved_ == LinearSolverKind::automatic ? spec_.linear_solver : resolved_);
  }

  IntegratorStats stats() const override {
    IntegratorStats s = finished_;
    if (mem_) add_current(s);
    s.failed_carry_ons = failed_carry_ons_;
    return s;
  }

  void advance(const HeatOperator& op, double t0, double t1, Eigen::VectorXd& T,
               std::vector<double>& wall_energy) override {
    if (t1 <= t0) return;
    const auto n = static_cast<sunindextype>(op.size());
    if (mem_ && op_ != &op && !needs_init_ && !graph_changed_)
      throw std::logic_error("CVODE: advance() on another operator without changed() first");
    const bool fits = mem_ && N_VGetLength(y_.get()) == n && op.walls() == q_reported_.size() &&
                      (resolved_ != LinearSolverKind::klu ||
                       SUNSparseMatrix_NNZ(matrix_.get()) == static_cast<sunindextype>(op.laplacian().nonZeros()));
    const bool carry_on = graph_changed_ && !needs_init_ && fits && t0 == t_;
    graph_changed_ = false;
    if (carry_on) {
      // Same state, new graph: keep CVODE's history; the next Newton setup factors the new C + gamma L.
      op_ = &op;
    } else if (!mem_ || needs_init_ || t0 != t_ || !fits || op_ != &op) {
      initialise(op, t0, T);
    }
    try {
      integrate_to(t0, t1);
    } catch (const std::runtime_error&) {
      if (!carry_on) throw;
      // The history did not fit the new graph (a large change): start afresh from t0 and try again.
      error_.clear();
      cvode_message_.clear();
      ++failed_carry_ons_;
      initialise(op, t0, T);
      integrate_to(t0, t1);
    }
    t_ = t1;
    Eigen::Map<Eigen::VectorXd> y(N_VGetArrayPointer(y_.get()), n);
    T = y;
    double tq = t1;
    check(CVodeGetQuad(mem_.get(), &tq, q_.get()), "CVodeGetQuad", t1);
    const double* q = N_VGetArrayPointer(q_.get());
    for (std::size_t w = 0; w < op.walls(); ++w) wall_energy[w] += q[w] - q_reported_[w];
    q_reported_.assign(q, q + op.walls());
  }

 private:
  void integrate_to(double t0, double t1) {
    sundials::integrate_to(mem_.get(), y_.get(), t0, t1, "CVODE", error_, cvode_message_);
  }

  void add_current(IntegratorStats& s) const {
    long v = 0;
    void* m = mem_.get();
    add_step_counts(m, s);
    if (resolved_ == LinearSolverKind::spgmr) {
      CVodeGetNumLinIters(m, &v), s.linear_iterations += v;
      CVodeGetNumLinRhsEvals(m, &v), s.rhs_evaluations += v;
      s.linear_setups += 0;
    } else {
      CVodeGetNumLinSolvSetups(m, &v), s.linear_setups += v;
    }
    if (spd_) s.linear_iterations += spd_->iterations() - iterations_at_init_;
  }

  // CVodeReInit when only the operator's values or the state changed (same size, same solver, same
  // sparse pattern for KLU); a fresh CVODE memory otherwise. The SPD solvers keep their symbolic
  // analysis across both while the pattern is unchanged.
  void initialise(const HeatOperator& op, double t0, const Eigen::VectorXd& T) {
    const auto n = static_cast<sunindextype>(op.size());
    const LinearSolverKind kind = resolve_linear_solver(spec_.linear_solver, op.size());
    const bool reusable = mem_ && N_VGetLength(y_.get()) == n && kind == resolved_ && op.walls() == q_reported_.size() &&
                          (kind != LinearSolverKind::klu ||
                           SUNSparseMatrix_NNZ(matrix_.get()) == static_cast<sunindextype>(op.laplacian().nonZeros()));
    if (mem_) {
      add_current(finished_);
      ++finished_.restarts;
    }
    op_ = &op;
    if (reusable) {
      std::copy(T.data(), T.data() + n, N_VGetArrayPointer(y_.get()));
      N_VConst(0.0, q_.get());
      q_reported_.assign(op.walls(), 0.0);
      check(CVodeReInit(mem_.get(), t0, y_.get()), "CVodeReInit", t0);
      check(CVodeQuadReInit(mem_.get(), q_.get()), "CVodeQuadReInit", t0);
      if (spd_) iterations_at_init_ = spd_->iterations();
      t_ = t0;
      needs_init_ = false;
      return;
    }
    resolved_ = kind;
    SUNContext ctx = context_.get();
    mem_.reset();
    linear_solver_.reset();
    matrix_.reset();
    y_.reset(require(N_VNew_Serial(n, ctx), "state vector"));
    std::copy(T.data(), T.data() + n, N_VGetArrayPointer(y_.get()));
    const auto walls = static_cast<sunindextype>(std::max<std::size_t>(1, op.walls()));
    q_.reset(require(N_VNew_Serial(walls, ctx), "quadrature vector"));
    N_VConst(0.0, q_.get());
    q_reported_.assign(op.walls(), 0.0);
    mem_.reset(require(CVodeCreate(CV_BDF, ctx), "CVODE memory"));
    void* m = mem_.get();
    check(CVodeInit(m, &CvodeIntegrator::rhs, t0, y_.get()), "CVodeInit", t0);
    check(CVodeSStolerances(m, spec_.rtol, spec_.atol), "CVodeSStolerances", t0);
    check(CVodeSetUserData(m, this), "CVodeSetUserData", t0);
    check(CVodeSetMaxNumSteps(m, 1000000), "CVodeSetMaxNumSteps", t0);
    // CVODE's own messages go into the exception a failure throws (or are dropped when a carry-on is
    // redone from a fresh start), not to stderr.
    check(CVodeSetErrHandlerFn(m, &keep_cvode_message<CvodeIntegrator, &CvodeIntegrator::cvode_message_>, this), "CVodeSetErrHandlerFn", t0);
    switch (resolved_) {
      case LinearSolverKind::klu: {
        const auto nnz = static_cast<sunindextype>(op.laplacian().nonZeros());
        matrix_.reset(require(SUNSparseMatrix(n, n, nnz, CSR_MAT, ctx), "sparse matrix"));
        linear_solver_.reset(require(SUNLinSol_KLU(y_.get(), matrix_.get(), ctx), "KLU solver"));
        check(CVodeSetLinearSolver(m, linear_solver_.get(), matrix_.get()), "CVodeSetLinearSolver", t0);
        check(CVodeSetJacFn(m, &CvodeIntegrator::sparse_jacobian), "CVodeSetJacFn", t0);
        break;
      }
      case LinearSolverKind::spgmr: {
        linear_solver_.reset(
            require(SUNLinSol_SPGMR(y_.get(), SUN_PREC_NONE, spec_.krylov_dimension, ctx), "SPGMR solver"));
        check(CVodeSetLinearSolver(m, linear_solver_.get(), nullptr), "CVodeSetLinearSolver", t0);
        check(CVodeSetJacTimes(m, nullptr, &CvodeIntegrator::jacobian_times), "CVodeSetJacTimes", t0);
        break;
      }
      default: {
        if (!spd_ || spd_kind_ != resolved_) {
          spd_ = numerics::make_spd_solver(spd_kind_of(resolved_), spec_.pcg_tolerance);
          spd_kind_ = resolved_;
          shifted_ = ShiftedLaplacian();
        }
        iterations_at_init_ = spd_->iterations();
          matrix_.reset(require(SUNDenseMatrix(1, 1, ctx), "placeholder matrix"));
        linear_solver_.reset(make_direct_linear_solver<CvodeIntegrator, &CvodeIntegrator::solve_newton>(ctx, this));
        check(CVodeSetLinearSolver(m, linear_solver_.get(), matrix_.get()), "CVodeSetLinearSolver", t0);
        check(CVodeSetLinSysFn(m, &CvodeIntegrator::linear_system), "CVodeSetLinSysFn", t0);
        break;
      }
    }
    check(CVodeQuadInit(m, &CvodeIntegrator::quadrature, q_.get()), "CVodeQuadInit", t0);
    check(CVodeQuadSStolerances(m, spec_.rtol, spec_.atol * std::max(1.0, op.capacity().maxCoeff())),
          "CVodeQuadSStolerances", t0);
    check(CVodeSetQuadErrCon(m, SUNTRUE), "CVodeSetQuadErrCon", t0);
    t_ = t0;
    needs_init_ = false;
  }

  // ---- callbacks ----
  static int rhs(realtype, N_Vector y, N_Vector ydot, void* self) {
    auto* me = static_cast<CvodeIntegrator*>(self);
    me->op_->rhs(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  }
  static int quadrature(realtype, N_Vector y, N_Vector q, void* self) {
    auto* me = static_cast<CvodeIntegrator*>(self);
    if (me->op_->walls() == 0) {
      N_VConst(0.0, q);
      return 0;
    }
    me->op_->wall_heat(N_VGetArrayPointer(y), N_VGetArrayPointer(q));
    return 0;
  }
  static int jacobian_times(N_Vector v, N_Vector Jv, realtype, N_Vector, N_Vector, void* self, N_Vector) {
    static_cast<CvodeIntegrator*>(self)->op_->apply_jacobian(N_VGetArrayPointer(v), N_VGetArrayPointer(Jv));
    return 0;
  }
  // J = -C^-1 L in CSR: L is symmetric, so its column-major arrays read as row-major ones.
  static int sparse_jacobian(realtype, N_Vector, N_Vector, SUNMatrix J, void* self, N_Vector, N_Vector, N_Vector) {
    const HeatOperator& op = *static_cast<CvodeIntegrator*>(self)->op_;
    const Eigen::SparseMatrix<double>& L = op.laplacian();
    sunindextype* ptr = SUNSparseMatrix_IndexPointers(J);
    sunindextype* idx = SUNSparseMatrix_IndexValues(J);
    double* val = SUNSparseMatrix_Data(J);
    const Eigen::VectorXd& c = op.capacity();
    for (Eigen::Index r = 0; r <= L.outerSize(); ++r) ptr[r] = L.outerIndexPtr()[r];
    for (Eigen::Index r = 0; r < L.outerSize(); ++r)
      for (Eigen::Index k = L.outerIndexPtr()[r]; k < L.outerIndexPtr()[r + 1]; ++k) {
        idx[k] = L.innerIndexPtr()[k];
        val[k] = -L.valuePtr()[k] / c[r];
      }
    return 0;
  }
  // Factorises C + gamma L for CVODE's current gamma; J is exact and constant, so it is always current.
  static int linear_system(realtype t, N_Vector, N_Vector, SUNMatrix, booleantype, booleantype* jcur, realtype gamma,
                           void* self, N_Vector, N_Vector, N_Vector) {
    auto* me = static_cast<CvodeIntegrator*>(self);
    try {
      me->shifted_.assemble(*me->op_, gamma);
      me->spd_->factorize(me->shifted_.matrix(), me->shifted_.same_pattern_as_before());
    } catch (const std::exception& e) {
      me->error_ = std::string(e.what()) + " at t = " + std::to_string(t) + " s";
      return -1;
    }
    *jcur = SUNTRUE;
    return 0;
  }

  // Our SUNLinearSolver's solve (setup is done in linear_system): x = (C + gamma L)^-1 C b.
  int solve_newton(N_Vector x, N_Vector b) {
    const auto n = op_->capacity().size();
    Eigen::Map<const Eigen::VectorXd> rhs(N_VGetArrayPointer(b), n);
    scratch_r_ = op_->capacity().cwiseProduct(rhs);
    try {
      spd_->solve(scratch_r_, scratch_x_);
    } catch (const std::exception& e) {
      error_ = e.what();
      return SUNLS_PACKAGE_FAIL_UNREC;
    }
    std::copy(scratch_x_.data(), scratch_x_.data() + n, N_VGetArrayPointer(x));
    return SUNLS_SUCCESS;
  }

  IntegratorSpec spec_;
  Context context_;
  const HeatOperator* op_ = nullptr;
  LinearSolverKind resolved_ = LinearSolverKind::automatic;
  Vector y_, q_;
  Matrix matrix_;
  LinearSolver linear_solver_;
  CvodeMemory mem_;
  std::unique_ptr<numerics::SpdSolver> spd_;
  LinearSolverKind spd_kind_ = LinearSolverKind::automatic;
  ShiftedLaplacian shifted_;
  Eigen::VectorXd scratch_r_, scratch_x_;
  std::vector<double> q_reported_;
  IntegratorStats finished_;
  long iterations_at_init_ = 0;
  double t_ = 0.0;
  bool needs_init_ = true;
  bool graph_changed_ = false;  // told of new operator values or pattern, under the carry-on policy
  std::string error_;
  std::string cvode_message_;  // the last message of CVODE's error handler (sundials::keep_cvode_message)
  long failed_carry_ons_ = 0;
};

}  // namespace

std::unique_ptr<ThermalIntegrator> make_cvode_integrator(const IntegratorSpec& spec) {
  return std::make_unique<CvodeIntegrator>(spec);
}

}  // namespace tpd::thermal
