// The errors of a finished run against a reference run of the same case, on what users look at: the
// temperature field at every frame time both runs wrote (max_i,f |T - T_ref| and the RMS over grains and
// frames, and the bed's mean <T>), the mean grain-grain normal force <F> and the solid fraction per frame, and the time to steady state.
#pragma once
#include <optional>
#include <string>

namespace tpd::app {

struct RunErrors {
  std::size_t frames_compared = 0;             // frame times present in both runs
  std::optional<double> temperature_max;       // [K] max over grains and frames of |T - T_ref|
  std::optional<double> temperature_rms;       // [K] RMS over grains and frames
  std::optional<double> mean_temperature;      // [K] max over frames of |<T> - <T>_ref| (the bed's heat uptake)
  std::optional<double> mean_force;            // [-] max over frames of |<F> - <F>_ref| / <F>_ref
  std::optional<double> packing_fraction;      // [-] max over frames of |phi - phi_ref|
  std::optional<double> steady_time;           // [-] |t_s - t_s,ref| / t_s,ref (both runs ended at steady state)
};

// What a finished run reports of itself (its summary.json).
struct RunFacts {
  double wall_time = 0.0;                // [s]
  double simulated_time = 0.0;           // [s]
  std::optional<double> steady_time;     // [s] the last heat stage's end when it ended at steady state
  long macro_steps = 0, thermal_steps = 0, mechanics_steps = 0;
  bool interrupted = false;
};

RunFacts read_run_facts(const std::string& run_dir);  // throws CaseError naming the file
// Frames are matched by time (to 1e-9 relative); the runs must hold the same grains. Throws CaseError.
RunErrors compare_runs(const std::string& run_dir, const std::string& reference_dir);

}  // namespace tpd::app
