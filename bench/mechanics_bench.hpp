// `tpd bench mechanics`: particle-steps per second and bytes per particle of the Hertz-Mindlin DEM
// with friction on a settled 3D bed of glass grains (d = 2 mm, Table I glass, dt = 1e-7 s), the scene
// of the LIGGGHTS reference figure, at several N.
#pragma once
#include <cstddef>
#include <vector>

namespace tpd::bench {

struct MechanicsBenchRow {
  std::size_t particles = 0;
  std::size_t steps = 0;
  double seconds = 0.0;
  double particle_steps_per_second = 0.0;
  double contacts_per_particle = 0.0;  // particle-particle contacts (each counted once) / N
  double bytes_per_particle = 0.0;
  std::size_t rebuilds = 0;
  double resident_bytes_per_particle = 0.0;  // the process's resident memory now / N (every size built so far included)
};

MechanicsBenchRow bench_settled_bed(std::size_t particles, double target_particle_steps, int threads = 1);
int run_mechanics_bench(const std::vector<std::size_t>& sizes, double target_particle_steps, int threads = 1);

}  // namespace tpd::bench

namespace tpd::bench {
// `tpd bench scene`: the same settled bed advanced by the mechanics stepper alone and as a scene with
// no thermal effect through the stage runner; both timed three times, alternating.
int run_scene_bench(std::size_t particles, std::size_t steps);
}  // namespace tpd::bench
