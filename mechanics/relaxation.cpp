// The relaxation slot: the method asked for, then the common end (velocities zero, the at-rest forces in
// particles.force/torque and the walls' forces, the mechanics clock given back).
#include "mechanics/relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "mechanics/contact_forces.hpp"
#include "mechanics/damped_relaxation.hpp"
#include "mechanics/fire_relaxation.hpp"
#include "mechanics/newton_relaxation.hpp"
#include "mechanics/contact_graph.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::mechanics {

std::string name_of(RelaxMethod m) {
  switch (m) {
    case RelaxMethod::newton: return "newton";
    case RelaxMethod::fire: return "fire";
    case RelaxMethod::damped: return "damped";
  }
  return "?";
}

double relaxation_time_step(const MechanicsSystem& s, StepHalo* halo) {
  const Particles& p = s.particles;
  const std::size_t own = s.own_moving();
  std::vector<double> stiffness(p.size(), 0.0);  // [N/m] sum of k_n per grain
  std::vector<double> wall_stiffness(s.walls.planes.size(), 0.0);
  const ContactGraph& g = current_contacts(s);
  for (std::size_t c = 0; c < g.size(); ++c) {
    if (g.overlap[c] <= 0.0 || g.normal_force[c] <= 0.0) continue;
    const double k = 1.5 * g.normal_force[c] / g.overlap[c];
    stiffness[g.i[c]] += k;
    if (!is_wall_partner(g.j[c])) stiffness[static_cast<std::size_t>(g.j[c])] += k;
    else if (wall_of_partner(g.j[c]) < wall_stiffness.size() && g.i[c] < own)  // a ghost's wall contact is its owner's
      wall_stiffness[wall_of_partner(g.j[c])] += k;
  }
  double limit = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < own; ++i)  // glued grains never move; a ghost's contacts are partly another rank's
    if (stiffness[i] > 0.0) limit = std::min(limit, std::sqrt(p.mass[i] / 3.5 / (2.0 * stiffness[i])));
  if (halo) {
    halo->sum_over_ranks(wall_stiffness);
    double smallest[1] = {-limit};
    halo->max_over_ranks(smallest);
    limit = -smallest[0];
  }
  for (std::size_t w = 0; w < s.walls.planes.size(); ++w)
    if (s.walls.planes[w].motion == WallMotion::load && wall_stiffness[w] > 0.0)
      limit = std::min(limit, std::sqrt(s.walls.planes[w].mass / wall_stiffness[w]));
  return limit;
}

bool balance_reached_or_stopped(MechanicsSystem& s, const RelaxOptions& options, RestForces& rest, RelaxResult& r) {
  const Balance b = unbalanced_forces(s, options.criterion, options.force_tolerance, rest, options.halo);
  r.unbalanced = b.ratio;
  r.unbalanced_count = b.unbalanced;
  r.converged = b.ratio <= options.force_tolerance;
  r.stopped = !r.converged && options.stop && options.stop();
  return r.converged || r.stopped;
}

RelaxResult relax(MechanicsSystem& s, const RelaxOptions& options) {
  const double time = s.time;
  const std::uint64_t steps = s.steps;
  const double dt = s.dt;
  RelaxResult r;
  if (options.halo && options.method == RelaxMethod::newton)
    throw std::logic_error("relax: Newton's global steps need the whole bed, not a rank's part");
  switch (options.method) {
    case RelaxMethod::newton: r = relax_newton(s, options); break;
    case RelaxMethod::fire:
      r = relax_fire(s, options, options.max_substeps);
      break;
    case RelaxMethod::damped: r = relax_damped(s, options, options.max_substeps); break;
  }
  r.method = options.method;
  std::fill(s.particles.velocity.begin(), s.particles.velocity.end(), Vec3{});
  std::fill(s.particles.angular_velocity.begin(), s.particles.angular_velocity.end(), Vec3{});
  for (PlaneWall& w : s.walls.planes) w.normal_velocity = 0.0;
  s.time = time;
  s.steps = steps;
  s.dt = dt;
  evaluate_forces(s, options.halo);  // at rest: what the test judged, now in particles.force and the walls' forces
  return r;
}

}  // namespace tpd::mechanics
