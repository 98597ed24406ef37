// Stage loop: steps advance in chunks that end on the next sample, frame, or check of the
// kinetic energy (every 100 steps), so output never costs more than one O(N) pass per check.
#include "coupling/stages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coupling/interrupt.hpp"
#include "mechanics/observables.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::coupling {

using namespace mechanics;

void apply_wall_changes(MechanicsSystem& s, const std::vector<io::WallChange>& changes) {
  for (const io::WallChange& ch : changes) {
    for (PlaneWall& w : s.walls.planes) {
      if (w.name != ch.wall) continue;
      w.motion = ch.motion;
      w.speed = ch.speed;
      w.load = ch.load;
      if (ch.mass) w.mass = *ch.mass;
      w.normal_velocity = 0.0;
      if (ch.touch && s.particles.size()) {
        double gap = std::numeric_limits<double>::max();  // [m] smallest distance from a grain surface to the wall
        for (std::size_t i = 0; i < s.particles.size(); ++i)
          gap = std::min(gap, dot(s.particles.position[i] - w.point, w.normal) - s.particles.radius[i]);
        w.point += gap * w.normal;
      }
    }
  }
  s.forces_valid = false;
}

std::vector<StageResult> run_stages(MechanicsSystem& s, const io::Case& c, const StageObserver& observer) {
  std::vector<StageResult> results;
  auto every = [&](double interval) {
    return interval > 0.0 ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / s.dt)))
                          : std::numeric_limits<std::uint64_t>::max();
  };
  const std::uint64_t sample_every = every(c.output.series_interval);
  const std::uint64_t frame_every = every(c.output.frame_interval);
  constexpr std::uint64_t check_every = 100;
  bool first = true;
  for (const io::StageSpec& stage : c.stages) {
    StageResult r;
    r.name = stage.name;
    r.type = stage.type == io::StageSpec::Type::settle ? "settle" : "run";
    r.start_time = s.time;
    apply_wall_changes(s, stage.wall_changes);
    StepOptions options;
    options.local_damping = stage.local_damping;
    const std::uint64_t total = static_cast<std::uint64_t>(std::llround(stage.duration / s.dt));
    const std::uint64_t min_steps = static_cast<std::uint64_t>(std::llround(stage.min_duration / s.dt));
    if (first) {
      advance(s, 0, options);  // forces of the initial state
      if (observer.sample) observer.sample(s);
      if (observer.frame) observer.frame(s);
      first = false;
    }
    std::uint64_t done = 0;
    r.ended_by = stage.type == io::StageSpec::Type::settle ? "time_limit" : "duration";
    while (done < total) {
      const std::uint64_t global = s.steps;
      std::uint64_t chunk = std::min<std::uint64_t>(total - done, check_every - global % check_every);
      chunk = std::min(chunk, sample_every - global % sample_every);
      chunk = std::min(chunk, frame_every - global % frame_every);
      advance(s, chunk, options);
      done += chunk;
      if (s.steps % sample_every == 0 && observer.sample) observer.sample(s);
      if (s.steps % frame_every == 0 && observer.frame) observer.frame(s);
      if (s.steps % check_every == 0 || done == total) {
        if (observer.progress) observer.progress(s, stage, r.start_time);
        if (stop_requested()) {
          r.ended_by = "interrupted";
          break;
        }
        if (stage.type == io::StageSpec::Type::settle && done >= min_steps &&
            kinetic_energy(s) < stage.ke_tolerance) {
          r.ended_by = "ke_tolerance";
          break;
        }
      }
    }
    r.end_time = s.time;
    r.steps = done;
    r.kinetic_energy = kinetic_energy(s);
    if (s.steps % sample_every != 0 && observer.sample) observer.sample(s);
    if (s.steps % frame_every != 0 && observer.frame) observer.frame(s);
    results.push_back(r);
    if (r.ended_by == "interrupted") break;
  }
  return results;
}

}  // namespace tpd::coupling
