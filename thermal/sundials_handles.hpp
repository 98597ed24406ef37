// RAII owners for SUNDIALS handles (context, vectors, matrices, linear solvers, CVODE memory), and the
// one place return codes are checked: a failure throws with what failed and at what simulated time.
#pragma once
#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "thermal/heat_operator.hpp"

namespace tpd::thermal::sundials {

struct ContextDeleter {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

using Context = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using CvodeMemory = std::unique_ptr<void, CvodeDeleter>;

inline Context make_context() {
  SUNContext c = nullptr;
  if (SUNContext_Create(nullptr, &c) != 0 || !c) throw std::runtime_error("SUNDIALS: SUNContext_Create failed");
  return Context(c);
}

// Throws unless flag >= 0: "CVODE: <what> failed at t = <t> s: <flag name>".
inline void check(int flag, const char* what, double t) {
  if (flag >= 0) return;
  char* name = CVodeGetReturnFlagName(flag);
  const std::string text = name ? name : std::to_string(flag);
  free(name);
  throw std::runtime_error("CVODE: " + std::string(what) + " failed at t = " + std::to_string(t) + " s: " + text);
}

// CVODE's error handler for CVodeSetErrHandlerFn with the owner as user data: the message is kept in
// owner->*Message for the exception a failure throws (or dropped when a carry-on is redone), not printed.
template <class Owner, std::string Owner::*Message>
void keep_cvode_message(int, const char* module, const char* function, char* message, void* owner) {
  static_cast<Owner*>(owner)->*Message = std::string(module) + "." + function + ": " + message;
}

// Advances CVODE (state y) from t0 to the stop time t1. A failure throws "<who>: CVode failed at t = ... s:"
// with our callbacks' own error if they set one, else CVODE's kept message, else the flag's name. The
// strings are read after each CVode call, so the callbacks may write them meanwhile.
inline void integrate_to(void* mem, N_Vector y, double t0, double t1, const char* who, const std::string& own_error,
                         const std::string& cvode_message) {
  check(CVodeSetStopTime(mem, t1), "CVodeSetStopTime", t0);
  double t = t0;
  while (t < t1) {
    const int flag = CVode(mem, t1, y, &t, CV_NORMAL);
    if (flag < 0 && (!own_error.empty() || !cvode_message.empty()))
      throw std::runtime_error(std::string(who) + ": CVode failed at t = " + std::to_string(t) + " s: " +
                               (own_error.empty() ? cvode_message : own_error));
    check(flag, "CVode", t);
    if (flag == CV_TSTOP_RETURN) break;
  }
}

template <class T>
T* require(T* handle, const char* what) {
  if (!handle) throw std::runtime_error(std::string("SUNDIALS: could not create ") + what);
  return handle;
}

// Our own Newton solver as CVODE takes it (toolchain.md): a SUNLinearSolver of type DIRECT whose setup
// happens in the CVodeSetLinSysFn callback and whose solve is (owner->*Solve)(x, b), returning a SUNLS_ code.
template <class Owner, int (Owner::*Solve)(N_Vector x, N_Vector b)>
SUNLinearSolver make_direct_linear_solver(SUNContext ctx, Owner* owner) {
  SUNLinearSolver ls = require(SUNLinSolNewEmpty(ctx), "custom linear solver");
  ls->content = owner;
  ls->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
  ls->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
  ls->ops->setup = [](SUNLinearSolver, SUNMatrix) { return 0; };
  ls->ops->solve = [](SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype) {
    return (static_cast<Owner*>(s->content)->*Solve)(x, b);
  };
  ls->ops->free = [](SUNLinearSolver s) {
    SUNLinSolFreeEmpty(s);
    return 0;
  };
  return ls;
}

// Adds CVODE's step, RHS, error-test and nonlinear-failure counts since its memory was made to s.
template <class Stats>
void add_step_counts(void* cvode_memory, Stats& s) {
  long v = 0;
  CVodeGetNumSteps(cvode_memory, &v), s.steps += v;
  CVodeGetNumRhsEvals(cvode_memory, &v), s.rhs_evaluations += v;
  CVodeGetNumErrTestFails(cvode_memory, &v), s.error_test_failures += v;
  CVodeGetNumNonlinSolvConvFails(cvode_memory, &v), s.nonlinear_failures += v;
}

// The one rule both CVODE integrators follow when their operator or state changes: new operator values or
// a new pattern keep CVODE's history under the carry-on policy (coupling.cvode_after_rebuild: graph_changed
// marks it) unless the spec asks for a fresh start; a new state or new wall temperatures start afresh.
inline void note_change(Change what, bool reinit_on_new_operator, bool& needs_init, bool& graph_changed) {
  switch (what) {
    case Change::none: return;
    case Change::values:
    case Change::pattern:
      if (reinit_on_new_operator) needs_init = true;
      else graph_changed = true;
      return;
    case Change::wall_temperatures:
    case Change::state: needs_init = true; return;
  }
}

}  // namespace tpd::thermal::sundials
