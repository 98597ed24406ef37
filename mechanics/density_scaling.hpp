// Density scaling for relaxations (as Yade's NewtonIntegrator densityScaling or PFC's density scaling): while a
// packing is driven to equilibrium its inertia is fictitious, so each grain's is raised until its own contacts
// are stable at the relaxation step h,
//   m'_i = max(m_i, (2 sum_c k_n,c + k_w,i) h^2),   I'_i = max(I_i, r_i^2 (2 sum_c k_n,c + k_w,i) h^2),
// by Gershgorin omega_i h <= sqrt(2) with k_n = 3/2 F_n / d (the factor 2 covers the tangential springs), and
// k_w,i = 3/2 W / d(W), the stiffness of a contact carrying the grain's weight W (a falling grain lands on
// its first contact without passing through); M'_w = max(M_w, sum_c k_n,c h^2) for a load-driven wall.
// A lightly loaded grain and a load path a thousand times stiffer then relax in the same number of steps,
// and the step is that of the softest contacts instead of the stiffest. The equilibrium does not depend on
// the masses; the path, and with it which frictional equilibrium is found, does, as with any relaxation.
#pragma once
#include <cstdint>
#include <vector>

#include "mechanics/contact_forces.hpp"
#include "mechanics/mechanics_system.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::mechanics {

class DensityScaling {
 public:
  // The true inverse masses (Particles::true_inv_mass) and the wall masses come back when this object goes.
  // On a rank of a decomposed bed (halo) the step is the minimum over every rank's grains, and grains may
  // migrate between the rescales.
  explicit DensityScaling(MechanicsSystem& s, StepHalo* halo = nullptr);
  ~DensityScaling();
  DensityScaling(const DensityScaling&) = delete;
  DensityScaling& operator=(const DensityScaling&) = delete;

  // The relaxation step h [s]: half the stability limit of the lightest grain on a contact carrying its
  // weight, min_i 1/2 sqrt(m_i / (3.5 2 k_w,i)), at least the mechanics step (the mechanics step without gravity).
  double step() const { return step_; }
  // Sets the scaled inertia from the contact stiffness of an at-rest pass of the current state.
  void rescale(const RestForces& rest);

 private:
  // [N/m] k_w of a grain of mass m [kg] and radius r [m] on a contact of material `material` with its own kind.
  double weight_stiffness(double m, double r, std::uint16_t material) const;
  void weigh();  // weight_stiffness_ of the grains as they are now

  MechanicsSystem& s_;
  std::vector<double> wall_mass_;          // [kg]
  std::vector<double> weight_stiffness_;   // [N/m] k_w per grain, of the grains weighed_ (by id, in this order)
  std::vector<std::uint32_t> weighed_;
  double step_ = 0.0;
};

}  // namespace tpd::mechanics
