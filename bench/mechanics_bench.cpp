// The bed: a monodisperse hcp stack (spacing = d, every grain touching its 12 neighbours) in a square
// box of rigid walls under gravity, relaxed for 500 steps with local damping, then timed. A random
// settled bed has about 6 contacts per grain; this one has up to 12, so the figure is conservative.
#include "bench/mechanics_bench.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "mechanics/mechanics_system.hpp"
#include "mechanics/observables.hpp"
#include "mechanics/packing.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::bench {

using namespace mechanics;

MechanicsBenchRow bench_settled_bed(std::size_t n, double target_particle_steps) {
  const Material glass = builtin_materials().at("glass");
  const double d = 2e-3;  // [m]
  ForceModel model{3, true, true};
  MechanicsSystem s(model, 0.1 * d);
  const double side = d * std::ceil(std::cbrt(static_cast<double>(n)) * 1.0) + d;  // [m] box edge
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
  advance(s, 500, StepOptions{0.7});
  const std::size_t rebuilds_before = s.neighbors.rebuilds();

  MechanicsBenchRow row;
  row.particles = s.particles.size();
  row.steps = std::max<std::size_t>(200, static_cast<std::size_t>(target_particle_steps / row.particles));
  const auto t0 = std::chrono::steady_clock::now();
  advance(s, row.steps);
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.particle_steps_per_second = static_cast<double>(row.steps) * row.particles / row.seconds;
  const ContactCounts counts = count_contacts(collect_contacts(s), row.particles);
  row.contacts_per_particle = static_cast<double>(counts.particle_pairs) / row.particles;
  row.bytes_per_particle = static_cast<double>(s.bytes()) / row.particles;
  row.rebuilds = s.neighbors.rebuilds() - rebuilds_before;
  return row;
}

int run_mechanics_bench(const std::vector<std::size_t>& sizes, double target_particle_steps) {
  std::printf("# settled hcp bed of glass grains, d = 2 mm, Hertz-Mindlin + Coulomb friction, dt = 1e-7 s, 1 core\n");
  std::printf("%10s %8s %10s %16s %14s %14s %12s %9s\n", "N", "steps", "seconds", "particle-steps/s",
              "ns/part-step", "contacts/N", "bytes/part", "rebuilds");
  for (std::size_t n : sizes) {
    const MechanicsBenchRow r = bench_settled_bed(n, target_particle_steps);
    std::printf("%10zu %8zu %10.3f %16.4g %14.1f %14.2f %12.0f %9zu\n", r.particles, r.steps, r.seconds,
                r.particle_steps_per_second, 1e9 / r.particle_steps_per_second, r.contacts_per_particle,
                r.bytes_per_particle, r.rebuilds);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace tpd::bench
