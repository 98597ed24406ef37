// The scaled inertia of mechanics/density_scaling.hpp.
#include "mechanics/density_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tpd::mechanics {

double DensityScaling::weight_stiffness(double m, double r, std::uint16_t material) const {
  const double g = norm(s_.gravity);
  if (g == 0.0) return 0.0;
  const PairLaw& law = s_.laws(material, material);
  const double W = m * g, r_star = 0.5 * r;  // [N], [m] against a grain of its own kind
  const double d = std::pow(3.0 * W / (4.0 * law.e_star * std::sqrt(r_star)), 2.0 / 3.0);  // [m]
  return 1.5 * W / d;
}

void DensityScaling::weigh() {
  const Particles& p = s_.particles;
  weighed_.assign(p.id.begin(), p.id.begin() + static_cast<long>(p.mobile));
  weight_stiffness_.resize(p.mobile);
  for (std::size_t i = 0; i < p.mobile; ++i) weight_stiffness_[i] = weight_stiffness(p.mass[i], p.radius[i], p.material[i]);
}

DensityScaling::DensityScaling(MechanicsSystem& s, StepHalo* halo) : s_(s) {
  const Particles& p = s.particles;
  // What the destructor puts back is each grain's own inertia: it must be what the grains have now.
  for (std::size_t i = 0; i < s.own_moving(); ++i)  // a ghost's are its owner's
    if (p.inv_mass[i] != p.true_inv_mass(i) || p.inv_inertia[i] != p.true_inv_inertia(i))
      throw std::logic_error("DensityScaling: grain " + std::to_string(p.id[i]) +
                             "'s inverse mass or inertia is not its own (1 / m, 1 / (2/5 m r^2)): already scaled?");
  for (const PlaneWall& w : s.walls.planes) wall_mass_.push_back(w.mass);
  weigh();
  double h = std::numeric_limits<double>::infinity();
  if (norm(s.gravity) != 0.0)
    for (std::size_t i = 0; i < s.own_moving(); ++i)  // glued grains never move: nothing to scale
      h = std::min(h, 0.5 * std::sqrt(p.mass[i] / (3.5 * 2.0 * weight_stiffness_[i])));
  if (halo) {
    double smallest[1] = {-h};
    halo->max_over_ranks(smallest);
    h = -smallest[0];
  }
  step_ = std::isfinite(h) ? std::max(h, s.dt) : s.dt;
}

DensityScaling::~DensityScaling() {
  Particles& p = s_.particles;
  for (std::size_t i = 0; i < p.mobile; ++i) {
    p.inv_mass[i] = p.true_inv_mass(i);
    p.inv_inertia[i] = p.true_inv_inertia(i);
  }
  for (std::size_t w = 0; w < wall_mass_.size() && w < s_.walls.planes.size(); ++w) s_.walls.planes[w].mass = wall_mass_[w];
}

void DensityScaling::rescale(const RestForces& rest) {
  Particles& p = s_.particles;
  // On a rank the grains are others after a migration: weighed again (a whole bed keeps its order).
  if (weighed_.size() != p.mobile || !std::equal(weighed_.begin(), weighed_.end(), p.id.begin())) weigh();
  const double h2 = step_ * step_;
  for (std::size_t i = 0; i < p.mobile; ++i) {
    const double k = 2.0 * rest.contact_stiffness[i] + weight_stiffness_[i];  // [N/m]
    const double m = std::max(1.0 / p.true_inv_mass(i), k * h2);
    const double inertia = std::max(1.0 / p.true_inv_inertia(i), p.radius[i] * p.radius[i] * k * h2);
    p.inv_mass[i] = 1.0 / m;
    p.inv_inertia[i] = 1.0 / inertia;
  }
  for (std::size_t w = 0; w < s_.walls.planes.size(); ++w)
    if (s_.walls.planes[w].motion == WallMotion::load)
      s_.walls.planes[w].mass = std::max(wall_mass_[w], rest.wall_stiffness[w] * h2);
}

}  // namespace tpd::mechanics
