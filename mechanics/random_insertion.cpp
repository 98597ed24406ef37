// Random sequential insertion (mechanics/random_insertion.hpp) with a cell grid of edge >= 2 r_max, so a
// trial centre is tested against the grains of its own and the adjacent cells only.
#include "mechanics/random_insertion.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace tpd::mechanics {

std::vector<Vec3> random_insertion(const InsertionSpec& spec, const std::vector<double>& radii, std::uint64_t seed,
                                   const std::function<bool(const Vec3&, double)>& accept) {
  std::vector<Vec3> placed;
  if (radii.empty()) return placed;
  const double r_max = *std::max_element(radii.begin(), radii.end());
  const Vec3 lo = spec.region_min, extent = spec.region_max - spec.region_min;
  double h = 2.0 * r_max;  // [m] cell edge
  auto cells_along = [&](double e) { return std::max<long>(1, static_cast<long>(std::ceil(std::min(e / h, 1e9)))); };
  long nx = cells_along(extent.x), ny = cells_along(extent.y), nz = spec.dimension == 2 ? 1 : cells_along(extent.z);
  while (static_cast<double>(nx) * ny * nz > 8.0 * static_cast<double>(radii.size()) + 64.0) {
    h *= 1.5;
    nx = cells_along(extent.x), ny = cells_along(extent.y), nz = spec.dimension == 2 ? 1 : cells_along(extent.z);
  }
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(nx * ny * nz));
  auto cell = [&](double v, double l, long count) {
    return static_cast<long>(std::clamp((v - l) / h, 0.0, static_cast<double>(count - 1)));
  };
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };  // [0, 1)
  std::vector<double> placed_radius;
  for (const double r : radii) {
    bool found = false;
    for (std::uint64_t attempt = 0; attempt < spec.max_attempts && !found; ++attempt) {
      Vec3 x{lo.x + uniform() * extent.x, lo.y + uniform() * extent.y, lo.z + uniform() * extent.z};
      if (spec.dimension == 2) x.z = 0.0;
      if (!accept(x, r)) continue;
      const long cx = cell(x.x, lo.x, nx), cy = cell(x.y, lo.y, ny), cz = spec.dimension == 2 ? 0 : cell(x.z, lo.z, nz);
      bool free = true;
      for (long dz = -1; dz <= 1 && free; ++dz)
        for (long dy = -1; dy <= 1 && free; ++dy)
          for (long dx = -1; dx <= 1 && free; ++dx) {
            const long a = cx + dx, b = cy + dy, c = cz + dz;
            if (a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz) continue;
            for (std::uint32_t j : grid[static_cast<std::size_t>((c * ny + b) * nx + a)]) {
              const Vec3 d = x - placed[j];
              const double reach = r + placed_radius[j];
              if (dot(d, d) < reach * reach) {
                free = false;
                break;
              }
            }
          }
      if (!free) continue;
      grid[static_cast<std::size_t>((cz * ny + cy) * nx + cx)].push_back(static_cast<std::uint32_t>(placed.size()));
      placed.push_back(x);
      placed_radius.push_back(r);
      found = true;
    }
    if (!found) break;
  }
  return placed;
}

}  // namespace tpd::mechanics
