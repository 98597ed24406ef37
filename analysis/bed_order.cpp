// The bed's crystalline fraction, core and fabric (analysis/bed_order.hpp).
#include "analysis/bed_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tpd::analysis {

using mechanics::Vec3;

namespace {

// [m] the bottom: the first upward plane, else the lowest grain's underside.
double bottom_of(const BedSnapshot& s) {
  double bottom = std::numeric_limits<double>::infinity();
  for (std::size_t w = 0; w < s.wall_normal.size(); ++w)
    if (s.wall_normal[w].z > 0.999) {
      bottom = s.wall_point[w].z;
      break;
    }
  if (!std::isfinite(bottom))
    for (std::size_t i = 0; i < s.position.size(); ++i) bottom = std::min(bottom, s.position[i].z - s.radius[i]);
  return bottom;
}

}  // namespace

std::vector<std::uint8_t> core_grains(const BedSnapshot& s, double gap) {
  const std::size_t n = s.position.size();
  std::vector<std::uint8_t> core(n, 0);
  if (n == 0) return core;
  const double bottom = bottom_of(s);
  double mean_height = 0.0;
  for (const Vec3& x : s.position) mean_height += x.z - bottom;
  const double top = bottom + 2.0 * mean_height / static_cast<double>(n);  // H = 2 <z - z_bottom>
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = s.position[i];
    bool inside = x.z > bottom + gap && x.z < top - gap;
    for (std::size_t w = 0; inside && w < s.wall_normal.size(); ++w)
      inside = dot(x - s.wall_point[w], s.wall_normal[w]) > gap;
    for (const Vec3& c : s.cylinder)
      inside = inside && std::hypot(x.x - c.x, x.y - c.y) < c.z - gap;
    core[i] = inside;
  }
  return core;
}

BedOrder bed_order(const BedSnapshot& s) {
  BedOrder o;
  o.fabric = contact_fabric(s.position, s.contact_pair);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  o.packing = {nan, nan, nan, nan, nan, nan, nan};
  if (s.dimension != 3 || s.position.empty()) {
    o.crystalline = o.crystalline_core = nan;
    return o;
  }
  double d_mean = 0.0;
  for (double r : s.radius) d_mean += 2.0 * r;
  d_mean /= static_cast<double>(s.radius.size());
  const CrystallineOrder c = crystalline_order(s.position, s.radius);
  o.crystalline = static_cast<double>(c.count) / static_cast<double>(s.position.size());
  const std::vector<std::uint8_t> core = core_grains(s, 2.0 * d_mean);
  o.core = static_cast<std::size_t>(std::count(core.begin(), core.end(), 1));
  o.crystalline_core = c.fraction(core);
  if (!s.cylinder.empty()) {
    const Vec3& cyl = s.cylinder.front();  // (axis x, axis y, radius)
    o.packing = cylinder_packing(s.position, s.radius, cyl.x, cyl.y, cyl.z, bottom_of(s), 2.0 * d_mean);
  }
  return o;
}

}  // namespace tpd::analysis
