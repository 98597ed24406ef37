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

namespace {

// A rank's rest forces on the walls and their stiffness, and the contact tallies, summed over the ranks
// (the walls' entries are its own grains' shares; every contact is tallied by one rank).
void sum_walls_and_tallies(RestForces& rest, StepHalo& halo) {
  const std::size_t W = rest.wall_force.size();
  std::vector<double> v;
  v.reserve(4 * W + 2);
  for (const Vec3& f : rest.wall_force) v.insert(v.end(), {f.x, f.y, f.z});
  v.insert(v.end(), rest.wall_stiffness.begin(), rest.wall_stiffness.end());
  v.push_back(rest.normal_force_sum);
  v.push_back(static_cast<double>(rest.contacts));
  halo.sum_over_ranks(v);
  for (std::size_t w = 0; w < W; ++w) rest.wall_force[w] = {v[3 * w], v[3 * w + 1], v[3 * w + 2]};
  std::copy(v.begin() + static_cast<long>(3 * W), v.begin() + static_cast<long>(4 * W), rest.wall_stiffness.begin());
  rest.normal_force_sum = v[4 * W];
  rest.contacts = static_cast<std::size_t>(v[4 * W + 1]);
}

}  // namespace

Balance unbalanced_forces(MechanicsSystem& s, ForceCriterion criterion, double tolerance, RestForces& rest, StepHalo* halo) {
  compute_rest_forces(s, rest);
  if (halo) sum_walls_and_tallies(rest, *halo);
  const std::size_t n = s.own_moving();  // a glued grain is held by its wall; a ghost is its owner's
  Balance b;
  double net = 0.0;  // [N] mean: sum of |F_i|
  for (std::size_t i = 0; i < n; ++i) {
    const double u = grain_ratio(s, rest, i);
    if (criterion == ForceCriterion::mean) net += norm(rest.force[i]);
    else if (u > b.ratio) b.ratio = u, b.worst = static_cast<std::ptrdiff_t>(i);
    b.unbalanced += u > tolerance ? 1 : 0;
  }
  double grains = static_cast<double>(n);
  if (halo) {
    double sums[3] = {net, grains, static_cast<double>(b.unbalanced)};
    halo->sum_over_ranks(sums);
    net = sums[0];
    grains = sums[1];
    b.unbalanced = static_cast<std::size_t>(sums[2]);
    double largest[1] = {b.ratio};
    halo->max_over_ranks(largest);
    b.ratio = largest[0];
    b.worst = -1;
  }
  if (criterion == ForceCriterion::mean) {
    if (rest.contacts == 0 || grains == 0.0) b.ratio = net > 0.0 ? 1.0 : 0.0;
    else b.ratio = (net / grains) / (rest.normal_force_sum / static_cast<double>(rest.contacts));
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
