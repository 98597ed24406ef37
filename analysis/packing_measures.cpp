// Coordination, solid fraction and the least-squares line.
#include "analysis/packing_measures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace tpd::analysis {

Coordination coordination(std::size_t n, const std::vector<std::pair<std::int64_t, std::int64_t>>& pairs, int dimension) {
  std::vector<int> contacts(n, 0), particle_contacts(n, 0);
  for (const auto& [i, j] : pairs) {
    ++contacts[static_cast<std::size_t>(i)];
    if (j >= 0) {
      ++contacts[static_cast<std::size_t>(j)];
      ++particle_contacts[static_cast<std::size_t>(i)];
      ++particle_contacts[static_cast<std::size_t>(j)];
    }
  }
  Coordination c;
  double sum_all = 0.0, sum_kept = 0.0;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum_all += particle_contacts[i];
    if (contacts[i] < dimension + 1) {
      ++c.rattlers;
      continue;
    }
    sum_kept += particle_contacts[i];
    ++kept;
  }
  c.all = n ? sum_all / static_cast<double>(n) : 0.0;
  c.without_rattlers = kept ? sum_kept / static_cast<double>(kept) : 0.0;
  return c;
}

Box box_from_walls(const std::vector<mechanics::Vec3>& points, const std::vector<mechanics::Vec3>& normals,
                   const std::vector<mechanics::Vec3>& positions, const std::vector<double>& radii, int dimension) {
  Box b;
  double lo[3], hi[3];
  bool has_lo[3] = {false, false, false}, has_hi[3] = {false, false, false};
  for (std::size_t w = 0; w < normals.size(); ++w) {
    const double n[3] = {normals[w].x, normals[w].y, normals[w].z};
    const double p[3] = {points[w].x, points[w].y, points[w].z};
    for (int a = 0; a < 3; ++a) {
      if (n[a] > 0.999) lo[a] = p[a], has_lo[a] = true;
      if (n[a] < -0.999) hi[a] = p[a], has_hi[a] = true;
    }
  }
  for (int a = 0; a < 3; ++a) {
    double ext_lo = std::numeric_limits<double>::max(), ext_hi = -ext_lo;
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const double x = a == 0 ? positions[i].x : a == 1 ? positions[i].y : positions[i].z;
      ext_lo = std::min(ext_lo, x - radii[i]);
      ext_hi = std::max(ext_hi, x + radii[i]);
    }
    if (!has_lo[a]) lo[a] = ext_lo;
    if (!has_hi[a]) hi[a] = ext_hi;
  }
  if (dimension == 2) lo[2] = hi[2] = 0.0;
  b.lo = {lo[0], lo[1], lo[2]};
  b.hi = {hi[0], hi[1], hi[2]};
  return b;
}

double solid_fraction(const Box& box, const std::vector<double>& radii, int dimension) {
  double solid = 0.0;
  for (double r : radii) solid += dimension == 2 ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double size = (box.hi.x - box.lo.x) * (box.hi.y - box.lo.y) * (dimension == 2 ? 1.0 : (box.hi.z - box.lo.z));
  return size > 0.0 ? solid / size : 0.0;
}

LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LinearFit f;
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return f;
  double sx = 0, sy = 0;
  for (std::size_t k = 0; k < n; ++k) sx += x[k], sy += y[k];
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
    syy += (y[k] - my) * (y[k] - my);
  }
  if (sxx <= 0.0) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  f.r_squared = syy > 0.0 ? (sxy * sxy) / (sxx * syy) : 1.0;
  return f;
}

}  // namespace tpd::analysis
