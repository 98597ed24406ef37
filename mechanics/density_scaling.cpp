// The scaled inertia of mechanics/density_scaling.hpp.
#include "mechanics/density_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tpd::mechanics {

DensityScaling::DensityScaling(MechanicsSystem& s)
    : s_(s), inv_mass_(s.particles.inv_mass), inv_inertia_(s.particles.inv_inertia) {
  for (const PlaneWall& w : s.walls.planes) wall_mass_.push_back(w.mass);
  const Particles& p = s.particles;
  const double g = norm(s.gravity);
  weight_stiffness_.assign(p.size(), 0.0);
  double h = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.mobile; ++i) {  // glued grains never move: nothing to scale
    if (g == 0.0) continue;
    const PairLaw& law = s.laws(p.material[i], p.material[i]);
    const double W = p.mass[i] * g, r_star = 0.5 * p.radius[i];  // [N], [m] against a grain of its own kind
    const double d = std::pow(3.0 * W / (4.0 * law.e_star * std::sqrt(r_star)), 2.0 / 3.0);  // [m]
    weight_stiffness_[i] = 1.5 * W / d;
    h = std::min(h, 0.5 * std::sqrt(p.mass[i] / (3.5 * 2.0 * weight_stiffness_[i])));
  }
  step_ = std::isfinite(h) ? std::max(h, s.dt) : s.dt;
}

DensityScaling::~DensityScaling() {
  s_.particles.inv_mass = inv_mass_;
  s_.particles.inv_inertia = inv_inertia_;
  for (std::size_t w = 0; w < wall_mass_.size() && w < s_.walls.planes.size(); ++w) s_.walls.planes[w].mass = wall_mass_[w];
}

void DensityScaling::rescale(const RestForces& rest) {
  Particles& p = s_.particles;
  const double h2 = step_ * step_;
  for (std::size_t i = 0; i < p.mobile; ++i) {
    const double k = 2.0 * rest.contact_stiffness[i] + weight_stiffness_[i];  // [N/m]
    const double m = std::max(1.0 / inv_mass_[i], k * h2);
    const double inertia = std::max(1.0 / inv_inertia_[i], p.radius[i] * p.radius[i] * k * h2);
    p.inv_mass[i] = 1.0 / m;
    p.inv_inertia[i] = 1.0 / inertia;
  }
  for (std::size_t w = 0; w < s_.walls.planes.size(); ++w)
    if (s_.walls.planes[w].motion == WallMotion::load)
      s_.walls.planes[w].mass = std::max(wall_mass_[w], rest.wall_stiffness[w] * h2);
}

}  // namespace tpd::mechanics
