// The work-precision study. Problem: the bed at 300 K, its bottom wall stepped to 400 K, the other
// walls insulated, integrated over 50 median time constants C_i / L_ii; error = max_i |T_i - T_ref,i|
// at the end, T_ref from CVODE at rtol 1e-10. Explicit runs whose step count would pass
// max_explicit_steps are timed on a shortened horizon and their time scaled up (marked "extrapolated").
#include "bench/thermal_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "bench/bed_heat.hpp"
#include "bench/settled_bed.hpp"
#include "mechanics/verlet_stepper.hpp"
#include "thermal/conductance_network.hpp"
#include "thermal/heat_operator.hpp"
#include "thermal/thermal_integrator.hpp"

namespace tpd::bench {
namespace {

using namespace thermal;

struct Run {
  std::string method;
  double setting = 0.0;  // rtol, or the Euler fraction
  double error = NAN;    // [K]
  double seconds = 0.0;
  IntegratorStats stats;
  bool extrapolated = false;
};

Run integrate(const HeatOperator& op, IntegratorSpec spec, double horizon, const Eigen::VectorXd* reference,
              const std::string& method, double setting, double max_explicit_steps) {
  Run run;
  run.method = method;
  run.setting = setting;
  double span = horizon;
  const bool explicit_method = spec.kind == IntegratorKind::explicit_euler || spec.kind == IntegratorKind::dopri5;
  if (explicit_method) {
    const double steps = horizon / (op.stability_limit() * (spec.kind == IntegratorKind::explicit_euler ? spec.euler_fraction : 1.0));
    if (steps > max_explicit_steps) {
      span = horizon * max_explicit_steps / steps;
      run.extrapolated = true;
    }
  }
  auto integrator = make_integrator(spec);
  Eigen::VectorXd T = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(op.size()), 300.0);
  std::vector<double> w(op.walls(), 0.0);
  const auto t0 = std::chrono::steady_clock::now();
  integrator->advance(op, 0.0, span, T, w);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() * (horizon / span);
  run.stats = integrator->stats();
  if (reference && !run.extrapolated) run.error = (T - *reference).cwiseAbs().maxCoeff();
  return run;
}

// The CVODE linear solvers timed on a bed of n grains (those that fit its size), or the ones asked for.
std::vector<LinearSolverKind> solvers_for(std::size_t n, const ThermalBenchOptions& o) {
  std::vector<LinearSolverKind> solvers = {LinearSolverKind::cholmod, LinearSolverKind::pcg};
  if (n <= 20000) solvers.insert(solvers.begin(), LinearSolverKind::ldlt);
  if (n <= 10000) solvers.push_back(LinearSolverKind::klu);
  if (n <= 10000) solvers.push_back(LinearSolverKind::spgmr);
  if (!o.solvers.empty()) {
    solvers.clear();
    for (const std::string& name : o.solvers)
      for (LinearSolverKind k : {LinearSolverKind::ldlt, LinearSolverKind::cholmod, LinearSolverKind::pcg,
                                 LinearSolverKind::hypre, LinearSolverKind::klu, LinearSolverKind::spgmr})
        if (name_of(k) == name) solvers.push_back(k);
  }
  return solvers;
}

// Euler at equal error: its error is first order in h = f x limit, error ~ a f, time ~ t(1) / f; a from
// the measured (unextrapolated) runs; below f = 1 it cannot go (stability).
void print_euler_speedup(const std::vector<Run>& runs, const std::vector<Run>& euler, std::size_t n) {
  double a = NAN;
  for (const Run& e : euler)
    if (!std::isnan(e.error) && e.error > 0) a = std::isnan(a) ? e.error / e.setting : std::min(a, e.error / e.setting);
  const double t_stable = euler.front().seconds;  // f = 1
  const std::string best = "cvode/" + name_of(resolve_linear_solver(LinearSolverKind::automatic, n));
  std::printf("\nspeed-up of %s over explicit Euler at equal error:\n", best.c_str());
  std::printf("| rtol | error [K] | cvode [s] | Euler at that error [s] | speed-up |\n|---|---|---|---|---|\n");
  for (const Run& r : runs) {
    if (r.method != best || std::isnan(r.error)) continue;
    const double f = std::isnan(a) ? 1.0 : std::min(1.0, r.error / a);
    const double t_euler = t_stable / f;
    std::printf("| %.0e | %.2e | %.3f | %.3f | %.3g |\n", r.setting, r.error, r.seconds, t_euler, t_euler / r.seconds);
  }
  std::fflush(stdout);
}

void bench_bed(const std::string& name, const HeatOperator& op, const ThermalBenchOptions& o) {
  const std::size_t n = op.size();
  const double horizon = 50.0 * median_time_constant(op);
  std::printf("\n## %s: N = %zu, %zu contacts, stiffness ratio %.3g, horizon %.4g s, Euler limit %.3g s\n", name.c_str(),
              n, op.network().edges.size(), op.stiffness_ratio(), horizon, op.stability_limit());
  std::fflush(stdout);
  IntegratorSpec ref_spec;
  ref_spec.linear_solver = n <= 5000 ? LinearSolverKind::ldlt : LinearSolverKind::cholmod;
  ref_spec.rtol = 1e-10;
  ref_spec.atol = 1e-8;
  Eigen::VectorXd reference = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(n), 300.0);
  std::vector<double> w(op.walls(), 0.0);
  const auto r0 = std::chrono::steady_clock::now();
  make_integrator(ref_spec)->advance(op, 0.0, horizon, reference, w);
  std::printf("reference: cvode/%s rtol 1e-10 in %.2f s; <T> = %.4f K at the end\n",
              name_of(ref_spec.linear_solver).c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count(), reference.mean());
  std::printf("| method | rtol or Euler fraction | max error [K] | wall time [s] | steps | RHS calls | setups | lin. iters |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  std::vector<Run> runs;
  auto report = [&](const Run& r) {
    char err[32];
    if (std::isnan(r.error)) std::snprintf(err, sizeof err, "-");
    else std::snprintf(err, sizeof err, "%.2e", r.error);
    std::printf("| %s | %.0e | %s | %.3f%s | %ld | %ld | %ld | %ld |\n", r.method.c_str(), r.setting, err, r.seconds,
                r.extrapolated ? " (extrapolated)" : "", r.stats.steps, r.stats.rhs_evaluations, r.stats.linear_setups,
                r.stats.linear_iterations);
    std::fflush(stdout);
    runs.push_back(r);
  };
  for (LinearSolverKind ls : solvers_for(n, o)) {
    for (double rtol : o.rtols) {
      IntegratorSpec spec;
      spec.linear_solver = ls;
      spec.rtol = rtol;
      spec.atol = rtol;
      report(integrate(op, spec, horizon, &reference, "cvode/" + name_of(ls), rtol, o.max_explicit_steps));
    }
  }
  if (!o.explicit_methods) return;
  // The odeint methods where they can finish: dopri5 is stability-bound, rosenbrock4 dense.
  for (auto [kind, largest] : {std::pair{IntegratorKind::dopri5, std::size_t{10000}},
                               std::pair{IntegratorKind::rosenbrock4, std::size_t{2000}}}) {
    if (n > largest) continue;
    for (double rtol : {1e-3, 1e-6}) {
      IntegratorSpec spec;
      spec.kind = kind;
      spec.rtol = rtol;
      spec.atol = rtol;
      report(integrate(op, spec, horizon, &reference, name_of(kind), rtol, o.max_explicit_steps));
    }
  }
  std::vector<Run> euler;
  for (double f : {1.0, 0.5, 0.25, 0.125}) {
    IntegratorSpec spec;
    spec.kind = IntegratorKind::explicit_euler;
    spec.euler_fraction = f;
    report(integrate(op, spec, horizon, &reference, "euler", f, o.max_explicit_steps));
    euler.push_back(runs.back());
  }
  print_euler_speedup(runs, euler, n);
}

}  // namespace

int run_thermal_bench(const ThermalBenchOptions& o) {
  std::printf("# thermal work-precision: settled hcp glass bed, d = 2 mm, bottom wall 300 -> 400 K, 1 core\n");
  for (std::size_t n : o.sizes) {
    if (n == 0) continue;
    mechanics::MechanicsSystem s = settled_glass_bed(n);
    bench_bed("settled bed", bed_heat_operator(s), o);
  }
  for (std::size_t n : o.stiff_sizes) {
    if (n == 0) continue;
    mechanics::MechanicsSystem s = settled_glass_bed(n);
    const std::size_t fines = add_fines(s, n / 10, 1e-6, 7);
    std::printf("\n(stiff bed: %zu coarse grains of 2 mm and %zu fines of 2 um, each touching one coarse grain)\n", n, fines);
    bench_bed("stiff bed", bed_heat_operator(s), o);
  }
  return 0;
}

}  // namespace tpd::bench
