// Boost.Odeint's rosenbrock4: implicit, with a dense Jacobian, so for small networks only; a check of CVODE.
#pragma once
#include "thermal/thermal_integrator.hpp"

namespace tpd::thermal {

std::unique_ptr<ThermalIntegrator> make_rosenbrock4(const IntegratorSpec& spec);

constexpr std::size_t rosenbrock4_max_nodes = 3000;  // its dense (N + W)^2 Jacobian and LU

}  // namespace tpd::thermal
