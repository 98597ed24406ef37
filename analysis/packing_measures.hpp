// Measures of a packing (the paper's Figs. 6-8): mean coordination <Z> = 2 C / N over particle-particle
// contacts, also without rattlers (grains with fewer than D + 1 contacts, walls included in the count,
// are left out of numerator and denominator); the solid fraction of the box between the axis-aligned
// plane walls (2D: area of the cross-sections / box area; 3D: volume / box volume); and a least-squares
// line y = a + b x with its R^2.
#pragma once
#include <cstdint>
#include <vector>

#include "mechanics/vec3.hpp"

namespace tpd::analysis {

struct Coordination {
  double all = 0.0;              // [-] 2 C_pp / N
  double without_rattlers = 0.0; // [-]
  std::size_t rattlers = 0;
};

// pairs: (i, j) with j < 0 for a wall contact.
Coordination coordination(std::size_t particles, const std::vector<std::pair<std::int64_t, std::int64_t>>& pairs,
                          int dimension);

// Box bounds [m]: lo/hi per axis; an axis without two walls takes the particles' extent.
struct Box {
  mechanics::Vec3 lo, hi;
};
Box box_from_walls(const std::vector<mechanics::Vec3>& points, const std::vector<mechanics::Vec3>& normals,
                   const std::vector<mechanics::Vec3>& positions, const std::vector<double>& radii, int dimension);
double solid_fraction(const Box& box, const std::vector<double>& radii, int dimension);

struct LinearFit {
  double intercept = 0.0, slope = 0.0, r_squared = 0.0;
};
LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace tpd::analysis
