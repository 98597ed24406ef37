// Radii from temperatures, r = r0 (1 + beta (T - T_ref)), of the moving grains; Particles::set_radius keeps
// the mass and recomputes the inertia.
#include "coupling/expansion.hpp"

namespace tpd::coupling {

void apply_expansion(mechanics::Particles& p, const Eigen::VectorXd& T, const std::vector<double>& beta,
                     double reference_temperature) {
  for (std::size_t i = 0; i < p.mobile; ++i)  // a glued grain is part of its wall, and walls do not expand
    p.set_radius(i, expanded_radius(p, i, T[static_cast<Eigen::Index>(i)], beta, reference_temperature));
}

}  // namespace tpd::coupling
