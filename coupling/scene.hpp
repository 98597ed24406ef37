// The scene: a case turned into the state a run advances. The effects decide what exists: the force
// model (friction history only with friction, no gravity pass without gravity) and the thermal state
// (temperatures, network, integrator) only with conduction. dt = time_step_fraction * dt_Rayleigh(r_min).
#pragma once
#include <type_traits>
#include <optional>

#include "coupling/schedule.hpp"
#include "coupling/thermal_setup.hpp"
#include "io/case_file.hpp"
#include "mechanics/mechanics_system.hpp"
#include "mechanics/radius_ramp.hpp"

namespace tpd::coupling {

// What the operator split has done (effect expansion only).
struct CouplingStats {
  long macro_steps = 0;
  long substeps = 0;            // mechanics steps (relaxation or dynamics) over all macro-steps
  long max_substeps = 0;        // in one macro-step
  long relaxations = 0;         // quasi-static relaxations (one per macro-step, one before each heat stage)
  long iterations = 0;          // Newton steps of the quasi-static relaxations (relaxation "newton")
  long linear_solves = 0;       // factorisations of the tangent stiffness
  long fire_finishes = 0;       // Newton relaxations that FIRE finished
  long unconverged = 0;         // relaxations stopped by the cap
  double max_unbalanced = 0.0;  // [-] worst unbalanced-force ratio left after a relaxation
  double min_step = 0.0, max_step = 0.0;  // [s] macro-step lengths taken
  long thermal_steps = 0;       // integrator steps (CVODE's internal ones)
};

// The checkpointed fields (io/checkpoint_archive.hpp), under coupling/*; files from before the relaxation
// methods hold the first five counts, and older files name the entries split/*.
template <class Archive, class Self>
  requires std::is_same_v<std::remove_const_t<Self>, CouplingStats>
void checkpoint_fields(Archive& a, Self& st) {
  if constexpr (Archive::loading) {
    a.former_name("coupling/counts", "split/counts");
    a.former_name("coupling/values", "split/values");
  }
  a.integer_pack("coupling/counts", 5, st.macro_steps, st.substeps, st.max_substeps, st.unconverged, st.thermal_steps,
                 st.relaxations, st.iterations, st.linear_solves, st.fire_finishes);
  a.real_pack("coupling/values", st.max_unbalanced, st.min_step, st.max_step);
}

// The coupling of heat and mechanics that effect expansion needs, one name from the case file to the
// checkpoint: the [coupling] section (io::CouplingSpec), this state (Scene::coupling), its statistics
// (checkpoint coupling/*, summary.json "coupling"). The effect itself, r = r0 (1 + beta (T - T0)), is
// coupling/expansion.hpp; beta is kept here per material.
struct CouplingState {
  std::vector<double> beta;  // [1/K] per particle material index
  io::CouplingSpec spec;
  // Dynamic mechanics only: the moving grains' radii [m] at the macro-step's start and end (by id), which
  // the response passes through substep by substep (coupling/operator_split.cpp). Empty otherwise.
  mechanics::RadiusRamp growth;
  CouplingStats stats;
};

struct Scene {
  Schedule schedule;  // what runs, from the case's effects (coupling/schedule.hpp)
  mechanics::MechanicsSystem mechanics;
  std::optional<thermal::ThermalState> thermal;      // exactly when effect conduction is on
  std::optional<CouplingState> coupling;  // the operator split of [coupling]: exactly when effect expansion is on
  // A run on several MPI ranks (app/run_ranks.hpp): its mechanics stages advance the bed decomposed in space
  // (mechanics/domain_mechanics.hpp), each rank its part (coupling/stages.cpp says when the whole is
  // gathered), and so do its heat stages' relaxations and dynamic responses (coupling/operator_split.cpp);
  // every other part of the run holds and advances the whole bed on every rank.
  bool decomposed = false;
};

// The mechanics of case c with the force model of its schedule.
mechanics::MechanicsSystem build_mechanics(const io::Case& c, const mechanics::ForceModel& model);
Scene build_scene(const io::Case& c);

}  // namespace tpd::coupling
