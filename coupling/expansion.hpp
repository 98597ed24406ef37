// Thermal expansion (physics.md section 4, the paper's Eq. 7 corrected):
//   r_i = r0_i (1 + beta_i (T_i - T_ref)),  m_i unchanged,  I_i = 2/5 m_i r_i^2.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "mechanics/particles.hpp"

namespace tpd::coupling {

// [m] grain i's radius at temperature T [K] (beta: [1/K] per particle material index).
inline double expanded_radius(const mechanics::Particles& p, std::size_t i, double T, const std::vector<double>& beta,
                              double reference_temperature) {
  return p.reference_radius[i] * (1.0 + beta[p.material[i]] * (T - reference_temperature));
}

// beta: [1/K] per particle material index; T: [K] per particle; reference_temperature: [K].
void apply_expansion(mechanics::Particles& p, const Eigen::VectorXd& T, const std::vector<double>& beta,
                     double reference_temperature);

}  // namespace tpd::coupling
