// One interface for every way of advancing the network heat equation over an interval with the
// operator fixed: CVODE (BDF + Newton with a choice of linear solver), Boost.Odeint's dopri5 and
// rosenbrock4, and explicit Euler (the paper's and every peer's method). Each also integrates the
// heat through every wall, W_w = int Q_w dt, so the energy balance sum C dT = sum W_w can be checked.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "thermal/heat_operator.hpp"

namespace tpd::thermal {

enum class IntegratorKind { cvode, dopri5, rosenbrock4, explicit_euler };
// The linear solver inside CVODE's Newton iteration. automatic: ldlt up to 20000 nodes, pcg beyond.
enum class LinearSolverKind { automatic, ldlt, cholmod, pcg, hypre, klu, spgmr };

struct IntegratorSpec {
  IntegratorKind kind = IntegratorKind::cvode;
  LinearSolverKind linear_solver = LinearSolverKind::automatic;
  double rtol = 1e-6;            // [-]
  double atol = 1e-6;            // [K]
  double euler_fraction = 0.5;   // [-] explicit Euler step as a fraction of min_i C_i / L_ii
  int krylov_dimension = 30;     // SPGMR's maxl (the default 5 fails on these graphs; toolchain.md)
  double pcg_tolerance = 1e-10;  // [-] relative residual of the inner conjugate-gradient solve
  // CVODE when told the operator changed (the contact graph was rebuilt) with the state unchanged:
  // true: re-initialise (order 1, a fresh step-size search); false: carry on with its history.
  bool reinit_on_new_operator = true;
  // cvode only: the heat solve shared between the ranks of MPI_COMM_WORLD (thermal/cvode_ranks_integrator.hpp,
  // hypre for the Newton systems); every rank must then make the same calls. The other integrators ignore it.
  bool on_ranks = false;
};

struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long linear_setups = 0;        // factorisations of C + gamma L (or Jacobian evaluations)
  long linear_iterations = 0;    // inner iterations of iterative linear solvers
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  long restarts = 0;             // (re)initialisations after the operator or state changed
  long failed_carry_ons = 0;     // CVODE: steps on a new graph with the old history that failed and were redone afresh
};

// Packed into one checkpoint entry (io/checkpoint_archive.hpp); files older than the entry have none.
template <class Archive, class Self>  // Self: IntegratorStats, const or not
void checkpoint_fields(Archive& a, const char* key, Self& st) {
  a.integer_pack(key, 0, st.steps, st.rhs_evaluations, st.linear_setups, st.linear_iterations, st.error_test_failures,
                 st.nonlinear_failures, st.restarts, st.failed_carry_ons);
}

// Sums two runs' statistics (a run resumed from a checkpoint counts what it did before, too).
inline IntegratorStats operator+(IntegratorStats a, const IntegratorStats& b) {
  a.steps += b.steps;
  a.rhs_evaluations += b.rhs_evaluations;
  a.linear_setups += b.linear_setups;
  a.linear_iterations += b.linear_iterations;
  a.error_test_failures += b.error_test_failures;
  a.nonlinear_failures += b.nonlinear_failures;
  a.restarts += b.restarts;
  a.failed_carry_ons += b.failed_carry_ons;
  return a;
}

class ThermalIntegrator {
 public:
  virtual ~ThermalIntegrator() = default;
  // Advances T [K] from t0 to t1 [s] on the operator op; adds the heat through each wall to wall_energy [J].
  virtual void advance(const HeatOperator& op, double t0, double t1, Eigen::VectorXd& T,
                       std::vector<double>& wall_energy) = 0;
  // Told what changed since the last advance: the operator's values or pattern (the contact graph moved),
  // a wall temperature, or the state itself. Whether that means a fresh start or carrying on with the
  // history is the integrator's policy (CVODE: IntegratorSpec::reinit_on_new_operator); the one-step
  // methods keep nothing, and count a restart for a new state or wall temperature. advance() must be
  // given the operator of the last advance unless changed(Change::pattern) came first.
  virtual void changed(Change what) = 0;
  virtual IntegratorStats stats() const = 0;
  virtual std::string describe() const = 0;
};

LinearSolverKind resolve_linear_solver(LinearSolverKind kind, std::size_t nodes);
std::unique_ptr<ThermalIntegrator> make_integrator(const IntegratorSpec& spec);
std::string name_of(IntegratorKind kind);
std::string name_of(LinearSolverKind kind);

}  // namespace tpd::thermal
