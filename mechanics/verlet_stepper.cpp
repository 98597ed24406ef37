// Velocity Verlet (kick-drift-kick) with the contact forces of mechanics/contact_forces.hpp.
#include "mechanics/verlet_stepper.hpp"

#include <cmath>
#include <numbers>

#include "mechanics/contact_forces.hpp"

namespace tpd::mechanics {
namespace {

inline double sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

inline void damp(Vec3& f, const Vec3& v, double alpha) {
  f.x -= alpha * std::abs(f.x) * sign(v.x);
  f.y -= alpha * std::abs(f.y) * sign(v.y);
  f.z -= alpha * std::abs(f.z) * sign(v.z);
}

// alpha: local damping of the load-driven walls' net force (the particles' forces are damped beforehand).
void kick(MechanicsSystem& s, double h, double alpha) {
  Particles& p = s.particles;
  const std::size_t n = p.mobile;  // glued grains never move
  for (std::size_t i = 0; i < n; ++i) {
    p.velocity[i] += (h * p.inv_mass[i]) * p.force[i];
    p.angular_velocity[i] += (h * p.inv_inertia[i]) * p.torque[i];
  }
  for (PlaneWall& w : s.walls.planes) {
    if (w.motion != WallMotion::load) continue;
    const double net = w.load + dot(w.force, w.normal);  // [N] along the normal
    w.normal_velocity += h * (net - alpha * std::abs(net) * sign(w.normal_velocity)) / w.mass;
  }
}

void drift(MechanicsSystem& s) {
  Particles& p = s.particles;
  const std::size_t n = p.mobile;
  const double dt = s.dt;
  for (std::size_t i = 0; i < n; ++i) p.position[i] += dt * p.velocity[i];
  for (PlaneWall& w : s.walls.planes) {
    if (w.motion == WallMotion::velocity) w.normal_velocity = w.speed;
    if (w.motion == WallMotion::fixed) w.normal_velocity = 0.0;
    w.point += (dt * w.normal_velocity) * w.normal;
  }
}

void apply_local_damping(MechanicsSystem& s, double alpha) {
  Particles& p = s.particles;
  for (std::size_t i = 0; i < p.mobile; ++i) {
    damp(p.force[i], p.velocity[i], alpha);
    damp(p.torque[i], p.angular_velocity[i], alpha);
  }
}

}  // namespace

void advance(MechanicsSystem& s, std::uint64_t count, const StepOptions& options) {
  if (!s.forces_valid) {
    compute_forces(s);
    if (options.local_damping > 0.0) apply_local_damping(s, options.local_damping);
  }
  const double half = 0.5 * s.dt;
  for (std::uint64_t k = 0; k < count; ++k) {
    kick(s, half, options.local_damping);
    drift(s);
    compute_forces(s);
    if (options.local_damping > 0.0) apply_local_damping(s, options.local_damping);
    kick(s, half, options.local_damping);
    s.time += s.dt;
    ++s.steps;
  }
}

}  // namespace tpd::mechanics
