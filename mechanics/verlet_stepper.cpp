// Velocity Verlet (kick-drift-kick) with the contact forces of mechanics/contact_forces.hpp; between two
// force evaluations the closing kick, the next opening kick and the drift share one pass over the grains.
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

// The load-driven walls' half-kick; alpha: local damping of their net force (the particles' forces are
// damped beforehand).
void kick_walls(MechanicsSystem& s, double h, double alpha) {
  for (PlaneWall& w : s.walls.planes) {
    if (w.motion != WallMotion::load) continue;
    const double net = w.load + dot(w.force, w.normal);  // [N] along the normal
    w.normal_velocity += h * (net - alpha * std::abs(net) * sign(w.normal_velocity)) / w.mass;
  }
}

void drift_walls(MechanicsSystem& s) {
  for (PlaneWall& w : s.walls.planes) {
    if (w.motion == WallMotion::velocity) w.normal_velocity = w.speed;
    if (w.motion == WallMotion::fixed) w.normal_velocity = 0.0;
    w.point += (s.dt * w.normal_velocity) * w.normal;
  }
}

void kick(MechanicsSystem& s, double h, double alpha) {
  Particles& p = s.particles;
  const std::size_t n = p.mobile;  // glued grains never move
  for (std::size_t i = 0; i < n; ++i) {
    p.velocity[i] += (h * p.inv_mass[i]) * p.force[i];
    p.angular_velocity[i] += (h * p.inv_inertia[i]) * p.torque[i];
  }
  kick_walls(s, h, alpha);
}

void drift(MechanicsSystem& s) {
  Particles& p = s.particles;
  const std::size_t n = p.mobile;
  const double dt = s.dt;
  for (std::size_t i = 0; i < n; ++i) p.position[i] += dt * p.velocity[i];
  drift_walls(s);
}

// The closing half-kick of one step, the opening half-kick of the next and its drift, in one pass over the
// grains: the same operations in the same order as kick, kick, drift (so the same bits), with the grains'
// arrays read once instead of three times (what limits the step on beds larger than the cache).
// The same pass also starts the next force evaluation (force = m g or 0, torque = 0) where it has just
// read the old forces, so that the force computation needs no pass of its own (MechanicsSystem::
// forces_started): on a bed larger than the cache that is the force and torque arrays streamed once less.
template <bool Gravity>
void kick_kick_drift(MechanicsSystem& s, double h, double alpha) {
  Particles& p = s.particles;
  const std::size_t n = p.mobile;
  const double dt = s.dt;
  const Vec3 g = s.gravity;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 dv = (h * p.inv_mass[i]) * p.force[i];
    Vec3 v = p.velocity[i];
    v += dv;
    v += dv;
    p.velocity[i] = v;
    const Vec3 dw = (h * p.inv_inertia[i]) * p.torque[i];
    Vec3 w = p.angular_velocity[i];
    w += dw;
    w += dw;
    p.angular_velocity[i] = w;
    p.position[i] += dt * v;
    p.force[i] = Gravity ? p.mass[i] * g : Vec3{};
    p.torque[i] = Vec3{};
  }
  s.forces_started = s.model.contact;
  kick_walls(s, h, alpha);
  kick_walls(s, h, alpha);
  drift_walls(s);
}

void kick_kick_drift(MechanicsSystem& s, double h, double alpha) {
  if (s.model.gravity) kick_kick_drift<true>(s, h, alpha);
  else kick_kick_drift<false>(s, h, alpha);
}

void apply_local_damping(MechanicsSystem& s, double alpha) {
  Particles& p = s.particles;
  for (std::size_t i = 0; i < p.mobile; ++i) {
    damp(p.force[i], p.velocity[i], alpha);
    damp(p.torque[i], p.angular_velocity[i], alpha);
  }
}

}  // namespace

void evaluate_forces(MechanicsSystem& s, StepHalo* halo) {
  if (halo) halo->before_forces(s);
  compute_forces(s);
  if (halo) halo->after_forces(s);
}

void advance(MechanicsSystem& s, std::uint64_t count, const StepOptions& options, StepHalo* halo) {
  auto forces = [&] {
    evaluate_forces(s, halo);
    if (options.local_damping > 0.0) apply_local_damping(s, options.local_damping);
  };
  if (!s.forces_valid) forces();
  if (count == 0) return;
  const double half = 0.5 * s.dt;
  kick(s, half, options.local_damping);
  drift(s);
  for (std::uint64_t k = 0; k < count; ++k) {
    forces();
    s.time += s.dt;
    ++s.steps;
    if (k + 1 < count) kick_kick_drift(s, half, options.local_damping);
    else kick(s, half, options.local_damping);
  }
}

}  // namespace tpd::mechanics
