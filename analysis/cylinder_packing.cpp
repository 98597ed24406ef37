// Packing fractions of a bed in a cylinder; see cylinder_packing.hpp.
#include "analysis/cylinder_packing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace tpd::analysis {
namespace {

constexpr double pi = std::numbers::pi;

// Area of the intersection of discs of radii a and b whose centres are d apart [m^2].
double disc_overlap(double a, double b, double d) {
  if (a <= 0.0 || b <= 0.0 || d >= a + b) return 0.0;
  if (d <= std::abs(a - b)) return pi * std::pow(std::min(a, b), 2);
  const double ca = std::clamp((d * d + a * a - b * b) / (2.0 * d * a), -1.0, 1.0);
  const double cb = std::clamp((d * d + b * b - a * a) / (2.0 * d * b), -1.0, 1.0);
  const double k = (-d + a + b) * (d + a - b) * (d - a + b) * (d + a + b);
  return a * a * std::acos(ca) + b * b * std::acos(cb) - 0.5 * std::sqrt(std::max(0.0, k));
}

// Volume of the slab z in [lo, hi] (relative to the centre, within [-r, r]) of a sphere of radius r.
double slab_volume(double r, double lo, double hi) {
  auto below = [r](double z) { return pi * (r * r * z - z * z * z / 3.0 + 2.0 * r * r * r / 3.0); };  // z in [-r, r]
  return below(std::clamp(hi, -r, r)) - below(std::clamp(lo, -r, r));
}

// 16-point Gauss-Legendre nodes and weights on [-1, 1] (positive half).
constexpr std::array<double, 8> gl_x = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                                        0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
constexpr std::array<double, 8> gl_w = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                                        0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};

}  // namespace

double sphere_volume_in_cylinder(double d, double zc, double r, double R, double z_lo, double z_hi) {
  const double lo = std::max(z_lo - zc, -r), hi = std::min(z_hi - zc, r);
  if (hi <= lo || d >= R + r) return 0.0;
  if (d + r <= R) return slab_volume(r, lo, hi);
  // Slices at z = r sin(t): disc radius r cos(t), dz = r cos(t) dt; smooth in t.
  const double t_lo = std::asin(lo / r), t_hi = std::asin(hi / r);
  const double mid = 0.5 * (t_hi + t_lo), half = 0.5 * (t_hi - t_lo);
  double v = 0.0;
  for (std::size_t k = 0; k < gl_x.size(); ++k)
    for (double sign : {-1.0, 1.0}) {
      const double t = mid + sign * half * gl_x[k];
      const double rho = r * std::cos(t);
      v += gl_w[k] * disc_overlap(rho, R, d) * rho;
    }
  return v * half;
}

CylinderPacking cylinder_packing(const std::vector<mechanics::Vec3>& positions, const std::vector<double>& radii,
                                 double axis_x, double axis_y, double radius, double bottom_z, double gap) {
  CylinderPacking p;
  if (positions.empty()) return p;
  double solid = 0.0, mean_z = 0.0, mean_volume = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    solid += 4.0 / 3.0 * pi * std::pow(radii[i], 3);
    mean_z += positions[i].z - bottom_z;
  }
  const double n = static_cast<double>(positions.size());
  mean_volume = solid / n;
  p.bed_height = 2.0 * mean_z / n;
  p.phi_bed = solid / (pi * radius * radius * p.bed_height);
  const double R = radius - gap, z_lo = bottom_z + gap, z_hi = bottom_z + p.bed_height - gap;
  if (R <= 0.0 || z_hi <= z_lo) return p;
  const double top = bottom_z + p.bed_height;  // [m]
  double inside = 0.0, ring = 0.0, layer_top = 0.0, layer_bottom = 0.0;  // [m^3] of grains
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const double d = std::hypot(positions[i].x - axis_x, positions[i].y - axis_y), z = positions[i].z, r = radii[i];
    inside += sphere_volume_in_cylinder(d, z, r, R, z_lo, z_hi);
    ring += sphere_volume_in_cylinder(d, z, r, radius, bottom_z, z_hi) - sphere_volume_in_cylinder(d, z, r, R, bottom_z, z_hi);
    layer_top += sphere_volume_in_cylinder(d, z, r, radius, z_hi, top);
    layer_bottom += sphere_volume_in_cylinder(d, z, r, R, bottom_z, z_lo);
  }
  p.phi_core = inside / (pi * R * R * (z_hi - z_lo));
  p.core_grains = inside / mean_volume;
  p.phi_ring = ring / (pi * (radius * radius - R * R) * (z_hi - bottom_z));
  p.phi_top = layer_top / (pi * radius * radius * (top - z_hi));
  p.phi_bottom = layer_bottom / (pi * R * R * (z_lo - bottom_z));
  return p;
}

}  // namespace tpd::analysis
