// The equilibrium test of mechanics/equilibrium.hpp, from one at-rest force pass.
#include "mechanics/equilibrium.hpp"

#include <algorithm>
#include <cmath>

namespace tpd::mechanics {

double grain_ratio(const MechanicsSystem& s, const RestForces& rest, std::size_t i) {
  const Particles& p = s.particles;
  const double f = std::max(norm(rest.force[i]), norm(rest.torque[i]) / p.radius[i]);  // [N]
  if (f == 0.0) return 0.0;
  const double scale = p.mass[i] * norm(s.gravity) + rest.contact_load[i];  // [N]
  return scale > 0.0 ? f / scale : 1.0;
}

double wall_ratio(const MechanicsSystem& s, const RestForces& rest, std::size_t w) {
  const PlaneWall& wall = s.walls.planes[w];
  if (wall.motion != WallMotion::load || wall.load == 0.0) return 0.0;
  return std::abs(wall.load + dot(rest.wall_force[w], wall.normal)) / std::abs(wall.load);
}

Balance unbalanced_forces(MechanicsSystem& s, ForceCriterion criterion, double tolerance, RestForces& rest) {
  compute_rest_forces(s, rest);
  const std::size_t n = s.particles.mobile;  // a glued grain is held by its wall
  Balance b;
  if (criterion == ForceCriterion::mean) {
    double net = 0.0;  // [N]
    for (std::size_t i = 0; i < n; ++i) net += norm(rest.force[i]);
    if (rest.contacts == 0 || n == 0) {
      b.ratio = net > 0.0 ? 1.0 : 0.0;
    } else {
      b.ratio = (net / static_cast<double>(n)) / (rest.normal_force_sum / static_cast<double>(rest.contacts));
    }
    for (std::size_t i = 0; i < n; ++i) b.unbalanced += grain_ratio(s, rest, i) > tolerance ? 1 : 0;
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const double u = grain_ratio(s, rest, i);
      if (u > b.ratio) {
        b.ratio = u;
        b.worst = static_cast<std::ptrdiff_t>(i);
      }
      b.unbalanced += u > tolerance ? 1 : 0;
    }
  }
  for (std::size_t w = 0; w < s.walls.planes.size(); ++w) {
    const double u = wall_ratio(s, rest, w);
    if (u > b.ratio) {
      b.ratio = u;
      b.worst = -1;
    }
    b.unbalanced += u > tolerance ? 1 : 0;
  }
  return b;
}

double unbalanced_force_ratio(MechanicsSystem& s, ForceCriterion criterion) {
  RestForces rest;
  return unbalanced_forces(s, criterion, 0.0, rest).ratio;
}

}  // namespace tpd::mechanics
