// Scene building's part of the heat side: the thermal state (thermal/thermal_state.hpp) that a case with
// effect conduction asks for, from its [conduction] section, materials and walls.
#pragma once
#include "io/case_file.hpp"
#include "mechanics/mechanics_system.hpp"
#include "thermal/thermal_state.hpp"

namespace tpd::coupling {

thermal::ThermalState make_thermal_state(const io::Case& c, const mechanics::MechanicsSystem& s);

}  // namespace tpd::coupling
