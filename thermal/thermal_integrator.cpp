// The integrator factory and the size rule for CVODE's linear solver, from `tpd bench thermal` on the
// settled 3D beds: SimplicialLDLT is fastest up to 1e4 grains (0.30-0.76 s against CHOLMOD's 1.2-2.3 s
// and PCG's 0.40-1.25 s at N = 1e4, rtol 1e-3..1e-8); at N = 1e5 PCG with incomplete Cholesky beats
// CHOLMOD (9.6-19.9 s against 19-49 s, rtol 1e-4..1e-8) with the same step counts.
#include "thermal/thermal_integrator.hpp"

#include "thermal/cvode_integrator.hpp"
#include "thermal/cvode_ranks_integrator.hpp"
#include "thermal/explicit_integrators.hpp"
#include "thermal/rosenbrock4_integrator.hpp"

namespace tpd::thermal {

LinearSolverKind resolve_linear_solver(LinearSolverKind kind, std::size_t nodes) {
  if (kind != LinearSolverKind::automatic) return kind;
  return nodes <= 20000 ? LinearSolverKind::ldlt : LinearSolverKind::pcg;
}

std::unique_ptr<ThermalIntegrator> make_integrator(const IntegratorSpec& spec) {
  switch (spec.kind) {
    case IntegratorKind::cvode: return spec.on_ranks ? make_cvode_ranks_integrator(spec) : make_cvode_integrator(spec);
    case IntegratorKind::dopri5: return make_dopri5(spec);
    case IntegratorKind::rosenbrock4: return make_rosenbrock4(spec);
    case IntegratorKind::explicit_euler: return make_explicit_euler(spec);
  }
  return nullptr;
}

std::string name_of(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::cvode: return "cvode";
    case IntegratorKind::dopri5: return "dopri5";
    case IntegratorKind::rosenbrock4: return "rosenbrock4";
    case IntegratorKind::explicit_euler: return "euler";
  }
  return "?";
}

std::string name_of(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::automatic: return "auto";
    case LinearSolverKind::ldlt: return "ldlt";
    case LinearSolverKind::cholmod: return "cholmod";
    case LinearSolverKind::pcg: return "pcg";
    case LinearSolverKind::hypre: return "hypre";
    case LinearSolverKind::klu: return "klu";
    case LinearSolverKind::spgmr: return "spgmr";
  }
  return "?";
}

}  // namespace tpd::thermal
