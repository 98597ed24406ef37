// The protocol of a run: its stages in order. A settle stage advances until the kinetic energy falls
// below its tolerance (after min_time) or its time limit; a run stage advances for its duration.
// A stage may first change walls (fixed <-> velocity <-> load-driven, or move a wall to touch the bed).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "mechanics/mechanics_system.hpp"

namespace tpd::coupling {

struct StageResult {
  std::string name;
  std::string type;      // "settle" | "run"
  std::string ended_by;  // "ke_tolerance" | "time_limit" | "duration" | "interrupted"
  double start_time = 0.0, end_time = 0.0;  // [s]
  std::uint64_t steps = 0;
  double kinetic_energy = 0.0;  // [J] at the end
};

// Called between chunks of steps; the runner calls `sample` every series interval and `frame` every
// frame interval (and both at the start and end of every stage), `progress` at every check.
struct StageObserver {
  std::function<void(const mechanics::MechanicsSystem&)> sample;
  std::function<void(const mechanics::MechanicsSystem&)> frame;
  std::function<void(const mechanics::MechanicsSystem&, const io::StageSpec&, double stage_start)> progress;
};

void apply_wall_changes(mechanics::MechanicsSystem& s, const std::vector<io::WallChange>& changes);

std::vector<StageResult> run_stages(mechanics::MechanicsSystem& s, const io::Case& c, const StageObserver& observer);

}  // namespace tpd::coupling
