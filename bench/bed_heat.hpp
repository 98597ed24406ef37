// The heat problem of the thermal benchmarks: a settled glass bed at 300 K on a bottom wall stepped to
// 400 K (rigid and perfectly conducting: k_iw = 2 k_i), the other walls insulated; and its median time
// constant C_i / L_ii, which sets the benchmarks' horizon.
#pragma once
#include "mechanics/mechanics_system.hpp"
#include "thermal/heat_operator.hpp"

namespace tpd::bench {

thermal::HeatOperator bed_heat_operator(const mechanics::MechanicsSystem& s);
double median_time_constant(const thermal::HeatOperator& op);  // [s]

}  // namespace tpd::bench
