// The protocol of a run: its stages in order. A settle stage advances the mechanics until the kinetic
// energy falls below its tolerance (after min_time) or its time limit; a run stage advances it for its
// duration; a heat stage advances the network heat equation on the frozen packing for its duration or
// until steady state, |Q_in - Q_out| <= tol Q_in. A stage may first change walls (fixed <-> velocity <->
// load-driven, or move a wall to touch the bed). Wall temperature steps happen at their run times.
#pragma once
#include <type_traits>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "coupling/scene.hpp"
#include "io/case_file.hpp"

namespace tpd::coupling {

// Why a stage ended.
enum class StageEnd { ke_tolerance, time_limit, duration, steady_state, interrupted };
std::string name_of(StageEnd e);             // "ke_tolerance", ...: summary.json's and the checkpoint's words
std::string name_of(io::StageSpec::Type t);  // "settle" | "run" | "heat"
std::optional<StageEnd> stage_end_named(const std::string& name);
std::optional<io::StageSpec::Type> stage_type_named(const std::string& name);

struct StageResult {
  std::string name;
  io::StageSpec::Type type = io::StageSpec::Type::run;
  StageEnd ended_by = StageEnd::duration;
  double start_time = 0.0, end_time = 0.0;  // [s]
  std::uint64_t steps = 0;
  double kinetic_energy = 0.0;  // [J] at the end
};

// Where a run is in its protocol: enough to go on from there (with the scene's own state). At a stage's
// start (mid_stage false) nothing of the stage has been done; in the middle, its set-up (wall changes,
// relaxation, stage_begin) has been done and the loop's own variables are these.
struct StageCursor {
  std::size_t stage = 0;             // index into Case::stages
  bool mid_stage = false;
  double start_time = 0.0;           // [s] when the stage began
  std::uint64_t done = 0;            // mechanics stage: steps taken; heat stage: integrator steps taken
  int quiet_checks = 0;              // mechanics stage: consecutive checks below the E_k tolerance
  double dt_macro = 0.0;             // [s] heat stage: the next macro-step the controller chose
  double peak = 0.0;                 // [W] heat stage: the largest wall heat flow seen
  double last_sample = -1.0, last_frame = -1.0;  // [s] when the last sample and frame were recorded
};

// The checkpointed fields (io/checkpoint_archive.hpp).
template <class Archive, class Self>
  requires std::is_same_v<std::remove_const_t<Self>, StageCursor>
void checkpoint_fields(Archive& a, Self& c) {
  a.integer_pack("cursor", 4, c.stage, c.mid_stage, c.done, c.quiet_checks);
  a.real_pack("cursor", c.start_time, c.dt_macro, c.peak, c.last_sample, c.last_frame);
}

// Called between chunks of steps; the runner calls `sample` every series interval and `frame` every
// frame interval (and both at the start and end of every stage), `progress` at every check, and
// `stage_begin` when a stage starts (after its wall changes and the relaxation of a heat stage with
// quasi-static expansion, before anything of it is recorded) and
// `stage_end` when it has ended (after its last sample and frame; not when it was interrupted).
struct StageObserver {
  std::function<void(const Scene&, const io::StageSpec&)> stage_starting;  // before anything of the stage is done
  std::function<void(const Scene&, const io::StageSpec&)> stage_begin;
  std::function<void(const Scene&, const io::StageSpec&)> stage_end;
  std::function<void(const Scene&)> sample;
  std::function<void(const Scene&)> frame;
  std::function<void(const Scene&, const io::StageSpec&, double stage_start)> progress;
  // A point the run can go on from: every check of a heat stage (where the thermal integrator restarts,
  // in every run alike, so that a resumed run repeats the original bit for bit), every check of a
  // mechanics stage (`urgent` when the run is about to stop there), and every stage's end. `done`: the
  // stages finished so far.
  std::function<void(const Scene&, const StageCursor&, const std::vector<StageResult>& done, bool urgent)> checkpoint;
  // Whether `checkpoint` would write at a check of a mechanics stage that is not a stop (its wall-clock
  // throttle). A decomposed mechanics stage (Scene::decomposed) asks it at every check and gathers the whole
  // bed and calls `checkpoint` only when some rank says yes (or at a stop). Unset: never.
  std::function<bool()> checkpoint_due;
  // Whether `progress` would print now (its own throttle). A decomposed mechanics stage gathers the grains'
  // motion and calls `progress` only at a check where some rank says yes. Unset: at every check.
  std::function<bool()> progress_due;
};

// Every callback set and none doing anything: what a rank that follows a run without recording it passes,
// so that it makes the same calls (the stop checks among them) as the rank that records.
StageObserver silent_observer();

// The steady-state test of a heat stage, from the heat flowing in (Q_in) and out (Q_out) through the
// walls [W] and the largest flow seen in the stage (peak): with a through-flow (Q_in >= tol peak),
// |Q_in - Q_out| <= tol Q_in; without one (every isothermal wall at one temperature), Q_out <= tol peak.
bool is_steady(double q_in, double q_out, double peak, double tolerance);

void apply_wall_changes(mechanics::MechanicsSystem& s, const std::vector<io::WallChange>& changes);

// Runs the stages from the start, or (resume) from a cursor with the results of the stages before it.
std::vector<StageResult> run_stages(Scene& scene, const io::Case& c, const StageObserver& observer,
                                    const StageCursor* resume = nullptr, std::vector<StageResult> before = {});

}  // namespace tpd::coupling
