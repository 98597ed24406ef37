// Relaxation by damped velocity Verlet; U tested every check_every substeps.
#include "mechanics/relaxation.hpp"

#include <cmath>

#include "mechanics/observables.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::mechanics {

double unbalanced_force_ratio(const MechanicsSystem& s) {
  const Particles& p = s.particles;
  double net = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) net += norm(p.force[i]);
  const std::vector<ContactRecord> contacts = collect_contacts(s);
  double contact = 0.0;
  for (const ContactRecord& c : contacts) contact += c.normal_force;
  if (contacts.empty() || p.size() == 0) return net > 0.0 ? 1.0 : 0.0;
  double u = (net / static_cast<double>(p.size())) / (contact / static_cast<double>(contacts.size()));
  for (const PlaneWall& w : s.walls.planes)
    if (w.motion == WallMotion::load && w.load != 0.0) u = std::max(u, std::abs(w.load + dot(w.force, w.normal)) / std::abs(w.load));
  return u;
}

RelaxResult relax(MechanicsSystem& s, const RelaxOptions& options) {
  RelaxResult r;
  const double time = s.time;
  const std::uint64_t steps = s.steps;
  if (!s.forces_valid) advance(s, 0, StepOptions{options.local_damping});
  while (true) {
    r.unbalanced = unbalanced_force_ratio(s);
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
  return r;
}

}  // namespace tpd::mechanics
