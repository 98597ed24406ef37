// The integrators CVODE is measured against: explicit Euler at a fixed fraction of its stability limit
// h = f min_i C_i / L_ii (the paper's method and that of LIGGGHTS, LAMMPS and Yade), Boost.Odeint's
// adaptive runge_kutta_dopri5, and Boost.Odeint's rosenbrock4 (implicit, dense Jacobian: small N only).
#pragma once
#include "thermal/thermal_integrator.hpp"

namespace tpd::thermal {

std::unique_ptr<ThermalIntegrator> make_explicit_euler(const IntegratorSpec& spec);
std::unique_ptr<ThermalIntegrator> make_dopri5(const IntegratorSpec& spec);
std::unique_ptr<ThermalIntegrator> make_rosenbrock4(const IntegratorSpec& spec);

constexpr std::size_t rosenbrock4_max_nodes = 3000;  // its dense (N + W)^2 Jacobian and LU

}  // namespace tpd::thermal
