// Effects + coupling choices -> the mechanics step and the heat stage's macro-step.
#include "coupling/schedule.hpp"

#include "io/case_error.hpp"

namespace tpd::coupling {

Schedule build_schedule(const io::Case& c) {
  using model::Effect;
  if (const std::string problem = model::check_dependencies(c.effects); !problem.empty())
    throw io::CaseError(c.file + ": " + problem);
  Schedule s;
  mechanics::ForceModel& m = s.force_model;
  m.dimension = c.dimension;
  m.contact = model::has(c.effects, Effect::contact);
  m.friction = model::has(c.effects, Effect::friction);
  m.gravity = model::has(c.effects, Effect::gravity);
  if (m.contact) s.mechanics_step = {MechanicsOp::neighbour_update, MechanicsOp::contact_forces};
  if (m.gravity) s.mechanics_step.push_back(MechanicsOp::gravity);
  s.mechanics_step.push_back(MechanicsOp::verlet);
  if (!model::has(c.effects, Effect::conduction)) return s;
  if (!model::has(c.effects, Effect::expansion)) {
    s.heat = HeatMode::frozen;
    s.macro_step = {MacroOp::thermal_step};
    return s;
  }
  s.heat = HeatMode::split;
  s.response = c.coupling->mechanics;
  if (c.coupling->splitting == model::Splitting::strang)
    s.macro_step = {MacroOp::thermal_half_step, MacroOp::expansion, MacroOp::mechanics_response, MacroOp::graph_update,
                    MacroOp::thermal_step_from_start};
  else
    s.macro_step = {MacroOp::thermal_step, MacroOp::expansion, MacroOp::mechanics_response, MacroOp::graph_update};
  return s;
}

std::string name_of(MechanicsOp op, const mechanics::ForceModel& model) {
  switch (op) {
    case MechanicsOp::neighbour_update: return "neighbour list update";
    case MechanicsOp::contact_forces: return model.friction ? "Hertz-Mindlin contact forces" : "Hertz contact forces";
    case MechanicsOp::gravity: return "gravity";
    case MechanicsOp::verlet: return "velocity Verlet";
  }
  return "?";
}

std::string name_of(MacroOp op, model::MechanicsMode response) {
  switch (op) {
    case MacroOp::thermal_step: return "thermal step";
    case MacroOp::thermal_half_step: return "thermal half step (predictor)";
    case MacroOp::expansion: return "expansion";
    case MacroOp::mechanics_response:
      return response == model::MechanicsMode::dynamic ? "mechanics (dynamics over the macro-step)"
                                                       : "mechanics (quasi-static relaxation)";
    case MacroOp::graph_update: return "graph update";
    case MacroOp::thermal_step_from_start: return "thermal full step";
  }
  return "?";
}

std::string name_of(HeatMode mode) {
  switch (mode) {
    case HeatMode::none: return "none";
    case HeatMode::frozen: return "frozen packing";
    case HeatMode::split: return "operator split";
  }
  return "?";
}

}  // namespace tpd::coupling
