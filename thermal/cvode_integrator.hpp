// CVODE (variable-order BDF, Newton) on the network heat equation. The Newton matrix
// I - gamma J = C^-1 (C + gamma L) with C + gamma L SPD, so our own SUNLinearSolver (a "direct" solver
// fed through CVodeSetLinSysFn, so CVODE keeps its refactorisation rules and gamma scaling) solves
// (C + gamma L) x = C r with an SpdSolver. KLU (sparse J) and SPGMR (matrix-free J v) are SUNDIALS's own.
// The wall heat is a CVODE quadrature, inside the error test.
#pragma once
#include "thermal/thermal_integrator.hpp"

namespace tpd::thermal {

std::unique_ptr<ThermalIntegrator> make_cvode_integrator(const IntegratorSpec& spec);

}  // namespace tpd::thermal
