// The tangent stiffness of the current contacts, K = -dR/dq, for the static (Newton) solve, and the move
// of the packing by a displacement q. Coordinates q: per grain the displacement u [m] and a small rotation
// theta [rad] (2D: u_x, u_y, theta_z; 3D: u, theta), then the normal displacement s [m] of every load-driven
// wall. Per contact of i with j (n from i to j, overlap d, arms a = r - d/2; a wall is a j that does not
// rotate and moves by s n_w, n_w = -n):
//   normal:     gap change g = n.(u_j - u_i),  K_n = k_n G^T G,  k_n = dF_n/dd = 3/2 F_n / d
//   tangential: delta = P (u_j - u_i) + [n]x (a_i theta_i + a_j theta_j),  K_t = k_t B^T B,  k_t = 8 G* sqrt(R* d)
// with P = I - n n^T and [n]x the cross-product matrix; the generalised force of a contact is G^T F_n -
// B^T F_t, so K is symmetric positive semi-definite. A contact is taken as sticking unless the last move
// slid it (then see tangential_stiffness in the .cpp); the geometric terms (F_n / |x_j - x_i|, dk_t/dd) are
// left out: they are d / r and mu / 3 of the terms kept, so Newton converges linearly at about that rate.
#pragma once
#include <Eigen/Sparse>
#include <cstdint>
#include <utility>
#include <vector>

#include "mechanics/contact_forces.hpp"
#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

class StaticDofs {
 public:
  explicit StaticDofs(const MechanicsSystem& s);
  int per_grain() const { return per_grain_; }       // 3 in 2D, 6 in 3D
  std::size_t grain_offset(std::size_t i) const { return static_cast<std::size_t>(per_grain_) * i; }
  int wall(std::size_t plane) const { return wall_dof_[plane]; }  // -1: not load-driven
  std::size_t size() const { return size_; }
  // Components of (u_x, u_y, u_z, theta_x, theta_y, theta_z) that are coordinates: all six, or 0, 1, 5 in 2D.
  const std::vector<int>& components() const { return components_; }

 private:
  int per_grain_ = 6;
  std::vector<int> wall_dof_;
  std::vector<int> components_;
  std::size_t size_ = 0;
};

// The contacts that slid in the last move, each with rho = |k_t xi_trial| / (mu F_n) >= 1 of its spring before
// the Coulomb cap: such a contact is soft along its sliding direction (when the next move reverses it, it is
// elastic again). Sorted by contact key.
struct SlipRecord {
  std::vector<std::pair<std::uint64_t, double>> ratio;
  double lookup(std::uint64_t key) const;  // rho, or 1 when the contact did not slide
};

// K (lower triangle) of the contacts touching now; the lists must be current (as compute_rest_forces leaves
// them). The diagonal holds every coordinate (zero where nothing touches).
void assemble_stiffness(const MechanicsSystem& s, const StaticDofs& dofs, const SlipRecord& slips,
                        std::vector<Eigen::Triplet<double>>& scratch, Eigen::SparseMatrix<double>& K);

// The generalised force R of the at-rest forces: F_i and T_i per grain, L + F_wall . n_w per load wall.
void generalised_forces(const MechanicsSystem& s, const StaticDofs& dofs, const RestForces& rest, Eigen::VectorXd& R);

// The generalised mass D: m per displacement, I = 2/5 m r^2 per rotation, M per load wall.
void generalised_mass(const MechanicsSystem& s, const StaticDofs& dofs, Eigen::VectorXd& D);

// Moves the grains and load walls by q, then carries every touching contact's tangential spring into its
// new tangent plane and adds the tangential displacement of its contact points (the same increment the DEM
// step adds as dt v_t), capped by Coulomb at the new normal force; springs of contacts that opened are zeroed.
// `slips` receives the contacts the cap stopped.
void apply_displacement(MechanicsSystem& s, const StaticDofs& dofs, const Eigen::VectorXd& q, SlipRecord& slips);

// The key of a contact in SlipRecord: grain pair i < j, or grain i with wall w.
inline std::uint64_t pair_key(std::size_t i, std::size_t j) { return (static_cast<std::uint64_t>(i) << 32) | j; }
inline std::uint64_t wall_key(std::size_t i, std::size_t w) { return (static_cast<std::uint64_t>(i) << 32) | (0xFFFFFFFFu - w); }

}  // namespace tpd::mechanics
