// FIRE 2.0 with the parameters of Guenole et al. (Table 1): N_delay 20, f_inc 1.1, f_dec 0.5, alpha_start
// 0.25, f_alpha 0.99, dt_max 10 dt_0, dt_min 0.02 dt_0, initial delay and half-step correction on. Without
// density scaling dt_0 is the mechanics step, or the contacts' stability limit times contact_step_fraction (at
// most max_step_ratio mechanics steps), and dt_max is held below that limit as measured at the start; with it,
// dt_0 is a quarter of the scaling step h and dt_max 0.7 h, and the inertia is rescaled at every test.
#include "mechanics/fire_relaxation.hpp"

#include <algorithm>
#include <cmath>

#include "mechanics/contact_forces.hpp"
#include "mechanics/density_scaling.hpp"
#include "mechanics/verlet_stepper.hpp"
#include <optional>

namespace tpd::mechanics {
namespace {

constexpr int n_delay = 20;
constexpr double f_inc = 1.1, f_dec = 0.5, alpha_start = 0.25, f_alpha = 0.99;
constexpr double dt_max_factor = 10.0, dt_min_factor = 0.02;
constexpr std::uint64_t max_uphill = 2000;
constexpr std::uint64_t check_every = 20;
// With density scaling, dt_max in scaling steps. Measured on the 150-grain 2D bed (every grain at 1e-4, 384
// macro-steps): 0.35 169000 substeps, 0.5 146000, 0.7 137000, 1.3 485000 (the mixing then overshoots).
constexpr double scaled_step_max = 0.7;

void zero_velocities(MechanicsSystem& s) {
  std::fill(s.particles.velocity.begin(), s.particles.velocity.end(), Vec3{});
  std::fill(s.particles.angular_velocity.begin(), s.particles.angular_velocity.end(), Vec3{});
  for (PlaneWall& w : s.walls.planes) w.normal_velocity = 0.0;
}

double wall_net_force(const PlaneWall& w) { return w.load + dot(w.force, w.normal); }  // [N] along the normal

// [W] On a rank (halo): its own grains' share summed over the ranks, then the walls' (the same on every rank).
double power(const MechanicsSystem& s, StepHalo* halo) {
  const Particles& p = s.particles;
  double P = 0.0;
  for (std::size_t i = 0; i < s.own_moving(); ++i) P += dot(p.force[i], p.velocity[i]) + dot(p.torque[i], p.angular_velocity[i]);
  if (halo) {
    double sum[1] = {P};
    halo->sum_over_ranks(sum);
    P = sum[0];
  }
  for (const PlaneWall& w : s.walls.planes)
    if (w.motion == WallMotion::load) P += wall_net_force(w) * w.normal_velocity;
  return P;
}

// Positions (and load-driven walls) move by h v.
void move(MechanicsSystem& s, double h) {
  Particles& p = s.particles;
  for (std::size_t i = 0; i < p.mobile; ++i) p.position[i] += h * p.velocity[i];
  for (PlaneWall& w : s.walls.planes)
    if (w.motion == WallMotion::load) w.point += (h * w.normal_velocity) * w.normal;
}

// Semi-implicit Euler velocity update, then FIRE's mixing when the last power was positive. On a rank the
// ghosts are kicked too (their state is overwritten by the next exchange), the norms are over its own grains
// summed over the ranks.
void kick_and_mix(MechanicsSystem& s, double dt, double alpha, bool mix, StepHalo* halo) {
  Particles& p = s.particles;
  const std::size_t n = p.mobile;  // glued grains never move (and have no finite inertia)
  for (std::size_t i = 0; i < n; ++i) {
    p.velocity[i] += (dt * p.inv_mass[i]) * p.force[i];
    p.angular_velocity[i] += (dt * p.inv_inertia[i]) * p.torque[i];
  }
  for (PlaneWall& w : s.walls.planes)
    if (w.motion == WallMotion::load) w.normal_velocity += dt * wall_net_force(w) / w.mass;
  if (!mix) return;
  // The mixing in mass-weighted coordinates (v~ = M^1/2 v, F~ = M^-1/2 F): v <- (1 - alpha) v + alpha |v~| / |F~| M^-1 F,
  // which is FIRE's rule for grains of unequal (here possibly scaled) inertia; P = F . v is the same in both.
  double vv = 0.0, ff = 0.0, ww = 0.0, tt = 0.0;
  for (std::size_t i = 0; i < s.own_moving(); ++i) {
    vv += dot(p.velocity[i], p.velocity[i]) / p.inv_mass[i];
    ff += dot(p.force[i], p.force[i]) * p.inv_mass[i];
    ww += dot(p.angular_velocity[i], p.angular_velocity[i]) / p.inv_inertia[i];
    tt += dot(p.torque[i], p.torque[i]) * p.inv_inertia[i];
  }
  if (halo) {
    double sums[4] = {vv, ff, ww, tt};
    halo->sum_over_ranks(sums);
    vv = sums[0], ff = sums[1], ww = sums[2], tt = sums[3];
  }
  for (const PlaneWall& w : s.walls.planes)
    if (w.motion == WallMotion::load) {
      vv += w.normal_velocity * w.normal_velocity * w.mass;
      ff += wall_net_force(w) * wall_net_force(w) / w.mass;
    }
  const double a = ff > 0.0 ? alpha * std::sqrt(vv / ff) : 0.0;  // [s]
  const double b = tt > 0.0 ? alpha * std::sqrt(ww / tt) : 0.0;  // [s]
  const double keep_v = ff > 0.0 ? 1.0 - alpha : 1.0, keep_w = tt > 0.0 ? 1.0 - alpha : 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    p.velocity[i] = keep_v * p.velocity[i] + (a * p.inv_mass[i]) * p.force[i];
    p.angular_velocity[i] = keep_w * p.angular_velocity[i] + (b * p.inv_inertia[i]) * p.torque[i];
  }
  for (PlaneWall& w : s.walls.planes)
    if (w.motion == WallMotion::load) w.normal_velocity = keep_v * w.normal_velocity + a * wall_net_force(w) / w.mass;
}

}  // namespace

RelaxResult relax_fire(MechanicsSystem& s, const RelaxOptions& options, std::uint64_t substep_budget) {
  StepHalo* const halo = options.halo;
  RelaxResult r;
  r.method = RelaxMethod::fire;
  RestForces rest;
  const double dt_mechanics = s.dt;
  zero_velocities(s);
  std::optional<DensityScaling> scaling;
  double dt0 = dt_mechanics, dt_max = 0.0;
  if (options.density_scaling) {
    // The scaled inertia is stable up to about 1.4 scaling steps (Gershgorin); FIRE starts at a quarter of one.
    scaling.emplace(s, halo);
    dt_max = scaled_step_max * scaling->step();
    dt0 = 0.25 * dt_max;
    evaluate_forces(s, halo);
  } else {
    evaluate_forces(s, halo);
    const double stability = relaxation_time_step(s, halo);  // [s] infinite without contacts
    if (options.contact_step_fraction > 0.0)
      dt0 = std::min(options.max_step_ratio * dt_mechanics, std::max(dt_mechanics, options.contact_step_fraction * stability));
    dt_max = std::max(dt0, std::min(dt_max_factor * dt0, stability));
  }
  const double dt_min = dt_min_factor * dt0;
  double dt = dt0, alpha = alpha_start;
  std::uint64_t positive = 0, uphill = 0;
  for (std::uint64_t step = 0;; ++step) {
    if (step % check_every == 0) {
      if (balance_reached_or_stopped(s, options, rest, r)) break;
      if (scaling) scaling->rescale(rest);
    }
    if (r.substeps >= substep_budget || uphill > max_uphill) break;
    const double P = power(s, halo);
    if (P > 0.0) {
      ++positive;
      uphill = 0;
      if (positive > n_delay) {
        dt = std::min(dt * f_inc, dt_max);
        alpha *= f_alpha;
      }
    } else {
      positive = 0;
      ++uphill;
      const double last = s.dt;  // the step that went uphill
      if (step >= n_delay) {
        if (dt * f_dec >= dt_min) dt *= f_dec;
        alpha = alpha_start;
      }
      if (step > 0) {
        // Half a step back; the springs go back with it (a force pass with v -> -v/2 over the last step).
        move(s, -0.5 * last);
        for (auto& v : s.particles.velocity) v *= -0.5;
        for (auto& w : s.particles.angular_velocity) w *= -0.5;
        for (PlaneWall& w : s.walls.planes) w.normal_velocity *= -0.5;
        evaluate_forces(s, halo);
      }
      zero_velocities(s);
      evaluate_forces(s, halo);
    }
    kick_and_mix(s, dt, alpha, P > 0.0, halo);
    move(s, dt);
    s.dt = dt;
    evaluate_forces(s, halo);
    ++r.substeps;
  }
  s.dt = dt_mechanics;
  return r;
}

}  // namespace tpd::mechanics
