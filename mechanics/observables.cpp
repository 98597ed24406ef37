// Kinetic energy, evaluated from the state alone (no forces needed).
#include "mechanics/observables.hpp"

namespace tpd::mechanics {

double kinetic_energy(const MechanicsSystem& s) {
  return kinetic_energy(s.particles, s.particles.mobile);  // glued grains are at rest (and have no finite inertia)
}

double kinetic_energy(const Particles& p, std::size_t count) {
  double e = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    e += 0.5 * p.mass[i] * dot(p.velocity[i], p.velocity[i]) +
         0.5 / p.inv_inertia[i] * dot(p.angular_velocity[i], p.angular_velocity[i]);
  }
  return e;
}

}  // namespace tpd::mechanics
