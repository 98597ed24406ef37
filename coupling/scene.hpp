// The scene: a case turned into the state a run advances. The effects decide what exists: the force
// model (friction history only with friction, no gravity pass without gravity) and the thermal state
// (temperatures, network, integrator) only with conduction. dt = time_step_fraction * dt_Rayleigh(r_min).
#pragma once
#include <optional>

#include "coupling/thermal_state.hpp"
#include "io/case_file.hpp"
#include "mechanics/mechanics_system.hpp"

namespace tpd::coupling {

struct Scene {
  mechanics::MechanicsSystem mechanics;
  std::optional<ThermalState> thermal;  // exactly when effect conduction is on
};

mechanics::ForceModel force_model(const io::Case& c);
mechanics::MechanicsSystem build_mechanics(const io::Case& c);
Scene build_scene(const io::Case& c);

}  // namespace tpd::coupling
