// Velocity Verlet for translation and rotation of spheres and for load-driven walls:
//   v += dt/2 F/m,  x += dt v,  F = F(x, v),  v += dt/2 F/m   (likewise w with T/I).
// Optional Cundall local non-viscous damping F_k -= alpha |F_k| sign(v_k) for settling (physics.md 5).
#pragma once
#include <cstdint>

#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

struct StepOptions {
  double local_damping = 0.0;  // [-] Cundall alpha in [0, 1); 0 for real-time dynamics
};

// Advances the system by `count` steps of s.dt.
void advance(MechanicsSystem& s, std::uint64_t count, const StepOptions& options = {});

}  // namespace tpd::mechanics
