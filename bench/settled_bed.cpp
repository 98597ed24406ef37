// hcp stack: spacing = d, every grain touching its 12 neighbours; gravity compresses the vertical and
// diagonal contacts. A random settled bed has about 6 contacts per grain; this one has 4-8. Built as a case
// (its text below) by the scene builder every run uses, so the benchmarks time the scenes runs have.
#include "bench/settled_bed.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <sstream>

#include "coupling/scene.hpp"
#include "mechanics/packing.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::bench {

using namespace mechanics;

io::Case settled_bed_case(std::size_t n) {
  const double d = 2e-3;                                                     // [m]
  const double side = d * std::ceil(std::cbrt(static_cast<double>(n))) + d;  // [m] box edge
  std::ostringstream t;
  t.precision(17);
  t << "name = \"bench_settled_bed\"\ndimension = 3\neffects = [\"contact\", \"friction\", \"gravity\"]\n"
    << "[contact]\nrestitution = 0.5\ntime_step = 1.0e-7\nskin = " << 0.1 * d << "\n"
    << "[particles]\nmaterial = \"glass\"\ncount = " << n << "\ndiameter = " << d << "\n"
    << "[particles.lattice]\ntype = \"hcp\"\nspacing = " << d << "\nregion_min = [" << 0.5 * d << ", " << 0.5 * d << ", "
    << 0.5 * d << "]\nregion_max = [" << side - 0.5 * d << ", " << side - 0.5 * d << ", 1000.0]\n";
  const char* walls[][3] = {{"bottom", "[0.0, 0.0, 0.0]", "[0.0, 0.0, 1.0]"}, {"x0", "[0.0, 0.0, 0.0]", "[1.0, 0.0, 0.0]"},
                            {"x1", "", "[-1.0, 0.0, 0.0]"},                    {"y0", "[0.0, 0.0, 0.0]", "[0.0, 1.0, 0.0]"},
                            {"y1", "", "[0.0, -1.0, 0.0]"}};
  for (const auto& w : walls) {
    t << "[[walls]]\nname = \"" << w[0] << "\"\npoint = ";
    if (w[1][0]) t << w[1];
    else if (w[0][0] == 'x') t << "[" << side << ", 0.0, 0.0]";
    else t << "[0.0, " << side << ", 0.0]";
    t << "\nnormal = " << w[2] << "\nmaterial = \"glass\"\n";
  }
  t << "[[stages]]\nname = \"run\"\ntype = \"run\"\nduration = 1.0e-5\n";
  return io::parse_case(t.str(), "<tpd bench: settled glass bed of " + std::to_string(n) + " grains>", {});
}

MechanicsSystem settled_glass_bed(std::size_t n, std::size_t relax_steps) {
  MechanicsSystem s = coupling::build_scene(settled_bed_case(n)).mechanics;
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
