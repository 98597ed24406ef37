// The bed of bench/settled_bed.hpp, relaxed for 500 steps, then timed without damping.
#include "bench/mechanics_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <random>
#include <string>

#include "mechanics/mechanics_system.hpp"
#include "mechanics/contact_graph.hpp"
#include "mechanics/observables.hpp"
#include "bench/settled_bed.hpp"
#include "bench/tiled_bed.hpp"
#include "io/frames_reader.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "mechanics/verlet_stepper.hpp"
#include "mechanics/contact_forces.hpp"
#include "mechanics/spatial_sort.hpp"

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

MechanicsBenchRow bench_bed(const MechanicsSystem& start, double target_particle_steps, int threads, std::size_t steps) {
  MechanicsBenchRow row;
  row.particles = start.particles.size();
  const double per_run = static_cast<double>(steps) * static_cast<double>(row.particles);
  row.runs = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(target_particle_steps / per_run)));
  row.steps = steps;
  const ContactGraph& g = build_contact_graph(start);
  row.contacts_per_particle = static_cast<double>(g.pairs) / row.particles;
  row.wall_contacts_per_particle = static_cast<double>(g.i.size() - g.pairs) / row.particles;
  for (std::size_t run = 0; run < row.runs; ++run) {
    MechanicsSystem s = start;  // every run from the same state: each N sees the same drift
    s.threads = threads;
    const std::size_t rebuilds_before = s.neighbors.rebuilds();
    const auto t0 = std::chrono::steady_clock::now();
    advance(s, steps);
    row.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row.rebuilds += s.neighbors.rebuilds() - rebuilds_before;
    row.bytes_per_particle = static_cast<double>(s.bytes()) / row.particles;
    if (run + 1 == row.runs) {
      const ContactGraph& end = build_contact_graph(s);
      row.coordination_end = static_cast<double>(2 * end.pairs + (end.i.size() - end.pairs)) / row.particles;
    }
  }
  row.particle_steps_per_second = per_run * static_cast<double>(row.runs) / row.seconds;
  row.resident_bytes_per_particle = resident_bytes() / static_cast<double>(row.particles);
  return row;
}

MechanicsBenchRow bench_settled_bed(std::size_t n, double target_particle_steps, int threads) {
  const MechanicsSystem s = settled_glass_bed(n);
  return bench_bed(s, target_particle_steps, threads,
                   std::max<std::size_t>(200, static_cast<std::size_t>(target_particle_steps / static_cast<double>(n))));
}

namespace {
// The bed in the memory order asked for: as built, shuffled (no relation to space, as a bed poured from
// random insertions and mixed has after a while), or shuffled and then sorted (mechanics/spatial_sort.hpp).
MechanicsSystem in_order(MechanicsSystem s, const std::string& order) {
  if (order == "built") return s;
  std::vector<std::uint32_t> shuffle(s.particles.size());
  std::iota(shuffle.begin(), shuffle.end(), 0u);
  std::shuffle(shuffle.begin(), shuffle.end(), std::mt19937(2007));
  apply_order(s, shuffle);
  if (order == "sorted") sort_spatially(s);
  compute_forces(s);
  return s;
}
}  // namespace

int run_mechanics_bench(const std::vector<std::size_t>& sizes, double target_particle_steps, int threads,
                        const std::string& bed_frames, const std::string& order, std::size_t tiled_steps) {
  std::size_t block = 0;
  if (!bed_frames.empty()) {
    block = io::read_frame(bed_frames, -1).position.size();
    for (std::size_t n : sizes)
      if (block == 0 || n % block != 0) {
        std::fprintf(stderr, "tpd bench mechanics: --sizes %zu is not a multiple of the %zu grains of the block in %s\n", n,
                     block, bed_frames.c_str());
        return 2;
      }
    std::printf("# poured bed of glass grains (%s, %zu grains) mirrored into blocks, d = 2 mm, Hertz-Mindlin + "
                "Coulomb friction, dt = 1e-7 s, %d thread%s, grains in %s order\n",
                bed_frames.c_str(), block, threads, threads == 1 ? "" : "s", order.c_str());
  } else {
    std::printf("# settled hcp bed of glass grains, d = 2 mm, Hertz-Mindlin + Coulomb friction, dt = 1e-7 s, %d thread%s, "
                "grains in %s order\n",
                threads, threads == 1 ? "" : "s", order.c_str());
  }
  std::printf("%10s %6s %8s %10s %16s %14s %12s %10s %8s %8s %12s %12s %9s\n", "N", "runs", "steps", "seconds",
              "particle-steps/s", "ns/part-step", "pairs/N", "walls/N", "Z", "Z end", "bytes/part", "RSS B/part", "rebuilds");
  for (std::size_t n : sizes) {
    const MechanicsBenchRow r =
        block ? bench_bed(in_order(tiled_bed(bed_frames, n / block), order), target_particle_steps, threads, tiled_steps)
              : bench_bed(in_order(settled_glass_bed(n), order), target_particle_steps, threads,
                          std::max<std::size_t>(200, static_cast<std::size_t>(target_particle_steps / static_cast<double>(n))));
    std::printf("%10zu %6zu %8zu %10.3f %16.4g %14.1f %12.3f %10.3f %8.3f %8.3f %12.0f %12.0f %9zu\n", r.particles, r.runs,
                r.steps, r.seconds, r.particle_steps_per_second, 1e9 / r.particle_steps_per_second, r.contacts_per_particle,
                r.wall_contacts_per_particle, 2.0 * r.contacts_per_particle + r.wall_contacts_per_particle,
                r.coordination_end, r.bytes_per_particle, r.resident_bytes_per_particle, r.rebuilds);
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
