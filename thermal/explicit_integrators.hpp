// The explicit integrators CVODE is measured against: explicit Euler at a fixed fraction of its stability
// limit h = f min_i C_i / L_ii (the paper's method and that of LIGGGHTS, LAMMPS and Yade) and Boost.Odeint's
// adaptive runge_kutta_dopri5.
#pragma once
#include "thermal/thermal_integrator.hpp"

namespace tpd::thermal {

std::unique_ptr<ThermalIntegrator> make_explicit_euler(const IntegratorSpec& spec);
std::unique_ptr<ThermalIntegrator> make_dopri5(const IntegratorSpec& spec);

}  // namespace tpd::thermal
