// Relaxation by damped velocity Verlet; U tested every check_every substeps.
#include "mechanics/relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mechanics/observables.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::mechanics {

double unbalanced_force_ratio(const MechanicsSystem& s, ForceCriterion criterion) {
  const Particles& p = s.particles;
  const std::vector<ContactRecord> contacts = collect_contacts(s);
  double u = 0.0;
  if (criterion == ForceCriterion::mean) {
    double net = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) net += norm(p.force[i]);
    double contact = 0.0;
    for (const ContactRecord& c : contacts) contact += c.normal_force;
    if (contacts.empty() || p.size() == 0) return net > 0.0 ? 1.0 : 0.0;
    u = (net / static_cast<double>(p.size())) / (contact / static_cast<double>(contacts.size()));
  } else {
    std::vector<double> scale(p.size(), 0.0);  // [N] m_i |g| + sum of the grain's contact forces
    const double g = norm(s.gravity);
    for (std::size_t i = 0; i < p.size(); ++i) scale[i] = p.mass[i] * g;
    for (const ContactRecord& c : contacts) {
      scale[c.i] += c.normal_force;
      if (c.j >= 0) scale[static_cast<std::size_t>(c.j)] += c.normal_force;
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double f = norm(p.force[i]);
      if (f > 0.0) u = std::max(u, scale[i] > 0.0 ? f / scale[i] : 1.0);
    }
  }
  for (const PlaneWall& w : s.walls.planes)
    if (w.motion == WallMotion::load && w.load != 0.0) u = std::max(u, std::abs(w.load + dot(w.force, w.normal)) / std::abs(w.load));
  return u;
}

double relaxation_time_step(const MechanicsSystem& s) {
  const Particles& p = s.particles;
  std::vector<double> stiffness(p.size(), 0.0);  // [N/m] sum of k_n per grain
  std::vector<double> wall_stiffness(s.walls.planes.size(), 0.0);
  for (const ContactRecord& c : collect_contacts(s)) {
    if (c.overlap <= 0.0 || c.normal_force <= 0.0) continue;
    const double k = 1.5 * c.normal_force / c.overlap;
    stiffness[c.i] += k;
    if (c.j >= 0) stiffness[static_cast<std::size_t>(c.j)] += k;
    else if (static_cast<std::size_t>(-(c.j + 1)) < wall_stiffness.size()) wall_stiffness[static_cast<std::size_t>(-(c.j + 1))] += k;
  }
  double limit = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (stiffness[i] > 0.0) limit = std::min(limit, std::sqrt(p.mass[i] / 3.5 / (2.0 * stiffness[i])));
  for (std::size_t w = 0; w < s.walls.planes.size(); ++w)
    if (s.walls.planes[w].motion == WallMotion::load && wall_stiffness[w] > 0.0)
      limit = std::min(limit, std::sqrt(s.walls.planes[w].mass / wall_stiffness[w]));
  return limit;
}

RelaxResult relax(MechanicsSystem& s, const RelaxOptions& options) {
  RelaxResult r;
  const double time = s.time;
  const std::uint64_t steps = s.steps;
  const double dt = s.dt;
  if (!s.forces_valid) advance(s, 0, StepOptions{options.local_damping});
  while (true) {
    if (options.contact_step_fraction > 0.0)
      s.dt = std::min(options.max_step_ratio * dt, std::max(dt, options.contact_step_fraction * relaxation_time_step(s)));
    r.unbalanced = unbalanced_force_ratio(s, options.criterion);
    if (r.unbalanced <= options.force_tolerance) {
      r.converged = true;
      break;
    }
    if (r.substeps >= options.max_substeps) break;
    advance(s, options.check_every, StepOptions{options.local_damping});
    r.substeps += options.check_every;
  }
  std::fill(s.particles.velocity.begin(), s.particles.velocity.end(), Vec3{});
  std::fill(s.particles.angular_velocity.begin(), s.particles.angular_velocity.end(), Vec3{});
  for (PlaneWall& w : s.walls.planes) w.normal_velocity = 0.0;
  s.time = time;
  s.steps = steps;
  s.dt = dt;
  return r;
}

}  // namespace tpd::mechanics
