// Per frame: <F> over particle-particle contacts, <F>/<F>(0), <Z> with and without rattlers, the solid
// fraction between the plane walls, <T>, the top wall's height above the bottom one in mean diameters,
// and <r>^(3/2) (mean of r^(3/2), the Hertz scaling F ~ E* sqrt(R) d^(3/2) of Fig. 8).
#include "app/analyze_command.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include <H5Cpp.h>

#include "analysis/force_statistics.hpp"
#include "analysis/packing_measures.hpp"
#include "io/case_error.hpp"
#include "io/frames_reader.hpp"
#include "io/series_writer.hpp"

namespace tpd::app {
namespace {

nlohmann::json histogram_json(const analysis::Histogram& h) {
  return {{"edges", h.edges}, {"density", h.density}};
}

}  // namespace

int analyze_run(const AnalyzeOptions& o) {
  namespace fs = std::filesystem;
  const fs::path dir(o.run_dir);
  const fs::path frames = dir / "frames.h5";
  nlohmann::json summary;
  long count = 0;
  try {
    std::ifstream js(dir / "summary.json");
    if (!js) throw io::CaseError((dir / "summary.json").string() + ": missing; is this a finished tpd run folder?");
    summary = nlohmann::json::parse(js);
    count = static_cast<long>(io::read_frame_times(frames.string()).size());
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  double from = o.from;
  if (from < 0.0) {
    from = 0.0;
    for (const auto& st : summary["stages"])
      if (st["type"] == "heat") {
        from = st["start_time"].get<double>();
        break;
      }
  }
  io::SeriesWriter csv((dir / "analysis.csv").string(),
                       {"time [s]", "mean_force [N]", "mean_force_ratio [-]", "coordination [-]",
                        "coordination_without_rattlers [-]", "rattlers [-]", "solid_fraction [-]", "mean_temperature [K]",
                        "top_height [d_p]", "mean_r_3_2 [m^1.5]"});
  std::vector<double> mean_force, mean_r32, times;
  std::vector<double> first_forces, last_forces;
  double f0 = 0.0;
  nlohmann::json distributions = nlohmann::json::array();
  std::vector<double> wanted = o.times;
  std::vector<long> chosen(wanted.size(), -1);
  std::vector<double> chosen_gap(wanted.size(), 1e300);
  const std::vector<double> frame_times = io::read_frame_times(frames.string());
  for (std::size_t w = 0; w < wanted.size(); ++w)
    for (long k = 0; k < count; ++k)
      if (frame_times[static_cast<std::size_t>(k)] >= from - 1e-12 &&
          std::abs(frame_times[static_cast<std::size_t>(k)] - from - wanted[w]) < chosen_gap[w]) {
        chosen_gap[w] = std::abs(frame_times[static_cast<std::size_t>(k)] - from - wanted[w]);
        chosen[w] = k;
      }
  for (long k = 0; k < count; ++k) {
    const io::Frame f = io::read_frame(frames.string(), k);
    if (f.time < from - 1e-12) continue;
    std::vector<double> forces;
    for (std::size_t c = 0; c < f.contact_pair.size(); ++c)
      if (f.contact_pair[c].second >= 0) forces.push_back(f.contact_force[c]);
    const double F = analysis::mean(forces);
    if (times.empty()) {
      f0 = F;
      first_forces = forces;
    }
    last_forces = forces;
    const analysis::Coordination z = analysis::coordination(f.position.size(), f.contact_pair, f.dimension);
    const analysis::Box box = analysis::box_from_walls(f.wall_point, f.wall_normal, f.position, f.radius, f.dimension);
    double r32 = 0.0, d_mean = 0.0;
    for (double r : f.radius) r32 += r * std::sqrt(r), d_mean += 2.0 * r;
    r32 /= static_cast<double>(f.radius.size());
    d_mean /= static_cast<double>(f.radius.size());
    const int up = f.dimension == 2 ? 1 : 2;
    const double height = up == 1 ? box.hi.y - box.lo.y : box.hi.z - box.lo.z;
    csv.write({f.time - from, F, f0 > 0 ? F / f0 : 0.0, z.all, z.without_rattlers, static_cast<double>(z.rattlers),
               analysis::solid_fraction(box, f.radius, f.dimension),
               f.temperature.empty() ? NAN : analysis::mean(f.temperature), height / d_mean, r32});
    times.push_back(f.time - from);
    mean_force.push_back(F);
    mean_r32.push_back(r32);
    for (std::size_t w = 0; w < wanted.size(); ++w)
      if (chosen[w] == k)
        distributions.push_back({{"requested_time", wanted[w]},
                                 {"time", f.time - from},
                                 {"linear", histogram_json(analysis::force_distribution_linear(forces, o.bins, 5.0))},
                                 {"log", histogram_json(analysis::force_distribution_log(forces, o.bins))}});
  }
  const analysis::LinearFit fit = analysis::fit_line(mean_r32, mean_force);
  nlohmann::json out;
  out["run"] = summary.value("case", "");
  out["from"] = from;
  out["frames"] = times.size();
  out["force_distributions"] = distributions;
  out["mean_force_vs_r_3_2"] = {{"slope", fit.slope}, {"intercept", fit.intercept}, {"r_squared", fit.r_squared}};
  out["force_distribution_ks_first_last"] = analysis::ks_distance(first_forces, last_forces);
  if (summary.contains("thermal")) out["steady_state_time"] = summary["thermal"]["steady_state_time"];
  std::ofstream(dir / "analysis.json") << out.dump(2) << '\n';
  std::cerr << "analysis of " << times.size() << " frames: " << (dir / "analysis.csv").string() << ", "
            << (dir / "analysis.json").string() << '\n';
  return 0;
}

}  // namespace tpd::app
