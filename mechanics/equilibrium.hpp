// The test of static equilibrium every quasi-static method ends on, on the true forces of the packing
// brought to rest (mechanics/contact_forces.hpp: no damping, springs as they stand):
//   every grain:  U = max_i max(|F_i|, |T_i| / r_i) / (m_i |g| + sum_c F_n,c)  over grain i's contacts c
//   (a grain in free fall has U = 1, so no grain is left floating or spinning; the bed mean misses a grain
//   whose weight is 1e-5 of a contact force);
//   bed mean (Yade's unbalancedForce): U = mean_i |F_i| / mean_c F_n,c;
// and for every load-driven wall, |L + F_wall . n| / |L|. The state is in equilibrium when U <= tolerance.
#pragma once
#include <cstddef>
#include <string>

#include "mechanics/contact_forces.hpp"
#include "mechanics/mechanics_system.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::mechanics {

enum class ForceCriterion { mean, every_grain };
inline std::string name_of(ForceCriterion c) { return c == ForceCriterion::mean ? "mean" : "every_grain"; }

struct Balance {
  double ratio = 0.0;                // [-] U
  std::ptrdiff_t worst = -1;         // the grain with the largest ratio (every_grain), -1: none or a wall (or on ranks)
  std::size_t unbalanced = 0;        // grains (and load-driven walls) above the tolerance asked for
};

// The ratio U of the current state; `rest` receives the at-rest forces it was computed from. On a rank of a
// decomposed bed (halo): U and the count of every rank's grains, the walls' rest forces and stiffness in
// `rest` summed over the ranks (the grains' entries are this rank's; a ghost's are partial).
Balance unbalanced_forces(MechanicsSystem& s, ForceCriterion criterion, double tolerance, RestForces& rest,
                          StepHalo* halo = nullptr);
double unbalanced_force_ratio(MechanicsSystem& s, ForceCriterion criterion = ForceCriterion::every_grain);

// Per grain, the every-grain ratio of the at-rest forces `rest` (what unbalanced_forces takes the max of).
double grain_ratio(const MechanicsSystem& s, const RestForces& rest, std::size_t i);
// Per load-driven wall w (index into s.walls.planes), |L + F_wall . n| / |L|; 0 for other walls.
double wall_ratio(const MechanicsSystem& s, const RestForces& rest, std::size_t w);

}  // namespace tpd::mechanics
