// `tpd bench thermal`: work-precision of every thermal integrator and CVODE linear solver on the
// settled 3D glass bed (N = 1e3, 1e4, 1e5) and on a stiff bed (fines among coarse grains, stiffness
// ratio >= 1e6): error against a tight reference versus wall time and RHS calls, and the speed-up of
// CVODE over explicit Euler at equal error.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace tpd::bench {

struct ThermalBenchOptions {
  std::vector<std::size_t> sizes = {1000, 10000, 100000};
  std::vector<std::size_t> stiff_sizes = {1000, 10000};
  std::vector<double> rtols = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
  std::vector<std::string> solvers;  // CVODE linear solvers to run; empty: all that suit the size
  bool explicit_methods = true;      // also dopri5, rosenbrock4 (N <= 2000) and Euler
  double max_explicit_steps = 2e6;  // explicit runs needing more are timed on a shortened horizon and scaled
};

int run_thermal_bench(const ThermalBenchOptions& options);

}  // namespace tpd::bench
