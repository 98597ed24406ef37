// hcp stack: spacing = d, every grain touching its 12 neighbours; gravity compresses the vertical and
// diagonal contacts. A random settled bed has about 6 contacts per grain; this one has 4-8.
#include "bench/settled_bed.hpp"

#include <cmath>
#include <random>
#include <vector>

#include "mechanics/packing.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::bench {

using namespace mechanics;

MechanicsSystem settled_glass_bed(std::size_t n, std::size_t relax_steps) {
  const Material glass = builtin_materials().at("glass");
  const double d = 2e-3;  // [m]
  MechanicsSystem s(ForceModel{3, true, true}, 0.1 * d);
  const double side = d * std::ceil(std::cbrt(static_cast<double>(n))) + d;  // [m] box edge
  LatticeSpec lat;
  lat.kind = LatticeKind::hcp;
  lat.dimension = 3;
  lat.spacing = d;
  lat.region_min = {0.5 * d, 0.5 * d, 0.5 * d};
  lat.region_max = {side - 0.5 * d, side - 0.5 * d, 1e3};
  for (const Vec3& x : lattice_sites(lat, n, 1, [](const Vec3&) { return true; }))
    s.particles.add(x, 0.5 * d, glass.density, 0);
  const PairLaw law = combine(&glass, &glass, 0.5, glass.friction);
  s.laws = ContactTable(2, {law, law, law, law});
  auto plane = [&](const char* name, Vec3 point, Vec3 normal) {
    PlaneWall w;
    w.name = name;
    w.point = point;
    w.normal = normal;
    w.law_index = 1;
    s.walls.planes.push_back(w);
  };
  plane("bottom", {0, 0, 0}, {0, 0, 1});
  plane("x0", {0, 0, 0}, {1, 0, 0});
  plane("x1", {side, 0, 0}, {-1, 0, 0});
  plane("y0", {0, 0, 0}, {0, 1, 0});
  plane("y1", {0, side, 0}, {0, -1, 0});
  s.gravity = {0, 0, -9.81};
  s.dt = 1e-7;
  advance(s, relax_steps, StepOptions{0.7});
  return s;
}

std::size_t add_fines(MechanicsSystem& s, std::size_t count, double r_fine, unsigned seed) {
  const Material glass = builtin_materials().at("glass");
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const std::size_t coarse = s.particles.size();
  // Who can touch whom: the neighbour list (pairs within 2 r + skin), both directions.
  std::vector<std::vector<std::uint32_t>> near(coarse);
  const NeighborList& nl = s.neighbors;
  for (std::uint32_t i = 0; i < coarse; ++i)
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      near[i].push_back(nl.partner[k]);
      near[nl.partner[k]].push_back(i);
    }
  std::size_t placed = 0;
  for (std::size_t attempt = 0; attempt < 20 * count && placed < count; ++attempt) {
    const std::size_t i = rng() % coarse;
    Vec3 u{g(rng), g(rng), g(rng)};
    u *= 1.0 / norm(u);
    const Vec3 x = s.particles.position[i] + (s.particles.radius[i] + 0.99 * r_fine) * u;
    bool free = true;  // it must touch nothing but grain i, and no wall
    for (std::uint32_t j : near[i])
      if (norm(s.particles.position[j] - x) < s.particles.radius[j] + r_fine) free = false;
    for (const PlaneWall& w : s.walls.planes)
      if (dot(x - w.point, w.normal) < r_fine) free = false;
    if (!free) continue;
    s.particles.add(x, r_fine, glass.density, 0);
    ++placed;
  }
  s.forces_valid = false;
  advance(s, 0);  // rebuild the contact list with the fines
  return placed;
}

}  // namespace tpd::bench
