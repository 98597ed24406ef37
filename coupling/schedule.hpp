// The run's schedule: the one function that turns a case's effects (model/effects.hpp) and its coupling
// choices into what the run executes, decided once. The mechanics step is the force model (which terms
// compute_forces evaluates, its variants picked outside the loops) and the steps it stands for; a heat
// stage is frozen (one integration from event to event) or the operator split's macro-step, a fixed list
// of operators the stage loop applies in order (coupling/operator_split.cpp):
//   Lie:    thermal step, expansion, mechanics response, graph update
//   Strang: thermal half step (predictor), expansion, mechanics response, graph update, thermal step from
//           the start of the macro-step on the new graph.
#pragma once
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "mechanics/mechanics_system.hpp"

namespace tpd::coupling {

enum class MechanicsOp { neighbour_update, contact_forces, gravity, verlet };
enum class HeatMode { none, frozen, split };
enum class MacroOp { thermal_step, thermal_half_step, expansion, mechanics_response, graph_update, thermal_step_from_start };

struct Schedule {
  mechanics::ForceModel force_model;        // executed by compute_forces
  std::vector<MechanicsOp> mechanics_step;  // what that model evaluates each DEM step, in order
  HeatMode heat = HeatMode::none;           // none: no conduction
  std::vector<MacroOp> macro_step;          // frozen: {thermal_step}; split: the list above
  model::MechanicsMode response = model::MechanicsMode::quasi_static;  // split: the mechanics response
};

// Checks the effects' dependencies (throws io::CaseError) and builds the schedule of case c.
Schedule build_schedule(const io::Case& c);

std::string name_of(MechanicsOp op, const mechanics::ForceModel& model);
std::string name_of(MacroOp op, model::MechanicsMode response);
std::string name_of(HeatMode mode);

}  // namespace tpd::coupling
