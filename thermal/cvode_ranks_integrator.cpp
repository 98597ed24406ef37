// The ranks' CVODE (thermal/cvode_ranks_integrator.hpp): the row blocks, the halo plan built from L's
// pattern (rebuilt when the pattern changes), and CVODE's callbacks on the owned rows. CVODE's settings
// are the serial integrator's (thermal/cvode_integrator.cpp): BDF, Newton, SS tolerances, the wall heat as
// a quadrature inside the error test; any change to the operator or the state starts it afresh.
#include "thermal/cvode_ranks_integrator.hpp"

#include <algorithm>
#include <stdexcept>

#ifdef TPD_HAVE_MPI
#include <cvodes/cvodes_ls.h>
#include <mpi.h>
#include <nvector/nvector_parallel.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <vector>

#include "numerics/hypre_solver.hpp"
#include "numerics/mpi_session.hpp"
#include "thermal/shifted_laplacian.hpp"
#include "thermal/sundials_handles.hpp"
#endif

namespace tpd::thermal {

int block_first(std::size_t n, int r, int ranks) {
  return static_cast<int>(static_cast<long long>(n) * r / ranks);
}

std::vector<int> block_ghosts(const HeatOperator& op, int lo, int hi) {
  const Eigen::SparseMatrix<double>& L = op.laplacian();
  std::vector<int> ghosts;
  for (int i = lo; i < hi; ++i)
    for (int k = L.outerIndexPtr()[i]; k < L.outerIndexPtr()[i + 1]; ++k) {
      const int j = L.innerIndexPtr()[k];  // L is symmetric: column i's rows are row i's columns
      if (j < lo || j >= hi) ghosts.push_back(j);
    }
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  return ghosts;
}

#ifdef TPD_HAVE_MPI
namespace {

using namespace sundials;

// Which rows each rank owns and which temperatures it sends and receives at each RHS.
struct Halo {
  std::vector<int> first;                      // rank r owns first[r] <= i < first[r + 1]
  std::vector<int> send_count, send_offset;    // per rank: how many owned values it gets, where in send_index
  std::vector<int> send_index;                 // owned rows (local numbering) to send, grouped by rank
  std::vector<int> recv_count, recv_offset;
  std::vector<int> recv_index;                 // the ghosts' global rows, grouped by owner
  std::vector<double> send_buffer, recv_buffer;
  std::uint64_t pattern_id = 0;
  std::size_t nodes = 0;
};

Halo build_halo(const HeatOperator& op, int rank, int ranks) {
  Halo h;
  h.nodes = op.size();
  h.pattern_id = op.pattern_id();
  h.first.resize(static_cast<std::size_t>(ranks) + 1);
  for (int r = 0; r <= ranks; ++r) h.first[r] = block_first(op.size(), r, ranks);
  const int lo = h.first[rank], hi = h.first[rank + 1];
  const std::vector<int> ghosts = block_ghosts(op, lo, hi);
  h.recv_index = ghosts;  // sorted, so grouped by owner in rank order
  h.recv_count.assign(static_cast<std::size_t>(ranks), 0);
  for (int j : ghosts) {
    const int owner = static_cast<int>(std::upper_bound(h.first.begin(), h.first.end(), j) - h.first.begin()) - 1;
    ++h.recv_count[owner];
  }
  h.send_count.assign(static_cast<std::size_t>(ranks), 0);
  MPI_Alltoall(h.recv_count.data(), 1, MPI_INT, h.send_count.data(), 1, MPI_INT, MPI_COMM_WORLD);
  h.recv_offset.assign(static_cast<std::size_t>(ranks), 0);
  h.send_offset.assign(static_cast<std::size_t>(ranks), 0);
  for (int r = 1; r < ranks; ++r) {
    h.recv_offset[r] = h.recv_offset[r - 1] + h.recv_count[r - 1];
    h.send_offset[r] = h.send_offset[r - 1] + h.send_count[r - 1];
  }
  h.send_index.resize(static_cast<std::size_t>(h.send_offset[ranks - 1] + h.send_count[ranks - 1]));
  MPI_Alltoallv(h.recv_index.data(), h.recv_count.data(), h.recv_offset.data(), MPI_INT, h.send_index.data(),
                h.send_count.data(), h.send_offset.data(), MPI_INT, MPI_COMM_WORLD);
  for (int& i : h.send_index) i -= lo;
  h.send_buffer.resize(h.send_index.size());
  h.recv_buffer.resize(h.recv_index.size());
  return h;
}

class CvodeRanksIntegrator : public ThermalIntegrator {
 public:
  explicit CvodeRanksIntegrator(const IntegratorSpec& spec)
      : spec_(spec), context_(make_context()) {
    numerics::ensure_mpi();
    rank_ = numerics::world_rank();
    ranks_ = numerics::world_size();
  }

  // As the serial integrator decides (thermal/sundials_handles.hpp).
  void changed(Change what) override {
    sundials::note_change(what, spec_.reinit_on_new_operator, needs_init_, graph_changed_);
  }

  std::string describe() const override { return "cvode/hypre on " + std::to_string(ranks_) + " ranks"; }

  IntegratorStats stats() const override {
    IntegratorStats s = finished_;
    if (mem_) add_current(s);
    s.failed_carry_ons = failed_carry_ons_;
    return s;
  }

  void advance(const HeatOperator& op, double t0, double t1, Eigen::VectorXd& T,
               std::vector<double>& wall_energy) override {
    if (t1 <= t0) return;
    // The same decision on every rank (initialise is collective): from what the caller told, the time and
    // the operator's pattern, never from addresses.
    const bool fits = mem_ && halo_.nodes == op.size() && op.walls() == q_reported_.size();
    const bool carry_on = graph_changed_ && !needs_init_ && fits && t0 == t_;
    graph_changed_ = false;
    op_ = &op;
    if (carry_on) {
      // Same state, new graph: CVODE keeps its history; a new pattern needs a new halo (same row blocks),
      // and the next Newton setup gives hypre the new C + gamma L.
      if (halo_.pattern_id != op.pattern_id()) halo_ = build_halo(op, rank_, ranks_);
    } else if (!mem_ || needs_init_ || t0 != t_ || halo_.nodes != op.size() || halo_.pattern_id != op.pattern_id()) {
      initialise(op, t0, T);
    }
    try {
      integrate_to(t0, t1);
    } catch (const std::runtime_error&) {
      if (!carry_on) throw;
      // The history did not fit the new graph: start afresh from t0 and try again (every rank alike: CVODE's
      // tests are global reductions, so all ranks fail together).
      initialise(op, t0, T);
      ++failed_carry_ons_;
      integrate_to(t0, t1);
    }
    t_ = t1;
    // The whole field back on every rank.
    std::vector<int> counts(static_cast<std::size_t>(ranks_)), offsets(static_cast<std::size_t>(ranks_));
    for (int r = 0; r < ranks_; ++r) counts[r] = halo_.first[r + 1] - halo_.first[r], offsets[r] = halo_.first[r];
    T.resize(static_cast<Eigen::Index>(op.size()));
    MPI_Allgatherv(N_VGetArrayPointer(y_.get()), counts[rank_], MPI_DOUBLE, T.data(), counts.data(), offsets.data(),
                   MPI_DOUBLE, MPI_COMM_WORLD);
    double tq = t1;
    check(CVodeGetQuad(mem_.get(), &tq, q_.get()), "CVodeGetQuad", t1);
    const double* q = N_VGetArrayPointer(q_.get());
    for (std::size_t w = 0; w < op.walls(); ++w) wall_energy[w] += q[w] - q_reported_[w];
    q_reported_.assign(q, q + op.walls());
  }

 private:
  void integrate_to(double t0, double t1) {
    error_.clear();
    cvode_message_.clear();
    sundials::integrate_to(mem_.get(), y_.get(), t0, t1, "CVODE on ranks", error_, cvode_message_);
  }

  void add_current(IntegratorStats& s) const {
    long v = 0;
    void* m = mem_.get();
    add_step_counts(m, s);
    CVodeGetNumLinSolvSetups(m, &v), s.linear_setups += v;
    if (solver_) s.linear_iterations += solver_->iterations() - iterations_at_init_;
  }

  void initialise(const HeatOperator& op, double t0, const Eigen::VectorXd& T) {
    if (mem_) {
      add_current(finished_);
      ++finished_.restarts;
    }
    op_ = &op;
    error_.clear();
    if (halo_.nodes != op.size() || halo_.pattern_id != op.pattern_id()) {
      halo_ = build_halo(op, rank_, ranks_);
      same_blocks_ = false;
    }
    const int lo = halo_.first[rank_], hi = halo_.first[rank_ + 1];
    ghosted_.resize(op.size());
    SUNContext ctx = context_.get();
    mem_.reset();
    linear_solver_.reset();
    matrix_.reset();
    y_.reset(require(N_VNew_Parallel(MPI_COMM_WORLD, hi - lo, static_cast<sunindextype>(op.size()), ctx), "state vector"));
    std::copy(T.data() + lo, T.data() + hi, N_VGetArrayPointer(y_.get()));
    const auto walls = static_cast<sunindextype>(std::max<std::size_t>(1, op.walls()));
    q_.reset(require(N_VNew_Serial(walls, ctx), "quadrature vector"));
    N_VConst(0.0, q_.get());
    q_reported_.assign(op.walls(), 0.0);
    quad_share_.assign(static_cast<std::size_t>(walls), 0.0);
    if (!solver_) solver_ = std::make_unique<numerics::HypreRowSolver>(MPI_COMM_WORLD, spec_.pcg_tolerance);
    iterations_at_init_ = solver_->iterations();
    mem_.reset(require(CVodeCreate(CV_BDF, ctx), "CVODE memory"));
    void* m = mem_.get();
    check(CVodeInit(m, &CvodeRanksIntegrator::rhs, t0, y_.get()), "CVodeInit", t0);
    check(CVodeSStolerances(m, spec_.rtol, spec_.atol), "CVodeSStolerances", t0);
    check(CVodeSetUserData(m, this), "CVodeSetUserData", t0);
    check(CVodeSetMaxNumSteps(m, 1000000), "CVodeSetMaxNumSteps", t0);
    // CVODE's own messages go into the exception a failure throws (or are dropped when a carry-on is
    // redone from a fresh start), not to every rank's stderr.
    check(CVodeSetErrHandlerFn(m, &keep_cvode_message<CvodeRanksIntegrator, &CvodeRanksIntegrator::cvode_message_>, this), "CVodeSetErrHandlerFn", t0);
    matrix_.reset(require(SUNDenseMatrix(1, 1, ctx), "placeholder matrix"));
    linear_solver_.reset(make_direct_linear_solver<CvodeRanksIntegrator, &CvodeRanksIntegrator::solve_newton>(ctx, this));
    check(CVodeSetLinearSolver(m, linear_solver_.get(), matrix_.get()), "CVodeSetLinearSolver", t0);
    check(CVodeSetLinSysFn(m, &CvodeRanksIntegrator::linear_system), "CVodeSetLinSysFn", t0);
    check(CVodeQuadInit(m, &CvodeRanksIntegrator::quadrature, q_.get()), "CVodeQuadInit", t0);
    check(CVodeQuadSStolerances(m, spec_.rtol, spec_.atol * std::max(1.0, op.capacity().maxCoeff())),
          "CVodeQuadSStolerances", t0);
    check(CVodeSetQuadErrCon(m, SUNTRUE), "CVodeSetQuadErrCon", t0);
    t_ = t0;
    needs_init_ = false;
  }

  // The owned temperatures and the ghosts' into ghosted_ (global numbering).
  void exchange(const double* owned) {
    Halo& h = halo_;
    const int lo = h.first[rank_], hi = h.first[rank_ + 1];
    std::copy(owned, owned + (hi - lo), ghosted_.data() + lo);
    for (std::size_t k = 0; k < h.send_index.size(); ++k) h.send_buffer[k] = owned[h.send_index[k]];
    MPI_Alltoallv(h.send_buffer.data(), h.send_count.data(), h.send_offset.data(), MPI_DOUBLE, h.recv_buffer.data(),
                  h.recv_count.data(), h.recv_offset.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    for (std::size_t k = 0; k < h.recv_index.size(); ++k) ghosted_[h.recv_index[k]] = h.recv_buffer[k];
  }

  static int rhs(realtype, N_Vector y, N_Vector ydot, void* self) {
    auto* me = static_cast<CvodeRanksIntegrator*>(self);
    me->exchange(N_VGetArrayPointer(y));
    const auto lo = static_cast<std::size_t>(me->halo_.first[me->rank_]);
    const auto hi = static_cast<std::size_t>(me->halo_.first[me->rank_ + 1]);
    me->op_->rhs_rows(me->ghosted_.data(), lo, hi, N_VGetArrayPointer(ydot));
    return 0;
  }
  // Q_w summed over the ranks: each adds the links of its own grains.
  static int quadrature(realtype, N_Vector y, N_Vector q, void* self) {
    auto* me = static_cast<CvodeRanksIntegrator*>(self);
    const HeatOperator& op = *me->op_;
    if (op.walls() == 0) {
      N_VConst(0.0, q);
      return 0;
    }
    op.wall_heat_rows(N_VGetArrayPointer(y), static_cast<std::size_t>(me->halo_.first[me->rank_]),
                      static_cast<std::size_t>(me->halo_.first[me->rank_ + 1]), me->quad_share_.data());
    MPI_Allreduce(me->quad_share_.data(), N_VGetArrayPointer(q), static_cast<int>(op.walls()), MPI_DOUBLE, MPI_SUM,
                  MPI_COMM_WORLD);
    return 0;
  }
  static int linear_system(realtype t, N_Vector, N_Vector, SUNMatrix, booleantype, booleantype* jcur, realtype gamma,
                           void* self, N_Vector, N_Vector, N_Vector) {
    auto* me = static_cast<CvodeRanksIntegrator*>(self);
    try {
      me->shifted_.assemble(*me->op_, gamma);
      me->solver_->factorize(me->shifted_.matrix(), me->same_blocks_ && me->shifted_.same_pattern_as_before(),
                             me->halo_.first[me->rank_], me->halo_.first[me->rank_ + 1]);
      me->same_blocks_ = true;
    } catch (const std::exception& e) {
      me->error_ = std::string(e.what()) + " at t = " + std::to_string(t) + " s";
      return -1;
    }
    *jcur = SUNTRUE;
    return 0;
  }
  // Our SUNLinearSolver's solve on the owned rows (setup is done in linear_system): x = (C + gamma L)^-1 C b.
  int solve_newton(N_Vector x, N_Vector b) {
    const int lo = halo_.first[rank_], hi = halo_.first[rank_ + 1];
    const double* rhs = N_VGetArrayPointer(b);
    scratch_r_.resize(static_cast<std::size_t>(hi - lo));
    scratch_x_.assign(static_cast<std::size_t>(hi - lo), 0.0);
    for (int i = lo; i < hi; ++i) scratch_r_[i - lo] = op_->capacity()[i] * rhs[i - lo];
    try {
      solver_->solve(scratch_r_.data(), scratch_x_.data());
    } catch (const std::exception& e) {
      error_ = e.what();
      return SUNLS_PACKAGE_FAIL_UNREC;
    }
    std::copy(scratch_x_.begin(), scratch_x_.end(), N_VGetArrayPointer(x));
    return SUNLS_SUCCESS;
  }

  IntegratorSpec spec_;
  Context context_;
  int rank_ = 0, ranks_ = 1;
  const HeatOperator* op_ = nullptr;
  Halo halo_;
  std::vector<double> ghosted_;     // [K] the owned and ghost temperatures, at their global rows
  std::vector<double> quad_share_;  // [W] this rank's share of each wall's heat
  std::vector<double> scratch_r_, scratch_x_;
  ShiftedLaplacian shifted_;
  std::unique_ptr<numerics::HypreRowSolver> solver_;
  bool same_blocks_ = false;  // the solver's row blocks are the halo's
  long iterations_at_init_ = 0;
  Vector y_, q_;
  Matrix matrix_;
  LinearSolver linear_solver_;
  CvodeMemory mem_;
  std::vector<double> q_reported_;
  IntegratorStats finished_;
  std::string error_;
  double t_ = 0.0;
  bool needs_init_ = true;
  bool graph_changed_ = false;  // told of new operator values or pattern, under the carry-on policy
  long failed_carry_ons_ = 0;
  std::string cvode_message_;  // the last message of CVODE's error handler (sundials::keep_cvode_message)
};

}  // namespace

std::unique_ptr<ThermalIntegrator> make_cvode_ranks_integrator(const IntegratorSpec& spec) {
  if (spec.kind != IntegratorKind::cvode ||
      (spec.linear_solver != LinearSolverKind::hypre && spec.linear_solver != LinearSolverKind::automatic))
    throw std::invalid_argument("CVODE on ranks: only cvode with the hypre linear solver runs on several ranks");
  return std::make_unique<CvodeRanksIntegrator>(spec);
}
#else
std::unique_ptr<ThermalIntegrator> make_cvode_ranks_integrator(const IntegratorSpec&) {
  throw std::runtime_error("CVODE on ranks: this tpd was built without MPI and hypre (configure with -DTPD_MPI=ON)");
}
#endif

}  // namespace tpd::thermal
