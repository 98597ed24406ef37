// Packing fractions in a cylinder (analysis/cylinder_packing.hpp): the part of a sphere inside a measuring
// cylinder, exact where it is a slab of the sphere and against Monte Carlo (2e6 seeded points, within
// 4 sigma) where the cylinder's side cuts it; a simple cubic lattice in a wide cylinder has phi_core = pi/6
// (within 1 %), and phi_bed follows from the bed's height H = 2 <z>. The regions (core, ring, top and
// bottom layers) split the cylinder below H: their volumes times their fractions add up to the grains'
// volume below H (1e-12); the bottom layer (whole lattice layers) reads pi/6 within 3 % and the ring, at
// the ragged edge, less than the core.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "analysis/cylinder_packing.hpp"

namespace tpd::test {
namespace {

using analysis::sphere_volume_in_cylinder;
constexpr double pi = std::numbers::pi;

TEST(CylinderPacking, SlabsOfASphereAreExact) {
  const double r = 1.5e-3, V = 4.0 / 3.0 * pi * r * r * r;
  EXPECT_NEAR(sphere_volume_in_cylinder(0.0, 0.0, r, 1.0, -1.0, 1.0), V, 1e-12 * V);           // inside
  EXPECT_NEAR(sphere_volume_in_cylinder(0.0, 0.0, r, 1.0, 0.0, 1.0), 0.5 * V, 1e-12 * V);      // cut at its centre
  EXPECT_NEAR(sphere_volume_in_cylinder(0.0, 0.0, r, 1.0, 0.5 * r, 1.0), 5.0 / 32.0 * V, 1e-12 * V);  // cap h = r/2
  EXPECT_EQ(sphere_volume_in_cylinder(0.0, 0.0, r, 1.0, 2.0 * r, 1.0), 0.0);                   // below the slab
  EXPECT_EQ(sphere_volume_in_cylinder(1.0 + 2.0 * r, 0.0, r, 1.0, -1.0, 1.0), 0.0);            // outside radially
  // Centred on the side of a cylinder 100 times wider: half, up to the side's curvature (r / R).
  EXPECT_NEAR(sphere_volume_in_cylinder(100.0 * r, 0.0, r, 100.0 * r, -1.0, 1.0), 0.5 * V, 0.01 * V);
}

TEST(CylinderPacking, SideCutAgainstMonteCarlo) {
  const double r = 1.0, R = 2.5, d = R - 0.3 * r, zc = 0.2, z_lo = 0.0, z_hi = 10.0;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-r, r);
  const long n = 2000000;
  long hits = 0;
  for (long k = 0; k < n; ++k) {
    const double x = u(rng), y = u(rng), z = u(rng);
    if (x * x + y * y + z * z > r * r) continue;
    const double px = d + x, pz = zc + z;
    if (px * px + y * y < R * R && pz >= z_lo && pz <= z_hi) ++hits;
  }
  const double box = 8.0 * r * r * r, p = static_cast<double>(hits) / n;
  const double mc = p * box, sigma = std::sqrt(p * (1.0 - p) / n) * box;
  EXPECT_NEAR(sphere_volume_in_cylinder(d, zc, r, R, z_lo, z_hi), mc, 4.0 * sigma);
}

TEST(CylinderPacking, SimpleCubicLatticeHasPiOverSix) {
  const double r = 0.5e-3, a = 2.0 * r;  // touching spheres on a cubic lattice of spacing a
  std::vector<mechanics::Vec3> x;
  std::vector<double> radii;
  const double R = 30.0 * a;
  for (int i = -30; i <= 30; ++i)
    for (int j = -30; j <= 30; ++j)
      for (int k = 0; k < 40; ++k) {
        const mechanics::Vec3 p{i * a, j * a, r + k * a};
        if (std::hypot(p.x, p.y) > R - r) continue;
        x.push_back(p);
        radii.push_back(r);
      }
  const analysis::CylinderPacking p = analysis::cylinder_packing(x, radii, 0.0, 0.0, R, 0.0, 3.0 * a);
  EXPECT_NEAR(p.bed_height, 40.0 * a, 1e-9);  // 2 <z> = 2 (r + 19.5 a) = 40 a
  EXPECT_NEAR(p.phi_core, pi / 6.0, 0.01 * pi / 6.0);
  EXPECT_LT(p.phi_bed, pi / 6.0);  // the ragged edge at the side wall is empty space
  EXPECT_GT(p.phi_bed, 0.9 * pi / 6.0);
  // The four regions partition the cylinder from the bottom to H.
  const double gap = 3.0 * a, H = p.bed_height, Rc = R - gap;
  double below_h = 0.0;  // [m^3] of grains between the bottom and H
  for (std::size_t i = 0; i < x.size(); ++i)
    below_h += sphere_volume_in_cylinder(std::hypot(x[i].x, x[i].y), x[i].z, radii[i], R, 0.0, H);
  const double sum = p.phi_core * pi * Rc * Rc * (H - 2 * gap) + p.phi_ring * pi * (R * R - Rc * Rc) * (H - gap) +
                     p.phi_top * pi * R * R * gap + p.phi_bottom * pi * Rc * Rc * gap;
  EXPECT_NEAR(sum, below_h, 1e-12 * below_h);
  EXPECT_NEAR(p.phi_bottom, pi / 6.0, 0.03 * pi / 6.0);
  EXPECT_LT(p.phi_ring, p.phi_core);  // the ragged edge again
  EXPECT_GT(p.phi_top, 0.0);
}

}  // namespace
}  // namespace tpd::test
