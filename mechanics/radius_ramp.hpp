// The radii of a dynamic expansion response: over a macro-step's n steps each moving grain's radius goes
// linearly from r_from to r_to, r_k = r_from + (k / n) (r_to - r_from) at step k = 1..n (the last exactly
// r_to), set before that step's forces, as a heated grain grows in real time. Kept by grain id, so that a
// rank's part of a decomposed bed (owned grains and ghosts, wherever they have migrated) ramps the same.
#pragma once
#include <cstdint>
#include <vector>

#include "mechanics/mechanics_system.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::mechanics {

struct RadiusRamp {
  std::vector<double> from, to;  // [m] each moving grain's radius at the start and the end, by id (0..mobile-1)

  bool empty() const { return to.empty(); }
  // Step k of n: the radius of every moving grain of p (a whole bed, or a rank's owned grains and ghosts).
  void apply(Particles& p, std::uint64_t k, std::uint64_t n) const;
};

// n velocity-Verlet steps of s (mechanics/verlet_stepper.hpp, with the halo of a rank's part) with the radii
// of the ramp, each step's set before its forces.
void advance_ramped(MechanicsSystem& s, const RadiusRamp& ramp, std::uint64_t n, StepHalo* halo = nullptr);

}  // namespace tpd::mechanics
