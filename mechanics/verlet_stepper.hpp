// Velocity Verlet for translation and rotation of spheres and for load-driven walls:
//   v += dt/2 F/m,  x += dt v,  F = F(x, v),  v += dt/2 F/m   (likewise w with T/I).
// Optional Cundall local non-viscous damping F_k -= alpha |F_k| sign(v_k) for settling (physics.md 5).
#pragma once
#include <cstdint>
#include <span>

#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

struct StepOptions {
  double local_damping = 0.0;  // [-] Cundall alpha in [0, 1); 0 for real-time dynamics
};

// What a step does around each force evaluation on a rank of a bed decomposed in space
// (mechanics/domain_mechanics.hpp): before it, bring the ghosts up to date (or rebuild the decomposition);
// after it, sum the walls' forces over the ranks. Called twice per step, never per grain. A relaxation on
// the ranks (mechanics/relaxation.hpp) also sums and maximises its tests and FIRE's power and mixing norms
// over them: in rank order, so that every rank gets the same bits and takes the same branches.
class StepHalo {
 public:
  virtual void before_forces(MechanicsSystem& s) = 0;
  virtual void after_forces(MechanicsSystem& s) = 0;
  virtual void sum_over_ranks(std::span<double> values) = 0;
  virtual void max_over_ranks(std::span<double> values) = 0;

 protected:
  ~StepHalo() = default;
};

// One force evaluation (mechanics/contact_forces.hpp: compute_forces) with the halo's work around it.
void evaluate_forces(MechanicsSystem& s, StepHalo* halo);

// Advances the system by `count` steps of s.dt; halo: none for a whole bed.
void advance(MechanicsSystem& s, std::uint64_t count, const StepOptions& options = {}, StepHalo* halo = nullptr);

}  // namespace tpd::mechanics
