// Initial packings: sites of a perturbed lattice (hexagonal in 2D; simple cubic or hcp in 3D) inside
// a box region, filled bottom-up, and polydisperse radii drawn from a seeded distribution.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mechanics/vec3.hpp"

namespace tpd::mechanics {

enum class LatticeKind { hexagonal, cubic, hcp };
enum class RadiusDistribution { monodisperse, uniform, normal };

struct LatticeSpec {
  LatticeKind kind = LatticeKind::hexagonal;
  double spacing = 0.0;       // [m] nearest-neighbour distance of the lattice
  Vec3 region_min, region_max;  // [m] box the sites must lie in (site centres)
  double perturbation = 0.0;  // [m] each coordinate moved by a uniform amount in [-p, p]
  int dimension = 3;          // 2: sites in the plane z = 0, "up" is +y; 3: "up" is +z
};

struct RadiusSpec {
  RadiusDistribution distribution = RadiusDistribution::monodisperse;
  double mean_diameter = 0.0;  // [m]
  double spread = 0.0;  // [-] uniform: half-width relative to the mean; normal: sigma relative, cut at 2 sigma
};

// Lattice sites inside the region that pass `accept`, lowest first, at most `count` of them.
std::vector<Vec3> lattice_sites(const LatticeSpec& spec, std::size_t count, std::uint64_t seed,
                                const std::function<bool(const Vec3&)>& accept);

std::vector<double> draw_radii(const RadiusSpec& spec, std::size_t count, std::uint64_t seed);  // [m]

}  // namespace tpd::mechanics
