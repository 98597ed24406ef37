// Local crystalline order by the ten Wolde, Ruiz-Montero & Frenkel test (J. Chem. Phys. 104, 9932, 1996):
// neighbours of i are the grains within 1.2 (r_i + r_j); q6m(i) = (1/N_b) sum_j Y_6^m(r_ij) for m = -6..6,
// normalised to a unit vector; a bond i-j is solid-like when Re sum_m q6m(i) q6m(j)* > 0.7; a grain with at
// least 7 solid-like bonds is crystalline. A perfect fcc or hcp lattice is crystalline everywhere, an ideal
// gas nowhere. Also the contacts' fabric tensor F = <n n> over particle-particle contacts (3D).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "mechanics/vec3.hpp"

namespace tpd::analysis {

struct CrystallineOrder {
  std::vector<std::uint8_t> crystalline;  // per grain: 1 when crystalline
  std::vector<int> solid_bonds;           // per grain
  std::vector<double> q6;                 // per grain: Steinhardt's q6 = sqrt(4 pi / 13 sum_m |q6m|^2)
                                          // (fcc 0.5745, hcp 0.4848, simple cubic 0.3536)
  std::size_t count = 0;                  // crystalline grains
  double fraction(const std::vector<std::uint8_t>& among) const;  // among the grains marked 1 in `among`
};

// 3D positions [m] and radii [m]; the neighbour search is a cell list (O(N)).
CrystallineOrder crystalline_order(const std::vector<mechanics::Vec3>& position, const std::vector<double>& radius,
                                   double neighbour_factor = 1.2, double bond_threshold = 0.7, int min_bonds = 7);

// The fabric tensor of the contact normals, F_ab = (1/C) sum_c n_a n_b (trace 1; isotropic: 1/3 on the
// diagonal), and its eigenvalues in increasing order.
struct Fabric {
  std::array<std::array<double, 3>, 3> tensor{};
  std::array<double, 3> eigenvalues{};
  std::size_t contacts = 0;
};
Fabric contact_fabric(const std::vector<mechanics::Vec3>& position,
                      const std::vector<std::pair<std::int64_t, std::int64_t>>& pairs);

}  // namespace tpd::analysis
