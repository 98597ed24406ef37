// Errors of a run against its reference: frames matched by time, e_T = max |T - T_ref|, RMS and |<T> - <T>_ref|,
// e_F = |<F> - <F>_ref| / <F>_ref, e_phi = |phi - phi_ref|, e_ts = |t_s - t_s,ref| / t_s,ref.
#include "app/run_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/packing_measures.hpp"
#include "io/case_error.hpp"
#include "io/frames_reader.hpp"

namespace tpd::app {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_summary(const std::string& run_dir) {
  const fs::path path = fs::path(run_dir) / "summary.json";
  std::ifstream in(path);
  if (!in) throw io::CaseError(path.string() + ": cannot open (is the run finished?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw io::CaseError(path.string() + ": not a summary.json (" + e.what() + ")");
  }
}

double mean_pair_force(const io::Frame& f) {  // [N] over grain-grain contacts
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t c = 0; c < f.contact_pair.size(); ++c)
    if (f.contact_pair[c].second >= 0) {
      sum += f.contact_force[c];
      ++n;
    }
  return n ? sum / static_cast<double>(n) : 0.0;
}

double frame_solid_fraction(const io::Frame& f) {  // [-]
  const analysis::Box box = analysis::box_from_walls(f.wall_point, f.wall_normal, f.position, f.radius, f.dimension);
  return analysis::solid_fraction(box, f.radius, f.dimension);
}

bool same_time(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

}  // namespace

RunFacts read_run_facts(const std::string& run_dir) {
  const nlohmann::json s = read_summary(run_dir);
  RunFacts f;
  f.wall_time = s.value("wall_time", 0.0);
  f.simulated_time = s.value("simulated_time", 0.0);
  f.interrupted = s.value("interrupted", false);
  f.mechanics_steps = s.value("steps", 0L);
  if (s.contains("coupling")) {
    f.macro_steps = s["coupling"].value("macro_steps", 0L);
    f.mechanics_steps += s["coupling"].value("mechanics_substeps", 0L);
  }
  if (s.contains("thermal") && s["thermal"].contains("solver")) f.thermal_steps = s["thermal"]["solver"].value("steps", 0L);
  if (s.contains("stages"))
    for (const auto& st : s["stages"])
      if (st.value("type", "") == "heat")
        f.steady_time = st.value("ended_by", "") == "steady_state" ? std::optional<double>(st.value("end_time", 0.0) - st.value("start_time", 0.0))
                                                                  : std::nullopt;
  return f;
}

RunErrors compare_runs(const std::string& run_dir, const std::string& reference_dir) {
  const std::string run_frames = (fs::path(run_dir) / "frames.h5").string();
  const std::string ref_frames = (fs::path(reference_dir) / "frames.h5").string();
  const std::vector<double> times = io::read_frame_times(run_frames);
  const std::vector<double> ref_times = io::read_frame_times(ref_frames);
  RunErrors e;
  double t_max = 0.0, t_sq = 0.0, t_mean = 0.0, f_err = 0.0, phi_err = 0.0;
  std::size_t t_count = 0;
  bool with_temperature = true, with_force = false;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const auto match = std::find_if(ref_times.begin(), ref_times.end(), [&](double t) { return same_time(times[k], t); });
    if (match == ref_times.end()) continue;
    const io::Frame a = io::read_frame(run_frames, static_cast<long>(k));
    const io::Frame b = io::read_frame(ref_frames, static_cast<long>(match - ref_times.begin()));
    if (a.position.size() != b.position.size())
      throw io::CaseError(run_frames + ": " + std::to_string(a.position.size()) + " grains where the reference has " +
                          std::to_string(b.position.size()));
    ++e.frames_compared;
    if (a.temperature.empty() || b.temperature.empty()) with_temperature = false;
    if (with_temperature) {
      double sum = 0.0;
      for (std::size_t i = 0; i < a.temperature.size(); ++i) {
        const double d = a.temperature[i] - b.temperature[i];
        t_max = std::max(t_max, std::abs(d));
        t_sq += d * d;
        sum += d;
        ++t_count;
      }
      t_mean = std::max(t_mean, std::abs(sum) / static_cast<double>(std::max<std::size_t>(1, a.temperature.size())));
    }
    const double f_ref = mean_pair_force(b);
    if (f_ref > 0.0) {
      with_force = true;
      f_err = std::max(f_err, std::abs(mean_pair_force(a) - f_ref) / f_ref);
    }
    phi_err = std::max(phi_err, std::abs(frame_solid_fraction(a) - frame_solid_fraction(b)));
  }
  if (e.frames_compared == 0) return e;
  if (with_temperature && t_count) {
    e.temperature_max = t_max;
    e.temperature_rms = std::sqrt(t_sq / static_cast<double>(t_count));
    e.mean_temperature = t_mean;
  }
  if (with_force) e.mean_force = f_err;
  e.packing_fraction = phi_err;
  const RunFacts run = read_run_facts(run_dir), ref = read_run_facts(reference_dir);
  if (run.steady_time && ref.steady_time && *ref.steady_time > 0.0)
    e.steady_time = std::abs(*run.steady_time - *ref.steady_time) / *ref.steady_time;
  return e;
}

}  // namespace tpd::app
