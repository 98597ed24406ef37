// The operator split of physics.md section 5 for a heat stage whose grains expand. On macro-steps Dt:
//   Lie:    T <- Phi_Dt[G_n] T;  r <- r0 (1 + beta (T - T_ref));  mechanics;  G_{n+1} <- graph of the new contacts
//   Strang: the symmetric (midpoint) form: T* <- Phi_Dt/2[G_n] T, expand to T*, mechanics, G* <- graph;
//           then T <- Phi_Dt[G*] T from the start of the step.
// Why not the literal "half thermal, mechanics, half thermal": with quasi-static mechanics the mechanics
// is a projection onto equilibrium, not a flow, so the literal form uses each graph over an interval that
// starts where it was computed and is only first order; the midpoint form uses the graph of the
// interval's middle and is second order (tests/unit/test_coupling measures both slopes).
// Mechanics: quasi-static (relax to an unbalanced-force tolerance, capped) or dynamic (Dt of real time).
// Adaptive Dt: Dt_{n+1} = clamp(Dt_n min(2, max(0.5, 0.9 target / max_i |dT_i|)), min_step, max_step).
#pragma once
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"

namespace tpd::coupling {

// Before a heat stage whose grains expand under quasi-static mechanics: relax the packing at the
// current temperatures to the stage's unbalanced-force tolerance, so that t = 0 of the heating is the
// same kind of equilibrium every later macro-step ends in (a settle stage stops on kinetic energy, which
// leaves more unbalanced force: on the 150-grain bed the first relaxation alone moved <F> by 19 %).
// Returns whether that moved the grains (a packing already in equilibrium takes no substeps).
bool relax_before_heat_stage(Scene& scene);

// A heat stage: on the frozen packing without effect expansion, by the split above with it. `cursor`
// holds the stage's loop variables (the macro-step, the peak flow): fresh, or from a checkpoint.
void run_heat_stage(Scene& scene, const io::Case& c, const io::StageSpec& stage, const StageObserver& observer,
                    StageResult& r, StageCursor& cursor, const std::vector<StageResult>& done);

}  // namespace tpd::coupling
