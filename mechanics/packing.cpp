// Lattices: hexagonal rows x = (i + (j mod 2)/2) a, y = j a sqrt(3)/2; cubic x = a (i, j, k);
// hcp with layers of hexagonal rows, spacing a sqrt(2/3), offset in the ABAB pattern.
#include "mechanics/packing.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace tpd::mechanics {

std::vector<Vec3> lattice_sites(const LatticeSpec& spec, std::size_t count, std::uint64_t seed,
                                const std::function<bool(const Vec3&)>& accept) {
  const double a = spec.spacing;
  std::vector<Vec3> sites;
  const Vec3& lo = spec.region_min;
  const Vec3& hi = spec.region_max;
  auto inside = [&](const Vec3& x) {
    return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z;
  };
  auto push = [&](const Vec3& x) {
    if (inside(x) && accept(x)) sites.push_back(x);
  };
  if (spec.dimension == 2) {
    const double dy = a * std::sqrt(3.0) / 2.0;
    for (long j = 0; lo.y + j * dy <= hi.y && sites.size() < count; ++j)
      for (long i = 0; lo.x + (i + 0.5 * (j % 2)) * a <= hi.x; ++i)
        push({lo.x + (i + 0.5 * (j % 2)) * a, lo.y + j * dy, 0.0});
  } else if (spec.kind == LatticeKind::cubic) {
    for (long k = 0; lo.z + k * a <= hi.z && sites.size() < count; ++k)
      for (long j = 0; lo.y + j * a <= hi.y; ++j)
        for (long i = 0; lo.x + i * a <= hi.x; ++i) push({lo.x + i * a, lo.y + j * a, lo.z + k * a});
  } else {
    const double dy = a * std::sqrt(3.0) / 2.0, dz = a * std::sqrt(2.0 / 3.0);
    for (long k = 0; lo.z + k * dz <= hi.z && sites.size() < count; ++k) {
      const double ox = (k % 2) * 0.5 * a, oy = (k % 2) * a / (2.0 * std::sqrt(3.0));
      for (long j = 0; lo.y + oy + j * dy <= hi.y; ++j)
        for (long i = 0; lo.x + ox + (i + 0.5 * (j % 2)) * a <= hi.x; ++i)
          push({lo.x + ox + (i + 0.5 * (j % 2)) * a, lo.y + oy + j * dy, lo.z + k * dz});
    }
  }
  if (sites.size() > count) sites.resize(count);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-spec.perturbation, spec.perturbation);
  for (Vec3& x : sites) {
    x.x += u(rng);
    x.y += u(rng);
    if (spec.dimension == 3) x.z += u(rng);
  }
  return sites;
}

std::vector<double> draw_radii(const RadiusSpec& spec, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<double> r(count, 0.5 * spec.mean_diameter);
  if (spec.distribution == RadiusDistribution::uniform) {
    std::uniform_real_distribution<double> u(1.0 - spec.spread, 1.0 + spec.spread);
    for (double& v : r) v *= u(rng);
  } else if (spec.distribution == RadiusDistribution::normal) {
    std::normal_distribution<double> g(1.0, spec.spread);
    for (double& v : r) {
      double f;
      do f = g(rng); while (std::abs(f - 1.0) > 2.0 * spec.spread);
      v *= f;
    }
  }
  return r;
}

}  // namespace tpd::mechanics
