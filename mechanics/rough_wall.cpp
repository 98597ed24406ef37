// Random sequential adsorption of a glued layer (mechanics/rough_wall.hpp): trial centres on the patch at
// one radius from the wall, tested against the layer through a hashed cell grid of edge 2 r_max.
#include "mechanics/rough_wall.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <tuple>

namespace tpd::mechanics {
namespace {

// Two unit tangents of a plane with unit normal n.
std::pair<Vec3, Vec3> tangents(const Vec3& n) {
  const Vec3 helper = std::abs(n.z) < 0.9 ? Vec3{0.0, 0.0, 1.0} : Vec3{1.0, 0.0, 0.0};
  Vec3 t1 = cross(n, helper);
  t1 = (1.0 / norm(t1)) * t1;
  return {t1, cross(n, t1)};
}

// The patch's extent in the plane's tangent coordinates: the box's corners projected.
struct PlaneFrame {
  Vec3 t1, t2;
  double a0 = 0, a1 = 0, b0 = 0, b1 = 0;  // [m]
};

PlaneFrame plane_frame(const GluePatch& p) {
  PlaneFrame f;
  std::tie(f.t1, f.t2) = tangents(p.normal);
  f.a0 = f.b0 = std::numeric_limits<double>::max();
  f.a1 = f.b1 = -f.a0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 c{(k & 1) ? p.hi.x : p.lo.x, (k & 2) ? p.hi.y : p.lo.y, (k & 4) ? p.hi.z : p.lo.z};
    const double a = dot(c - p.point, f.t1), b = dot(c - p.point, f.t2);
    f.a0 = std::min(f.a0, a), f.a1 = std::max(f.a1, a);
    f.b0 = std::min(f.b0, b), f.b1 = std::max(f.b1, b);
  }
  return f;
}

}  // namespace

double GluePatch::area() const {
  if (kind == Kind::cylinder) return 2.0 * std::numbers::pi * radius * std::max(0.0, z_max - z_min);
  const PlaneFrame f = plane_frame(*this);
  return (f.a1 - f.a0) * (f.b1 - f.b0);
}

LayerIndex::LayerIndex(const GluedLayer& layer, double r_max) : layer_(layer), cell_(2.0 * r_max) {
  for (std::uint32_t k = 0; k < layer.position.size(); ++k) add(k);
}

std::uint64_t LayerIndex::key(long a, long b, long c) {
  // 21 bits per axis (cells wrap beyond 2^21: still correct, the distance test decides).
  const auto u = [](long v) { return static_cast<std::uint64_t>(v) & 0x1fffffULL; };
  return (u(a) << 42) | (u(b) << 21) | u(c);
}

long LayerIndex::cell(double v) const {
  const double c = std::floor(v / cell_);  // clamped: a huge or non-finite coordinate must not overflow
  return std::isfinite(c) ? static_cast<long>(std::clamp(c, -1e15, 1e15)) : 0;
}

void LayerIndex::add(std::uint32_t k) {
  const Vec3& x = layer_.position[k];
  cells_[key(cell(x.x), cell(x.y), cell(x.z))].push_back(k);
}

bool LayerIndex::overlaps(const Vec3& x, double r) const {
  const long cx = cell(x.x), cy = cell(x.y), cz = cell(x.z);
  for (long dz = -1; dz <= 1; ++dz)
    for (long dy = -1; dy <= 1; ++dy)
      for (long dx = -1; dx <= 1; ++dx) {
        const auto it = cells_.find(key(cx + dx, cy + dy, cz + dz));
        if (it == cells_.end()) continue;
        for (std::uint32_t k : it->second) {
          const Vec3 d = x - layer_.position[k];
          const double reach = r + layer_.radius[k];
          if (dot(d, d) < reach * reach) return true;
        }
      }
  return false;
}

void glue_layer(const GluePatch& patch, std::uint32_t wall, const std::function<double(std::size_t)>& radius,
                double r_max, std::uint64_t seed, const std::function<bool(const Vec3&, double)>& accept,
                GluedLayer& layer, std::uint64_t misses) {
  double reach = r_max;  // [m] the largest radius of the layer so far and of this wall's draws
  for (double r : layer.radius) reach = std::max(reach, r);
  LayerIndex index(layer, reach);
  std::mt19937_64 rng(seed ^ 0x5851f42d4c957f2dULL);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };  // [0, 1)
  const PlaneFrame f = patch.kind == GluePatch::Kind::plane ? plane_frame(patch) : PlaneFrame{};
  std::size_t drawn = 0;
  for (std::uint64_t miss = 0; miss < misses;) {
    const double r = radius(drawn);
    Vec3 x;
    if (patch.kind == GluePatch::Kind::plane) {
      const double a = f.a0 + uniform() * (f.a1 - f.a0), b = f.b0 + uniform() * (f.b1 - f.b0);
      x = patch.point + a * f.t1 + b * f.t2 + r * patch.normal;
    } else {
      const double phi = 2.0 * std::numbers::pi * uniform(), z = patch.z_min + uniform() * (patch.z_max - patch.z_min);
      const double rho = patch.radius - r;  // [m] touching the cylinder from inside
      x = {patch.axis_x + rho * std::cos(phi), patch.axis_y + rho * std::sin(phi), z};
    }
    if (!accept(x, r) || index.overlaps(x, r)) {
      ++miss;
      continue;
    }
    miss = 0;
    ++drawn;
    layer.position.push_back(x);
    layer.radius.push_back(r);
    layer.wall.push_back(wall);
    index.add(static_cast<std::uint32_t>(layer.position.size() - 1));
  }
}

}  // namespace tpd::mechanics
