// The bed of bench/settled_bed.hpp, relaxed for 500 steps, then timed without damping.
#include "bench/mechanics_bench.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "mechanics/mechanics_system.hpp"
#include "mechanics/contact_graph.hpp"
#include "mechanics/observables.hpp"
#include "bench/settled_bed.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::bench {

using namespace mechanics;

namespace {
// [B] the process's resident set (VmRSS of /proc/self/status); 0 where there is none.
double resident_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      double kib = 0.0;
      status >> kib;
      return 1024.0 * kib;
    }
    status.ignore(1 << 20, '\n');
  }
  return 0.0;
}
}  // namespace

MechanicsBenchRow bench_settled_bed(std::size_t n, double target_particle_steps, int threads) {
  MechanicsSystem s = settled_glass_bed(n);
  s.threads = threads;
  const std::size_t rebuilds_before = s.neighbors.rebuilds();

  MechanicsBenchRow row;
  row.particles = s.particles.size();
  row.steps = std::max<std::size_t>(200, static_cast<std::size_t>(target_particle_steps / row.particles));
  const auto t0 = std::chrono::steady_clock::now();
  advance(s, row.steps);
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.particle_steps_per_second = static_cast<double>(row.steps) * row.particles / row.seconds;
  row.contacts_per_particle = static_cast<double>(build_contact_graph(s).pairs) / row.particles;
  row.bytes_per_particle = static_cast<double>(s.bytes()) / row.particles;
  row.rebuilds = s.neighbors.rebuilds() - rebuilds_before;
  row.resident_bytes_per_particle = resident_bytes() / static_cast<double>(row.particles);
  return row;
}

int run_mechanics_bench(const std::vector<std::size_t>& sizes, double target_particle_steps, int threads) {
  std::printf("# settled hcp bed of glass grains, d = 2 mm, Hertz-Mindlin + Coulomb friction, dt = 1e-7 s, %d thread%s\n",
              threads, threads == 1 ? "" : "s");
  std::printf("%10s %8s %10s %16s %14s %12s %12s %12s %9s\n", "N", "steps", "seconds", "particle-steps/s",
              "ns/part-step", "contacts/N", "bytes/part", "RSS B/part", "rebuilds");
  for (std::size_t n : sizes) {
    const MechanicsBenchRow r = bench_settled_bed(n, target_particle_steps, threads);
    std::printf("%10zu %8zu %10.3f %16.4g %14.1f %12.2f %12.0f %12.0f %9zu\n", r.particles, r.steps, r.seconds,
                r.particle_steps_per_second, 1e9 / r.particle_steps_per_second, r.contacts_per_particle,
                r.bytes_per_particle, r.resident_bytes_per_particle, r.rebuilds);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace tpd::bench

namespace tpd::bench {

int run_scene_bench(std::size_t n, std::size_t steps) {
  std::printf("# %zu grains, %zu steps per timing: mechanics::advance alone vs a contact+friction+gravity scene\n", n, steps);
  std::printf("%8s %18s %18s %8s\n", "round", "stepper alone [s]", "scene stages [s]", "ratio");
  io::Case c = settled_bed_case(n);
  for (int round = 1; round <= 3; ++round) {
    MechanicsSystem alone = settled_glass_bed(n);
    auto t0 = std::chrono::steady_clock::now();
    advance(alone, steps);
    const double t_alone = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    coupling::Scene scene = coupling::build_scene(c);
    advance(scene.mechanics, 500, StepOptions{0.7});  // relaxed as settled_glass_bed relaxes the stepper's bed
    c.stages.front().duration = static_cast<double>(steps) * scene.mechanics.dt;
    t0 = std::chrono::steady_clock::now();
    coupling::run_stages(scene, c, {});
    const double t_scene = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%8d %18.3f %18.3f %8.3f\n", round, t_alone, t_scene, t_scene / t_alone);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace tpd::bench
