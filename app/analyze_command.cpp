// `tpd analyze RUN_DIR`: the bed study of analysis/bed_study.hpp over a finished run's frames, per frame
// into analysis.csv and as a whole into analysis.json (the same measures a run with [output.analysis]
// writes into series.csv and summary.json), and the packing's order (analysis/bed_order.hpp: crystalline
// fraction of all grains and of the core, the contacts' fabric) per frame and at the first and last frame.
#include "app/analyze_command.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "analysis/bed_order.hpp"
#include "app/bed_study_output.hpp"
#include "io/case_error.hpp"
#include "io/frames_reader.hpp"
#include "io/series_writer.hpp"

namespace tpd::app {

namespace {

// One row of analysis.csv: a frame's time, bed study and order.
struct AnalysisSample {
  double time;  // [s] since `from`
  BedRow bed;
  const analysis::BedOrder* order;
};

// analysis.csv: the time since `from`, then the bed study's columns, then the packing's order and regions.
ColumnTable<AnalysisSample> analysis_table() {
  ColumnTable<AnalysisSample> table;
  table.add("time", "s", [](const AnalysisSample& x) { return x.time; });
  table.append(bed_columns(true), [](const AnalysisSample& x) { return x.bed; });
  // The order of the packing (3D): crystalline grains (ten Wolde) and the contacts' fabric.
  table.add("crystalline_fraction", "-", [](const AnalysisSample& x) { return x.order->crystalline; });
  table.add("crystalline_fraction_core", "-", [](const AnalysisSample& x) { return x.order->crystalline_core; });
  table.add("core_count", "-", [](const AnalysisSample& x) { return static_cast<double>(x.order->core); });
  table.add("fabric_zz", "-", [](const AnalysisSample& x) { return x.order->fabric.tensor[2][2]; });
  table.add("fabric_min", "-", [](const AnalysisSample& x) { return x.order->fabric.eigenvalues[0]; });
  table.add("fabric_max", "-", [](const AnalysisSample& x) { return x.order->fabric.eigenvalues[2]; });
  // The solid fraction by region of a bed in a cylinder (analysis/cylinder_packing.hpp, gap 2 d).
  table.add("phi_bed", "-", [](const AnalysisSample& x) { return x.order->packing.phi_bed; });
  table.add("phi_core", "-", [](const AnalysisSample& x) { return x.order->packing.phi_core; });
  table.add("phi_ring", "-", [](const AnalysisSample& x) { return x.order->packing.phi_ring; });
  table.add("phi_top", "-", [](const AnalysisSample& x) { return x.order->packing.phi_top; });
  table.add("phi_bottom", "-", [](const AnalysisSample& x) { return x.order->packing.phi_bottom; });
  return table;
}

}  // namespace

int analyze_run(const AnalyzeOptions& o) {
  namespace fs = std::filesystem;
  const fs::path dir(o.run_dir);
  const fs::path frames = dir / "frames.h5";
  nlohmann::json summary;
  std::vector<double> frame_times;
  if (o.bins < 1 || o.bins > 100000) {
    std::cerr << "error: --bins " << o.bins << ": give a number of histogram bins from 1 to 100000\n";
    return 2;
  }
  for (double t : o.times)
    if (!std::isfinite(t) || t < 0.0) {
      std::cerr << "error: --times " << t << ": times are seconds after --from, finite and >= 0\n";
      return 2;
    }
  try {
    std::ifstream js(dir / "summary.json");
    if (!js) throw io::CaseError((dir / "summary.json").string() + ": missing; is this a finished tpd run folder?");
    summary = nlohmann::json::parse(js);
    frame_times = io::read_frame_times(frames.string());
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
  const ColumnTable<AnalysisSample> table = analysis_table();
  nlohmann::json order = nlohmann::json::object();
  auto order_json = [](const analysis::BedOrder& b, double t) {
    auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    return nlohmann::json{{"time", t}, {"crystalline_fraction", num(b.crystalline)},
                          {"crystalline_fraction_core", num(b.crystalline_core)}, {"core_count", b.core},
                          {"fabric", {{"tensor", b.fabric.tensor}, {"eigenvalues", b.fabric.eigenvalues},
                                      {"contacts", b.fabric.contacts}}}};
  };
  io::SeriesWriter csv((dir / "analysis.csv").string(), table.headers());
  std::vector<double> times = o.times;  // [s] after `from`
  if (!o.fractions.empty()) {
    const nlohmann::json* steady = summary.contains("thermal") ? &summary["thermal"]["steady_state_time"] : nullptr;
    if (!steady || !steady->is_number() || steady->get<double>() <= from) {
      std::cerr << "error: " << (dir / "summary.json").string()
                << ": the run did not reach steady state after --from, so --fractions has no time scale; give --times [s]\n";
      return 2;
    }
    times.clear();
    for (double f : o.fractions) times.push_back(f * (steady->get<double>() - from));
  }
  analysis::HeatingStudy study(times, o.bins);
  study.set_origin(from);
  for (long k = 0; k < static_cast<long>(frame_times.size()); ++k) {
    if (frame_times[static_cast<std::size_t>(k)] < from - 1e-12) continue;
    const analysis::BedSnapshot snap = snapshot_of(io::read_frame(frames.string(), k));
    const analysis::BedMeasures m = measure_bed(snap);
    study.add(snap, m);
    const analysis::BedOrder bo = analysis::bed_order(snap);
    csv.write(table.row(AnalysisSample{snap.time - from, {&m, study.initial_mean_force()}, &bo}));
    if (!order.contains("first")) order["first"] = order_json(bo, snap.time - from);
    order["last"] = order_json(bo, snap.time - from);
  }
  nlohmann::json out = study_json(study.result(), from);
  out["run"] = summary.value("case", "");
  out["order"] = order;
  if (summary.contains("thermal")) out["steady_state_time"] = summary["thermal"]["steady_state_time"];
  std::ofstream(dir / "analysis.json") << out.dump(2) << '\n';
  std::cerr << "analysis of " << out["frames"] << " frames: " << (dir / "analysis.csv").string() << ", "
            << (dir / "analysis.json").string() << '\n';
  return 0;
}

}  // namespace tpd::app
