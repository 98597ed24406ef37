// The scene: a case turned into the state a run advances. The effects decide the force model
// (friction history exists only with friction, gravity costs nothing without gravity), the material
// pairs decide the contact table, and dt = time_step_fraction * dt_Rayleigh(r_min).
#pragma once
#include "io/case_file.hpp"
#include "mechanics/mechanics_system.hpp"

namespace tpd::coupling {

mechanics::ForceModel force_model(const io::Case& c);
mechanics::MechanicsSystem build_mechanics(const io::Case& c);

}  // namespace tpd::coupling
