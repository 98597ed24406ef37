// `tpd bench mechanics`: particle-steps per second and bytes per particle of the Hertz-Mindlin DEM
// with friction on a settled 3D bed of glass grains (d = 2 mm, Table I glass, dt = 1e-7 s) at several N:
// the hcp stack of settled_bed.hpp, or (--bed) the poured block of bench/tiled_bed.hpp mirrored to size.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "mechanics/mechanics_system.hpp"

namespace tpd::bench {

struct MechanicsBenchRow {
  std::size_t particles = 0;
  std::size_t runs = 0;   // timed runs, each from the same start
  std::size_t steps = 0;  // steps per run
  double seconds = 0.0;
  double particle_steps_per_second = 0.0;
  double contacts_per_particle = 0.0;  // particle-particle contacts (each counted once) / N, at the start
  double wall_contacts_per_particle = 0.0;  // grain-wall contacts / N, at the start
  double coordination_end = 0.0;  // contacts per grain (pairs twice) at the end of the last run
  double bytes_per_particle = 0.0;
  std::size_t rebuilds = 0;
  double resident_bytes_per_particle = 0.0;  // the process's resident memory now / N (every size built so far included)
};

MechanicsBenchRow bench_settled_bed(std::size_t particles, double target_particle_steps, int threads = 1);
// Times runs of `steps` steps, each from `start` (its forces computed), until target_particle_steps are done.
MechanicsBenchRow bench_bed(const mechanics::MechanicsSystem& start, double target_particle_steps, int threads,
                            std::size_t steps);
// bed_frames empty: the hcp stacks of settled_bed.hpp; else the mirror-tiled block of its last frame
// (bench/tiled_bed.hpp), each size a multiple of the block's grains. order: "built", "shuffled" or "sorted"
// (shuffled, then mechanics/spatial_sort.hpp). The tiled beds are timed in runs of tiled_steps steps, each
// from the tiled state, as often as the target asks: the mirror planes are frictionless for the mirrored
// pairs (they cannot slip against each other), so the bed may rearrange there over time, and every N is
// timed over the same stretch of that.
int run_mechanics_bench(const std::vector<std::size_t>& sizes, double target_particle_steps, int threads = 1,
                        const std::string& bed_frames = "", const std::string& order = "built",
                        std::size_t tiled_steps = 200);

}  // namespace tpd::bench

namespace tpd::bench {
// `tpd bench scene`: the same settled bed advanced by the mechanics stepper alone and as a scene with
// no thermal effect through the stage runner; both timed three times, alternating.
int run_scene_bench(std::size_t particles, std::size_t steps);
}  // namespace tpd::bench
