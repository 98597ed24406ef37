// The recorder of app/run_recorder.hpp: series rows, frames, cycles, the bed study, progress lines and
// checkpoints, each at the stage loop's call.
#include "app/run_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/cylinder_packing.hpp"
#include "app/bed_study_output.hpp"
#include "app/run_checkpoint.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/stop_request.hpp"
#include "io/checkpoint_archive.hpp"
#include "io/frames_reader.hpp"
#include "io/series_reader.hpp"
#include "mechanics/contact_graph.hpp"
#include "mechanics/observables.hpp"

namespace tpd::app {
namespace {

using mechanics::MechanicsSystem;

// The bed in the first cylinder on the first upward plane ([output.packing], checked by the case reader).
analysis::CylinderPacking measure_cylinder_bed(const MechanicsSystem& s, const io::PackingSpec& spec) {
  const mechanics::CylinderWall& cyl = s.walls.cylinders.front();
  double bottom = 0.0, d_mean = 0.0;
  for (const auto& w : s.walls.planes)
    if (w.normal.z > 0.999) {
      bottom = w.point.z;
      break;
    }
  // The bed is the moving grains: a rough wall's glued grains are part of the wall.
  const mechanics::Particles& p = s.particles;
  const auto mobile = static_cast<std::ptrdiff_t>(p.mobile);
  const std::vector<mechanics::Vec3> x(p.position.begin(), p.position.begin() + mobile);
  const std::vector<double> r(p.radius.begin(), p.radius.begin() + mobile);
  for (double ri : r) d_mean += 2.0 * ri;
  d_mean /= std::max<std::size_t>(1, r.size());
  return analysis::cylinder_packing(x, r, cyl.axis_x, cyl.axis_y, cyl.radius, bottom, spec.gap * d_mean);
}

}  // namespace

// series.csv's columns: the mechanics, each wall, the heat side with conduction, the bed study with
// [output.analysis] and the bed's packing with [output.packing].
ColumnTable<SeriesSample> series_table(const coupling::Scene& scene, bool analysis, bool packing) {
  const MechanicsSystem& s = scene.mechanics;
  ColumnTable<SeriesSample> t;
  t.add("time", "s", [](const SeriesSample& x) { return x.scene->mechanics.time; });
  t.add("kinetic_energy", "J", [](const SeriesSample& x) { return x.kinetic_energy; });
  t.add("contacts", "-", [](const SeriesSample& x) { return static_cast<double>(x.contacts->pairs); });
  t.add("wall_contacts", "-", [](const SeriesSample& x) { return static_cast<double>(x.contacts->wall_contacts()); });
  t.add("mean_coordination", "-", [](const SeriesSample& x) { return x.contacts->mean_coordination(); });
  for (std::size_t w = 0; w < s.walls.planes.size(); ++w) {
    const std::string& name = s.walls.planes[w].name;
    t.add(name + "_normal_force", "N", [w](const SeriesSample& x) {
      const auto& wall = x.scene->mechanics.walls.planes[w];
      return -dot(wall.force, wall.normal);
    });
    t.add(name + "_offset", "m", [w](const SeriesSample& x) {
      const auto& wall = x.scene->mechanics.walls.planes[w];
      return dot(wall.point - (*x.wall_start)[w], wall.normal);
    });
  }
  for (std::size_t c = 0; c < s.walls.cylinders.size(); ++c)
    t.add(s.walls.cylinders[c].name + "_vertical_force", "N",
          [c](const SeriesSample& x) { return x.scene->mechanics.walls.cylinders[c].force.z; });
  if (scene.thermal) {
    t.add("mean_temperature", "K", [](const SeriesSample& x) { return x.thermal->mean; });
    t.add("min_temperature", "K", [](const SeriesSample& x) { return x.thermal->min; });
    t.add("max_temperature", "K", [](const SeriesSample& x) { return x.thermal->max; });
    for (std::size_t w = 0; w < s.walls.count(); ++w) {
      if (!scene.thermal->program[w]) continue;
      t.add(s.walls.name(w) + "_heat_rate", "W", [w](const SeriesSample& x) { return x.thermal->wall_heat[w]; });
      t.add(s.walls.name(w) + "_heat", "J", [w](const SeriesSample& x) { return x.scene->thermal->wall_energy[w]; });
    }
    t.add("energy_balance_residual", "J", [](const SeriesSample& x) { return x.thermal->energy_residual; });
  }
  // The bed study's columns without its <T>: with conduction the heat side's columns above have it, and
  // without conduction there is none (the column would read nan in every row).
  if (analysis) t.append(bed_columns(false), [](const SeriesSample& x) { return x.bed; });
  if (packing) {
    t.add("bed_height", "m", [](const SeriesSample& x) { return x.packing->bed_height; });
    t.add("phi_bed", "-", [](const SeriesSample& x) { return x.packing->phi_bed; });
    t.add("phi_core", "-", [](const SeriesSample& x) { return x.packing->phi_core; });
    t.add("phi_ring", "-", [](const SeriesSample& x) { return x.packing->phi_ring; });
    t.add("phi_top", "-", [](const SeriesSample& x) { return x.packing->phi_top; });
    t.add("phi_bottom", "-", [](const SeriesSample& x) { return x.packing->phi_bottom; });
  }
  return t;
}

ColumnTable<CycleSample> cycle_table() {
  ColumnTable<CycleSample> t;
  t.add("cycle", "-", [](const CycleSample& x) { return static_cast<double>(x.cycle); });
  t.add("time", "s", [](const CycleSample& x) { return x.time; });
  t.add("phi", "-", [](const CycleSample& x) { return x.packing.phi_core; });
  t.add("phi_bed", "-", [](const CycleSample& x) { return x.packing.phi_bed; });
  t.add("bed_height", "m", [](const CycleSample& x) { return x.packing.bed_height; });
  t.add("core_grains", "-", [](const CycleSample& x) { return x.packing.core_grains; });
  t.add("mean_temperature", "K", [](const CycleSample& x) { return x.mean_temperature; });
  // The bed outside the measuring cylinder, by region (analysis/cylinder_packing.hpp).
  t.add("phi_ring", "-", [](const CycleSample& x) { return x.packing.phi_ring; });
  t.add("phi_top", "-", [](const CycleSample& x) { return x.packing.phi_top; });
  t.add("phi_bottom", "-", [](const CycleSample& x) { return x.packing.phi_bottom; });
  return t;
}

std::string format_seconds(double s) {
  char buf[64];
  if (s < 120) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 7200) std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

RunRecorder::RunRecorder(const io::Case& c, const coupling::Scene& scene, std::filesystem::path out,
                         const RunOptions& options, RunIdentity identity, const RecorderState* resumed,
                         const io::RankShare& share)
    : c_(c),
      out_(std::move(out)),
      series_table_(series_table(scene, c.output.analysis.has_value(), c.output.packing.has_value())),
      cycle_table_(cycle_table()),
      options_(options),
      identity_(std::move(identity)),
      analysis_(c.output.analysis.has_value()),
      packing_(c.output.packing.has_value()),
      share_(share),
      study_(analysis_ ? c.output.analysis->force_distribution_times : std::vector<double>{},
             analysis_ ? c.output.analysis->bins : 2) {
  const MechanicsSystem& s = scene.mechanics;
  bool has_cycles = false;
  for (const auto& st : c.stages) {
    has_cycles |= st.cycle > 0;
    has_heat_stage_ |= st.type == io::StageSpec::Type::heat;
  }
  for (const auto& w : s.walls.planes) state_.wall_start.push_back(w.point);
  if (resumed) {
    // A resumed run keeps what its files held at the checkpoint and drops what came after it.
    state_ = *resumed;
    wall_before_ = resumed->wall_seconds;
    series_.emplace((out_ / "series.csv").string(), series_table_.headers(), resumed->series_rows);
    if (packing_ && has_cycles) {
      const io::SeriesTable rows = io::read_series((out_ / "cycles.csv").string());
      for (std::int64_t k = 0; k < resumed->cycle_rows; ++k) {
        const auto at = static_cast<std::size_t>(k);
        cycle_rows_.push_back({{"cycle", static_cast<int>(rows.column("cycle").at(at))}, {"time", rows.column("time").at(at)},
                               {"phi", rows.column("phi").at(at)}, {"phi_bed", rows.column("phi_bed").at(at)}});
      }
      cycles_.emplace((out_ / "cycles.csv").string(), cycle_table_.headers(), resumed->cycle_rows);
    }
    if (analysis_ && resumed->study_origin) {
      // The study sees again the frames it saw before the checkpoint.
      study_.set_origin(*resumed->study_origin);
      for (std::int64_t k = 0; k < resumed->frames; ++k) {
        const analysis::BedSnapshot snap = snapshot_of(io::read_frame((out_ / "frames.h5").string(), k));
        study_.add(snap, analysis::measure_bed(snap));
      }
    }
    resumed_frames_ = resumed->frames;
  } else {
    series_.emplace((out_ / "series.csv").string(), series_table_.headers());
    if (packing_ && has_cycles) cycles_.emplace((out_ / "cycles.csv").string(), cycle_table_.headers());
  }
  start_ = last_print_ = stage_clock_ = last_checkpoint_ = Clock::now();
}

void RunRecorder::open_frames(const coupling::Scene& scene) { frames_.open(out_, scene, resumed_frames_, share_); }

double RunRecorder::wall_seconds() const {
  return wall_before_ + std::chrono::duration<double>(Clock::now() - start_).count();
}

coupling::StageObserver RunRecorder::observer() {
  coupling::StageObserver o;
  // A line at every stage's start: the first relaxation of a heat stage can take a while before the
  // first progress line.
  o.stage_starting = [this](const coupling::Scene& sc, const io::StageSpec& stage) {
    if (options_.quiet) return;
    const bool relaxes = stage.type == io::StageSpec::Type::heat && sc.schedule.heat == coupling::HeatMode::split &&
                         sc.schedule.response == model::MechanicsMode::quasi_static;
    std::fprintf(stderr, "[%s] starting at t = %.6g s%s\n", stage.name.c_str(), sc.mechanics.time,
                 relaxes ? " (relaxing the packing first)" : "");
  };
  o.stage_end = [this](const coupling::Scene& sc, const io::StageSpec& stage) {
    if (cycles_ && stage.ends_cycle) write_cycle(sc, stage.cycle);
  };
  o.stage_begin = [this](const coupling::Scene& sc, const io::StageSpec& stage) { stage_begin(sc, stage); };
  o.sample = [this](const coupling::Scene& sc) { sample(sc); };
  o.frame = [this](const coupling::Scene& sc) { frame(sc); };
  o.progress = [this](const coupling::Scene& sc, const io::StageSpec& stage, double stage_start) {
    progress(sc, stage, stage_start);
  };
  o.checkpoint = [this](const coupling::Scene& sc, const coupling::StageCursor& cursor,
                        const std::vector<coupling::StageResult>& done, bool urgent) { checkpoint(sc, cursor, done, urgent); };
  o.progress_due = [this](){
    return !options_.quiet && Clock::now() - last_print_ >= std::chrono::seconds(1);
  };
  o.checkpoint_due = [this] {
    return std::chrono::duration<double>(Clock::now() - last_checkpoint_).count() >= options_.checkpoint_seconds;
  };
  return o;
}

void RunRecorder::write_cycle(const coupling::Scene& sc, int cycle) {
  const CycleSample x{cycle, sc.mechanics.time, measure_cylinder_bed(sc.mechanics, *c_.output.packing),
                      sc.thermal ? sc.thermal->bed_mean() : NAN};
  cycles_->write(cycle_table_.row(x));
  cycle_rows_.push_back({{"cycle", cycle}, {"time", x.time}, {"phi", x.packing.phi_core}, {"phi_bed", x.packing.phi_bed}});
}

void RunRecorder::stage_begin(const coupling::Scene& sc, const io::StageSpec& stage) {
  if (cycles_ && stage.cycle == 1 && !stage.ends_cycle) write_cycle(sc, 0);
  if (!analysis_ || study_.origin()) return;
  if (has_heat_stage_ && stage.type != io::StageSpec::Type::heat) return;
  const double t = sc.mechanics.time;
  study_.set_origin(t);
  if (state_.last_sample_time == t) state_.series_f0 = state_.last_sample_force;
}

std::pair<analysis::BedSnapshot, analysis::BedMeasures> RunRecorder::measure(const coupling::Scene& sc,
                                                                             const mechanics::ContactGraph& contacts) const {
  const analysis::BedSnapshot snap = snapshot_of(sc.mechanics, contacts, sc.thermal ? sc.thermal->temperature.data() : nullptr);
  return std::make_pair(snap, analysis::measure_bed(snap));
}

void RunRecorder::sample(const coupling::Scene& sc) {
  const MechanicsSystem& m = sc.mechanics;
  SeriesSample x;
  x.scene = &sc;
  x.contacts = &mechanics::current_contacts(m);
  x.wall_start = &state_.wall_start;
  x.kinetic_energy = mechanics::kinetic_energy(m);
  thermal::ThermalSample thermal;
  if (sc.thermal) {
    thermal = thermal::sample_thermal(*sc.thermal);
    x.thermal = &thermal;
  }
  analysis::BedMeasures bed;
  if (analysis_) {
    bed = measure(sc, *x.contacts).second;
    if (study_.origin() && m.time >= *study_.origin() && (!state_.series_f0 || m.time == *study_.origin()))
      state_.series_f0 = bed.mean_force;
    state_.last_sample_time = m.time;
    state_.last_sample_force = bed.mean_force;
    x.bed = {&bed, state_.series_f0};
  }
  analysis::CylinderPacking packing;
  if (packing_) {
    packing = measure_cylinder_bed(m, *c_.output.packing);
    x.packing = &packing;
  }
  series_table_.row(x, row_);
  series_->write(row_);
}

void RunRecorder::frame(const coupling::Scene& sc) {
  frames_.write(sc);
  if (analysis_) {
    const auto [snap, bed] = measure(sc, mechanics::current_contacts(sc.mechanics));
    study_.add(snap, bed);
  }
}

void RunRecorder::progress(const coupling::Scene& sc, const io::StageSpec& stage, double stage_start) {
  const MechanicsSystem& m = sc.mechanics;
  const auto now = Clock::now();
  if (stage.name != stage_running_) {
    stage_running_ = stage.name;
    stage_clock_ = now;
    return;  // a rate needs some time spent in the stage
  }
  if (options_.quiet) return;
  if (now - last_print_ < std::chrono::seconds(1)) return;
  last_print_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double rate = m.time / wall;  // simulated seconds per wall second
  const double left = std::max(0.0, stage_start + stage.duration - m.time);
  const bool open_ended = stage.type == io::StageSpec::Type::settle || stage.until_steady;
  if (stage.type == io::StageSpec::Type::heat) {
    const double stage_rate = (m.time - stage_start) / std::max(1e-9, std::chrono::duration<double>(now - stage_clock_).count());
    std::fprintf(stderr, "[%s] t = %.6g s  (%.3g sim-s per s)  stage ETA %s%s  <T> = %.6g K\n", stage.name.c_str(),
                 m.time, stage_rate, format_seconds(stage_rate > 0 ? left / stage_rate : 0.0).c_str(),
                 open_ended ? " at most" : "", sc.thermal->bed_mean());
    return;
  }
  std::fprintf(stderr, "[%s] t = %.6g s  (%.3g sim-s per s)  stage ETA %s%s  E_k = %.3g J\n", stage.name.c_str(),
               m.time, rate, format_seconds(rate > 0 ? left / rate : 0.0).c_str(), open_ended ? " at most" : "",
               mechanics::kinetic_energy(m));
}

// checkpoint.h5: the whole state, at every point the stage loop offers (throttled to one per
// options.checkpoint_seconds of wall time inside mechanics stages, where the state alone decides).
void RunRecorder::checkpoint(const coupling::Scene& sc, const coupling::StageCursor& cursor,
                             const std::vector<coupling::StageResult>& done, bool urgent) {
  const auto now = Clock::now();
  const bool mechanics_stage = cursor.mid_stage && c_.stages[cursor.stage].type != io::StageSpec::Type::heat;
  const bool throttled =
      mechanics_stage && !urgent && std::chrono::duration<double>(now - last_checkpoint_).count() < options_.checkpoint_seconds;
  if (!checkpoint_now(!throttled, share_)) return;  // on several ranks, every rank hears rank 0's answer
  io::CheckpointData d;  // the recorder's entries; the scene's and the progress's are write_run_checkpoint's
  d.texts["case_file"] = identity_.case_file;
  d.texts["case_text"] = identity_.case_text;
  d.texts["from_frames_digest"] = c_.particles.frame_digest;
  std::string joined;
  for (const std::string& o : identity_.overrides) joined += o + "\n";
  d.texts["overrides"] = joined;
  state_.study_origin = study_.origin();
  state_.wall_seconds = wall_before_ + std::chrono::duration<double>(now - start_).count();
  state_.series_rows = static_cast<std::int64_t>(series_->rows());
  state_.frames = static_cast<std::int64_t>(frames_.frames());
  state_.cycle_rows = static_cast<std::int64_t>(cycles_ ? cycles_->rows() : 0);
  io::SaveArchive archive(d);
  checkpoint_fields(archive, state_);
  write_run_checkpoint(out_, sc, cursor, done, std::move(d), share_);
  last_checkpoint_ = now;
  last_checkpoint_time_ = sc.mechanics.time;
  if (options_.stop_after_checkpoints > 0 && ++checkpoints_ == options_.stop_after_checkpoints) coupling::request_stop();
}

nlohmann::json RunRecorder::outputs_json() const {
  return {{"series", "series.csv"}, {"series_rows", series_->rows()}, {"frames", "frames.h5"},
          {"frame_count", frames_.frames()}, {"xdmf", "frames.xmf"}, {"checkpoint", "checkpoint.h5"}};
}

void RunRecorder::add_to_summary(nlohmann::json& j, const coupling::Scene& scene) const {
  if (analysis_ && study_.origin()) {
    j["analysis"] = study_json(study_.result(), *study_.origin());
    if (scene.thermal)
      j["analysis"]["steady_state_time"] = scene.thermal->steady_time ? nlohmann::json(*scene.thermal->steady_time - *study_.origin())
                                                                      : nlohmann::json(nullptr);
  }
  if (cycles_) j["cycles"] = cycle_rows_;
  j["outputs"] = outputs_json();
}

}  // namespace tpd::app
