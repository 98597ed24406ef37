// [conduction] (the integrator, its tolerances, the isothermal walls and their programs) and [coupling]
// (the operator split of a heat stage whose grains expand, and the quasi-static relaxation's settings).
#include <initializer_list>

#include "io/case_reading.hpp"
#include "numerics/mpi_session.hpp"

namespace tpd::io::detail {

ConductionSpec read_conduction(TomlReader& t, const Case& c) {
  ConductionSpec cs;
  cs.initial_temperature = t.number("initial_temperature", 293.15, positive);
  using I = thermal::IntegratorKind;
  using L = thermal::LinearSolverKind;
  cs.integrator = t.option<I>("integrator", I::cvode,
                               {{"cvode", I::cvode}, {"dopri5", I::dopri5}, {"rosenbrock4", I::rosenbrock4}, {"euler", I::explicit_euler}});
  cs.linear_solver = t.option<L>("linear_solver", L::automatic,
                                  {{"auto", L::automatic}, {"ldlt", L::ldlt}, {"cholmod", L::cholmod}, {"pcg", L::pcg}, {"hypre", L::hypre},
                                   {"klu", L::klu}, {"spgmr", L::spgmr}});
  if (cs.linear_solver == L::hypre && !numerics::have_mpi())
    t.fail("linear_solver", "\"hypre\" needs a tpd built with MPI and hypre (cmake -DTPD_MPI=ON); this one has "
                            "auto, ldlt, cholmod, pcg, klu, spgmr");
  if (cs.integrator != I::cvode && t.has("linear_solver"))
    t.fail("linear_solver", "only the cvode integrator takes a linear solver");
  cs.rtol = t.number("rtol", 1e-6, Range{1e-14, 1.0, false, true});
  cs.atol = t.number("atol", 1e-6, positive);
  cs.euler_fraction = t.number("euler_fraction", 0.5, Range{0.0, 1.0, true, false});
  if (auto walls = t.table("walls")) {
    for (const std::string& name : walls->keys()) {
      auto w = walls->table(name);
      bool known = false;
      for (const WallSpec& ws : c.walls) known |= ws.name == name;
      if (!known) walls->fail(name, "no wall is named \"" + name + "\"");
      WallTemperature wt;
      wt.wall = name;
      wt.temperature = w->number("temperature", std::nullopt, positive);
      if (w->has("conductivity")) wt.conductivity = w->number("conductivity", std::nullopt, positive);
      else w->number("conductivity", 1.0);
      if (const toml::node* steps = w->raw("steps")) {
        const toml::array* a = steps->as_array();
        double last = -1e300;
        if (!a) w->fail("steps", "expected an array of [time, temperature] pairs, e.g. [[0.0, 400.0]]");
        for (const toml::node& e : *a) {
          const toml::array* pair = e.as_array();
          if (!pair || pair->size() != 2 || !pair->get(0)->is_number() || !pair->get(1)->is_number())
            w->fail("steps", "expected an array of [time, temperature] pairs, e.g. [[0.0, 400.0]]");
          const double time = pair->get(0)->value<double>().value();
          const double temp = pair->get(1)->value<double>().value();
          if (time <= last) w->fail("steps", "step times must increase");
          if (!(temp > 0.0)) w->fail("steps", "temperatures must be > 0 K");
          last = time;
          wt.steps.emplace_back(time, temp);
        }
      }
      w->finish();
      cs.walls.push_back(wt);
    }
  }
  t.finish();
  return cs;
}

CouplingSpec read_coupling(TomlReader& t, const Case& c) {
  CouplingSpec cp;
  cp.reference_temperature = t.number("reference_temperature", c.conduction->initial_temperature, positive);
  cp.splitting = t.option<model::Splitting>("splitting", model::Splitting::lie,
                                              {{"lie", model::Splitting::lie}, {"strang", model::Splitting::strang}});
  cp.mechanics = t.option<model::MechanicsMode>(
      "mechanics", model::MechanicsMode::quasi_static,
      {{"quasi_static", model::MechanicsMode::quasi_static}, {"dynamic", model::MechanicsMode::dynamic}});
  cp.macro_step = t.number("macro_step", 1.0, positive);
  cp.adaptive = t.boolean("adaptive", false);
  cp.min_step = t.number("min_step", 1e-3, positive);
  cp.max_step = t.number("max_step", 1e3, positive);
  if (cp.max_step < cp.min_step) t.fail("max_step", "must be >= min_step");
  cp.target_change = t.number("target_change", 0.5, positive);
  using mechanics::RelaxMethod;
  cp.relaxation = t.option<RelaxMethod>(
      "relaxation", RelaxMethod::fire,
      {{"fire", RelaxMethod::fire}, {"newton", RelaxMethod::newton}, {"damped", RelaxMethod::damped}});
  cp.force_tolerance = t.number("force_tolerance", 1e-4, positive);
  using mechanics::ForceCriterion;
  cp.force_criterion = t.option<ForceCriterion>(
      "force_criterion", ForceCriterion::every_grain,
      {{"every_grain", ForceCriterion::every_grain}, {"mean", ForceCriterion::mean}});
  cp.max_substeps = t.integer("max_substeps", 200000, 1, 1000000000);
  // Keys of one relaxation method only are errors with another: a setting that does nothing is a mistake.
  auto only_with = [&](const char* key, std::initializer_list<RelaxMethod> methods) {
    if (!t.has(key)) return;
    std::string allowed;
    for (RelaxMethod m : methods) {
      if (cp.relaxation == m) return;
      allowed += (allowed.empty() ? "relaxation = \"" : "\" or \"") + mechanics::name_of(m);
    }
    t.fail(key, "applies to " + allowed + "\" only (this case has relaxation = \"" + mechanics::name_of(cp.relaxation) + "\")");
  };
  only_with("max_iterations", {RelaxMethod::newton});
  only_with("density_scaling", {RelaxMethod::fire, RelaxMethod::newton});
  only_with("local_damping", {RelaxMethod::damped});
  only_with("relaxation_step_fraction", {RelaxMethod::damped, RelaxMethod::fire});
  cp.max_iterations = t.integer("max_iterations", 4, 0, 1000);
  cp.density_scaling = t.boolean("density_scaling", true);
  if (cp.relaxation == RelaxMethod::fire && cp.density_scaling && t.has("relaxation_step_fraction"))
    t.fail("relaxation_step_fraction", "sets FIRE's first step without density scaling only (set density_scaling = false)");
  cp.local_damping = t.number("local_damping", 0.7, Range{0.0, 1.0, false, true});
  cp.relaxation_step_fraction = t.number("relaxation_step_fraction", 0.0, Range{0.0, 1.0, false, false});
  cp.reinit_after_rebuild = t.choice("cvode_after_rebuild", "carry_on", {"reinit", "carry_on"}) == "reinit";
  t.finish();
  return cp;
}

}  // namespace tpd::io::detail
