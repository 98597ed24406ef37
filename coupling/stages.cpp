// Stage loop: steps advance in chunks that end on the next sample, frame, or check of the
// kinetic energy (every 100 steps), so output never costs more than one O(N) pass per check.
#include "coupling/stages.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "coupling/health_check.hpp"
#include "coupling/stop_request.hpp"
#include "coupling/operator_split.hpp"
#include "coupling/scene_order.hpp"
#include "mechanics/domain_mechanics.hpp"
#include "mechanics/observables.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::coupling {

using namespace mechanics;

std::string name_of(StageEnd e) {
  switch (e) {
    case StageEnd::ke_tolerance: return "ke_tolerance";
    case StageEnd::time_limit: return "time_limit";
    case StageEnd::duration: return "duration";
    case StageEnd::steady_state: return "steady_state";
    case StageEnd::interrupted: return "interrupted";
  }
  return "?";
}

std::string name_of(io::StageSpec::Type t) {
  switch (t) {
    case io::StageSpec::Type::settle: return "settle";
    case io::StageSpec::Type::run: return "run";
    case io::StageSpec::Type::heat: return "heat";
  }
  return "?";
}

std::optional<StageEnd> stage_end_named(const std::string& name) {
  for (StageEnd e : {StageEnd::ke_tolerance, StageEnd::time_limit, StageEnd::duration, StageEnd::steady_state,
                     StageEnd::interrupted})
    if (name_of(e) == name) return e;
  return std::nullopt;
}

std::optional<io::StageSpec::Type> stage_type_named(const std::string& name) {
  for (io::StageSpec::Type t : {io::StageSpec::Type::settle, io::StageSpec::Type::run, io::StageSpec::Type::heat})
    if (name_of(t) == name) return t;
  return std::nullopt;
}

StageObserver silent_observer() {
  StageObserver o;
  o.stage_starting = o.stage_begin = o.stage_end = [](const Scene&, const io::StageSpec&) {};
  o.sample = o.frame = [](const Scene&) {};
  o.progress = [](const Scene&, const io::StageSpec&, double) {};
  o.checkpoint = [](const Scene&, const StageCursor&, const std::vector<StageResult>&, bool) {};
  o.checkpoint_due = o.progress_due = [] { return false; };
  return o;
}

bool is_steady(double q_in, double q_out, double peak, double tolerance) {
  if (peak <= 0.0) return false;
  if (q_in >= tolerance * peak) return std::abs(q_in - q_out) <= tolerance * q_in;
  return q_out <= tolerance * peak;
}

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
        for (std::size_t i = 0; i < s.particles.mobile; ++i)
          gap = std::min(gap, dot(s.particles.position[i] - w.point, w.normal) - s.particles.radius[i]);
        w.point += gap * w.normal;
      }
    }
  }
  s.forces_valid = false;
}

namespace {

// Mechanics stages: velocity Verlet in chunks that end on samples, frames and checks.
void run_mechanics_stage(Scene& scene, const io::Case& c, const io::StageSpec& stage, const StageObserver& observer,
                         StageResult& r, StageCursor& cursor, const std::vector<StageResult>& finished) {
  MechanicsSystem& s = scene.mechanics;
  auto every = [&](double interval) {
    return interval > 0.0 ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / s.dt)))
                          : std::numeric_limits<std::uint64_t>::max();
  };
  const std::uint64_t sample_every = every(c.output.series_interval);
  const std::uint64_t frame_every = every(c.output.frame_interval);
  constexpr std::uint64_t check_every = 100;
  StepOptions options;
  options.local_damping = stage.local_damping;
  const std::uint64_t total = static_cast<std::uint64_t>(std::llround(stage.duration / s.dt));
  const std::uint64_t min_steps = static_cast<std::uint64_t>(std::llround(stage.min_duration / s.dt));
  if (!cursor.mid_stage) {
    cursor.done = 0;
    cursor.quiet_checks = 0;
    cursor.mid_stage = true;
  }
  std::uint64_t& done = cursor.done;
  int& quiet_checks = cursor.quiet_checks;  // consecutive checks with E_k below the tolerance
  r.ended_by = stage.type == io::StageSpec::Type::settle ? StageEnd::time_limit : StageEnd::duration;
  // On several ranks each advances its part of the bed. The whole bed is gathered for the samples, the
  // frames, a checkpoint and the stage's end; the grains' motion alone for a progress line that prints; at
  // the other checks nothing but the clock: the kinetic-energy test is a reduction (at 1e5 grains a whole
  // gather costs most of 100 steps on 2 ranks, the motion a fifth of that).
  std::optional<mechanics::DomainMechanics> domain;
  if (scene.decomposed && s.model.contact && done < total) domain.emplace(s);
  while (done < total) {
    const std::uint64_t global = s.steps;
    std::uint64_t chunk = std::min<std::uint64_t>(total - done, check_every - global % check_every);
    chunk = std::min(chunk, sample_every - global % sample_every);
    chunk = std::min(chunk, frame_every - global % frame_every);
    bool whole = true;  // s holds the whole state of the bed
    if (domain) {
      domain->advance(chunk, options);
      const std::uint64_t now = global + chunk;
      whole = (now % sample_every == 0 && observer.sample) || (now % frame_every == 0 && observer.frame) ||
              done + chunk == total;
      if (whole) domain->gather(s);
      else domain->gather_clock(s);
    } else {
      advance(s, chunk, options);
    }
    done += chunk;
    if (s.steps % sample_every == 0 && observer.sample) observer.sample(scene);
    if (s.steps % frame_every == 0 && observer.frame) observer.frame(scene);
    if (s.steps % check_every == 0 || done == total) {
      if (!domain) {
        if (observer.progress) observer.progress(scene, stage, r.start_time);
      } else if (on_any_rank(observer.progress && (!observer.progress_due || observer.progress_due()))) {
        if (!whole) domain->gather_motion(s);
        if (observer.progress) observer.progress(scene, stage, r.start_time);
      }
      // Two checks in a row, so that an oscillation's turning point (E_k = 0 for an instant) does not count.
      const double ke = domain ? domain->kinetic_energy() : kinetic_energy(s);  // [J] the same on every rank
      quiet_checks = ke < stage.ke_tolerance ? quiet_checks + 1 : 0;
      if (stage.type == io::StageSpec::Type::settle && done >= min_steps && quiet_checks >= 2) {
        if (!whole) domain->gather(s);
        r.ended_by = StageEnd::ke_tolerance;
        break;
      }
      if (done == total) break;
      if (!domain) sort_if_due(scene);  // a restart point: the grains back in spatial order every sort_interval steps
      // One stop check (a collective one on several ranks): the checkpoint is urgent exactly when the run stops.
      const bool stop = stop_requested();
      if (domain) {
        // A checkpoint holds the whole bed: gathered only when one is written, or when some rank's own part
        // fails the health check (a kinetic energy that is not finite, a grain through a wall, an overlap
        // past the limit), so that the whole bed's check (run_stages wraps the checkpoint in it) sees the
        // broken state at this check and names it, as in a serial run.
        double sick[1] = {(!std::isfinite(ke) || find_mechanics_problem(domain->local(), c.max_overlap)) ? 1.0 : 0.0};
        domain->max_over_ranks(sick);  // one rank's problem is every rank's gather
        const bool due = stop || sick[0] > 0.0 || on_any_rank(observer.checkpoint_due && observer.checkpoint_due());
        if (due && !whole) domain->gather(s);
        if (due && observer.checkpoint) observer.checkpoint(scene, cursor, finished, stop);
      } else if (observer.checkpoint) {
        observer.checkpoint(scene, cursor, finished, stop);
      }
      if (stop) {
        r.ended_by = StageEnd::interrupted;
        break;
      }
    }
  }
  r.steps = done;
}

// A stage's start: its wall changes, the relaxation of a heat stage with quasi-static expansion, the
// first sample and frame of the run (again after a relaxation: if an earlier stage has already recorded
// this instant, the relaxed state is recorded again at the same time), the stage's wall temperatures.
// False when a stop came inside the first relaxation: then nothing of the stage is recorded, and a
// resumed run starts the stage again from the last checkpoint (the end of the stage before).
bool begin_stage(Scene& scene, const io::StageSpec& stage, const StageObserver& observer, StageCursor& cursor,
                 bool& first) {
  MechanicsSystem& s = scene.mechanics;
  if (observer.stage_starting) observer.stage_starting(scene, stage);
  cursor.start_time = s.time;
  apply_wall_changes(s, stage.wall_changes);
  const bool relaxed = stage.type == io::StageSpec::Type::heat && relax_before_heat_stage(scene);
  if (relaxed && stop_requested()) return false;
  if (observer.stage_begin) observer.stage_begin(scene, stage);
  if (first || relaxed) {
    if (!s.forces_valid) advance(s, 0, StepOptions{stage.local_damping});  // forces and contacts of the initial state
    observer.sample(scene);
    observer.frame(scene);
    first = false;
  }
  if (stage.type == io::StageSpec::Type::heat)
    for (const auto& [wall, temperature] : stage.wall_temperatures)
      for (std::size_t w = 0; w < s.walls.count(); ++w)
        if (s.walls.name(w) == wall) scene.thermal->override_temperature[w] = temperature;
  return true;
}

}  // namespace

std::vector<StageResult> run_stages(Scene& scene, const io::Case& c, const StageObserver& given,
                                    const StageCursor* resume, std::vector<StageResult> before) {
  MechanicsSystem& s = scene.mechanics;
  StageCursor cursor = resume ? *resume : StageCursor{};
  // Remember when the last sample and frame were taken, so the end of a stage is recorded once.
  // Nothing is written of a broken state: every sample, frame and checkpoint is checked first.
  const io::StageSpec* running = nullptr;
  auto check_health = [&](const Scene& sc) {
    if (const auto problem = find_health_problem(sc, c.max_overlap)) {
      char when[96];
      std::snprintf(when, sizeof when, "t = %.9g s", sc.mechanics.time);
      throw Diverged(std::string("the run diverged at ") + when + (running ? " in stage " + running->name : std::string()) +
                     ": " + *problem);
    }
  };
  StageObserver observer = given;
  observer.sample = [&](const Scene& sc) {
    check_health(sc);
    // The heat side of the sample reads the operator of the contacts and wall temperatures of now.
    if (scene.thermal) scene.thermal->follow(scene.mechanics, scene.mechanics.time);
    cursor.last_sample = sc.mechanics.time;
    if (given.sample) given.sample(sc);
  };
  observer.frame = [&](const Scene& sc) {
    check_health(sc);
    cursor.last_frame = sc.mechanics.time;
    if (given.frame) given.frame(sc);
  };
  if (given.checkpoint)
    observer.checkpoint = [&](const Scene& sc, const StageCursor& at, const std::vector<StageResult>& done, bool urgent) {
      check_health(sc);
      given.checkpoint(sc, at, done, urgent);
    };
  std::vector<StageResult> results = std::move(before);
  bool first = !resume;
  for (std::size_t k = cursor.stage; k < c.stages.size(); ++k) {
    const io::StageSpec& stage = c.stages[k];
    running = &stage;
    cursor.stage = k;
    StageResult r;
    r.name = stage.name;
    r.type = stage.type;
    if (!cursor.mid_stage && !begin_stage(scene, stage, observer, cursor, first)) {
      r.start_time = cursor.start_time;
      r.end_time = s.time;
      r.ended_by = StageEnd::interrupted;
      results.push_back(r);
      break;
    }
    r.start_time = cursor.start_time;
    if (stage.type == io::StageSpec::Type::heat) run_heat_stage(scene, c, stage, observer, r, cursor, results);
    else run_mechanics_stage(scene, c, stage, observer, r, cursor, results);
    check_health(scene);
    r.end_time = s.time;
    r.kinetic_energy = kinetic_energy(s);
    if (cursor.last_sample != s.time) observer.sample(scene);
    if (cursor.last_frame != s.time) observer.frame(scene);
    if (observer.stage_end && r.ended_by != StageEnd::interrupted) observer.stage_end(scene, stage);
    results.push_back(r);
    if (r.ended_by == StageEnd::interrupted) break;
    cursor.stage = k + 1;
    cursor.mid_stage = false;
    if (observer.checkpoint) observer.checkpoint(scene, cursor, results, false);
  }
  return results;
}

}  // namespace tpd::coupling
