// The case runner. Everything that can be wrong with the input is found before the output folder is
// touched; output files are flushed as they grow, and summary.json is written last (atomically).
#include "app/run_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <H5Cpp.h>
#include <nlohmann/json.hpp>

#include "analysis/cylinder_packing.hpp"
#include "app/bed_study_output.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/health_check.hpp"
#include "coupling/interrupt.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "io/case_error.hpp"
#include "io/checkpoint_file.hpp"
#include "io/frames_reader.hpp"
#include "io/frames_writer.hpp"
#include "io/series_reader.hpp"
#include "io/series_writer.hpp"
#include "io/write_error.hpp"
#include "mechanics/contact_graph.hpp"
#include "mechanics/observables.hpp"

namespace tpd::app {
namespace {

using Clock = std::chrono::steady_clock;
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
  for (double r : s.particles.radius) d_mean += 2.0 * r;
  d_mean /= std::max<std::size_t>(1, s.particles.size());
  return analysis::cylinder_packing(s.particles.position, s.particles.radius, cyl.axis_x, cyl.axis_y, cyl.radius, bottom,
                                    spec.gap * d_mean);
}

std::vector<std::string> series_columns(const coupling::Scene& scene, bool analysis, bool packing) {
  const MechanicsSystem& s = scene.mechanics;
  std::vector<std::string> cols = {"time [s]", "kinetic_energy [J]", "contacts [-]", "wall_contacts [-]",
                                   "mean_coordination [-]"};
  for (const auto& w : s.walls.planes) {
    cols.push_back(w.name + "_normal_force [N]");
    cols.push_back(w.name + "_offset [m]");
  }
  for (const auto& w : s.walls.cylinders) cols.push_back(w.name + "_vertical_force [N]");
  if (scene.thermal) {
    for (const char* c : {"mean_temperature [K]", "min_temperature [K]", "max_temperature [K]"}) cols.push_back(c);
    const auto names = coupling::wall_names(s);
    for (std::size_t w = 0; w < names.size(); ++w) {
      if (!scene.thermal->program[w]) continue;
      cols.push_back(names[w] + "_heat_rate [W]");
      cols.push_back(names[w] + "_heat [J]");
    }
    cols.push_back("energy_balance_residual [J]");
  }
  if (analysis)
    for (const std::string& col : bed_columns(!scene.thermal)) cols.push_back(col);
  if (packing) cols.insert(cols.end(), {"bed_height [m]", "phi_bed [-]", "phi_core [-]"});
  return cols;
}

nlohmann::json vec_json(const mechanics::Vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& j) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(2) << '\n';
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw io::WriteError("cannot write " + path.string() + " (is the disk full?)");
    }
  }
  std::filesystem::rename(tmp, path);
}

std::string format_seconds(double s) {
  char buf[64];
  if (s < 120) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 7200) std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

}  // namespace

int check_case(const RunOptions& options) {
  try {
    const io::Case c = io::load_case(options.case_file, options.overrides);
    const coupling::Scene scene = coupling::build_scene(c);
    const MechanicsSystem& s = scene.mechanics;
    std::string effects;
    for (std::size_t k = 0; k < static_cast<std::size_t>(model::Effect::count_); ++k)
      if (c.effects.test(k)) effects += (effects.empty() ? "" : ", ") + std::string(model::effect_name(static_cast<model::Effect>(k)));
    std::cout << options.case_file << ": ok\n  case " << c.name << ", " << c.dimension << "D, effects: " << effects
              << "\n  " << s.particles.size() << " particles, " << s.walls.count() << " walls, " << c.stages.size()
              << " stages, dt = " << s.dt << " s\n";
    if (c.particles.materials.size() > 1) {
      std::cout << "  materials:";
      for (std::size_t m = 0; m < c.particles.materials.size(); ++m)
        std::cout << (m ? "," : "") << " " << c.particles.materials[m] << " "
                  << std::count(s.particles.material.begin(), s.particles.material.end(), m);
      std::cout << " grains\n";
    }
    if (scene.thermal) {
      std::cout << "  conduction: " << scene.thermal->integrator->describe() << ", "
                << scene.thermal->network.edges.size() << " conducting contacts now\n";
    }
    return 0;
  } catch (const io::CaseError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
}

namespace {

int run_case_here(const RunOptions& options) {
  io::Case c;
  std::optional<coupling::Scene> system;
  const bool resuming = !options.resume_dir.empty();
  io::CheckpointData resumed;
  std::vector<std::string> overrides = options.overrides;
  std::string case_file = options.case_file, case_text;
  std::optional<coupling::StageCursor> resumed_cursor;
  std::vector<coupling::StageResult> resumed_results;
  try {
    if (resuming) {
      // The case as the run read it (its text, file name and --set overrides), whatever the file says now.
      const std::filesystem::path checkpoint = std::filesystem::path(options.resume_dir) / "checkpoint.h5";
      std::error_code exists_ec;
      if (!std::filesystem::exists(checkpoint, exists_ec))
        throw io::CaseError(options.resume_dir + " holds no checkpoint.h5: the run was stopped before its first checkpoint "
                            "(or this is not a run folder), so there is nothing to go on from. Start it again: tpd run "
                            "CASE.toml --out " + options.resume_dir + " --force");
      resumed = io::read_checkpoint(checkpoint.string());
      if (std::filesystem::exists(std::filesystem::path(options.resume_dir) / "summary.json")) {
        std::ifstream js(std::filesystem::path(options.resume_dir) / "summary.json");
        const nlohmann::json j = nlohmann::json::parse(js, nullptr, false);
        if (j.is_object() && j.contains("interrupted") && !j["interrupted"].get<bool>()) {
          std::fprintf(stderr, "%s: the run has finished; nothing to resume\n", options.resume_dir.c_str());
          return 0;
        }
      }
      case_file = resumed.text("case_file");
      case_text = resumed.text("case_text");
      overrides.clear();
      std::stringstream lines(resumed.text("overrides"));
      for (std::string line; std::getline(lines, line);) overrides.push_back(line);
    } else {
      case_text = io::read_case_text(case_file);
    }
    c = io::parse_case(case_text, case_file, overrides);
    if (resuming && resumed.texts.count("from_frames_digest") &&
        resumed.text("from_frames_digest") != c.particles.frame_digest)
      throw io::CaseError(c.particles.from_frames + " (particles.from_frames) has changed since the run began: the frame it "
                          "started from is not the same, so the resumed run would not continue it. Put the file back, "
                          "or start the run again (tpd run " + case_file + " --force)");
    system.emplace(coupling::build_scene(c));
    if (resuming) {
      // Everything the resumed run takes from the checkpoint is checked here, before anything is written.
      coupling::restore_scene(*system, resumed);
      resumed_cursor = coupling::restore_cursor(resumed);
      resumed_results = coupling::restore_results(resumed);
      const std::size_t planes = system->mechanics.walls.planes.size();
      if (resumed_cursor->stage > c.stages.size() || resumed.integer("run/counts").size() != 3 ||
          resumed.real("run/values").size() != 4 || resumed.real("run/study_origin").size() != 1 ||
          resumed.real("run/wall_start").size() != 3 * planes)
        throw io::CaseError("the run's progress (cursor, counts, wall starts) does not fit its case");
      for (std::int64_t k : resumed.integer("run/counts"))
        if (k < 0) throw io::CaseError("the run's output counts are negative");
    }
  } catch (const io::CaseError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::logic_error& e) {  // an entry of the checkpoint shorter than its reader expects
    std::cerr << "error: " << options.resume_dir << "/checkpoint.h5 is damaged (" << e.what() << "); start the run again\n";
    return 2;
  }
  coupling::Scene& scene = *system;
  MechanicsSystem& s = scene.mechanics;
  s.threads = options.threads;
  const std::filesystem::path out = resuming ? std::filesystem::path(options.resume_dir)
                                    : options.out_dir.empty() ? std::filesystem::path("runs") / c.name
                                                              : std::filesystem::path(options.out_dir);
  std::error_code ec;
  // An earlier run's outputs are never replaced silently: only with --force, and then only those files.
  const char* outputs[] = {"summary.json", "series.csv", "frames.h5", "frames.xmf", "cycles.csv", "cycles.fit.json",
                           "cycles.phi.fit.json", "cycles.phi_bed.fit.json", "series.fit.json", "checkpoint.h5", "analysis.csv", "analysis.json",
                           // what a killed run can leave half-written
                           "checkpoint.h5.tmp", "summary.json.tmp", "frames.xmf.tmp", "series.csv.tmp"};
  for (const char* name : outputs) {
    if (resuming) break;
    const std::filesystem::path f = out / name;
    if (!std::filesystem::exists(f, ec)) continue;
    if (!options.force) {
      std::cerr << "error: " << out.string() << " holds an earlier run (" << name
                << "); pass --force to replace its outputs, or choose another folder with --out\n";
      return 2;
    }
    if (!options.quiet) std::cerr << "replacing " << f.string() << " (--force)\n";
    std::filesystem::remove(f, ec);
    if (ec) {
      std::cerr << "error: cannot remove " << f << ": " << ec.message() << '\n';
      return 2;
    }
  }
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::cerr << "error: cannot create the output folder " << out << ": " << ec.message() << '\n';
    return 2;
  }

  coupling::install_interrupt_handler();
  const bool analysis = c.output.analysis.has_value();
  const bool packing = c.output.packing.has_value();
  // A resumed run keeps what its files held at the checkpoint and drops what came after it.
  const std::vector<std::int64_t> kept = resuming ? resumed.integer("run/counts") : std::vector<std::int64_t>{0, 0, 0};
  std::optional<io::SeriesWriter> series_writer;
  std::optional<io::SeriesWriter> cycles;  // one row per completed thermal cycle (and cycle 0), with [output.packing]
  std::optional<io::FramesWriter> frames_writer;
  bool has_cycles = false;
  for (const auto& st : c.stages) has_cycles |= st.cycle > 0;
  const std::vector<std::string> cycle_columns = {"cycle [-]", "time [s]", "phi [-]", "phi_bed [-]", "bed_height [m]",
                                                  "core_grains [-]", "mean_temperature [K]"};
  nlohmann::json cycle_rows = nlohmann::json::array();
  // The bed study ([output.analysis]) counts from the start of the first heat stage, or of the run.
  analysis::HeatingStudy study(analysis ? c.output.analysis->force_distribution_times : std::vector<double>{},
                               analysis ? c.output.analysis->bins : 2);
  try {
    if (resuming) {
      series_writer.emplace((out / "series.csv").string(), series_columns(scene, analysis, packing), kept.at(0));
      if (packing && has_cycles) {
        const io::SeriesTable rows = io::read_series((out / "cycles.csv").string());
        for (std::int64_t k = 0; k < kept.at(2); ++k) {
          const auto at = static_cast<std::size_t>(k);
          cycle_rows.push_back({{"cycle", static_cast<int>(rows.column("cycle").at(at))}, {"time", rows.column("time").at(at)},
                                {"phi", rows.column("phi").at(at)}, {"phi_bed", rows.column("phi_bed").at(at)}});
        }
        cycles.emplace((out / "cycles.csv").string(), cycle_columns, kept.at(2));
      }
      const double origin = resumed.real("run/study_origin").at(0);
      if (analysis && !std::isnan(origin)) {
        // The study sees again the frames it saw before the checkpoint.
        study.set_origin(origin);
        for (std::int64_t k = 0; k < kept.at(1); ++k) {
          const analysis::BedSnapshot snap = snapshot_of(io::read_frame((out / "frames.h5").string(), k));
          study.add(snap, analysis::measure_bed(snap));
        }
      }
      frames_writer.emplace((out / "frames.h5").string(), (out / "frames.xmf").string(), s, scene.thermal.has_value(),
                            static_cast<std::size_t>(kept.at(1)));
    } else {
      series_writer.emplace((out / "series.csv").string(), series_columns(scene, analysis, packing));
      if (packing && has_cycles) cycles.emplace((out / "cycles.csv").string(), cycle_columns);
      frames_writer.emplace((out / "frames.h5").string(), (out / "frames.xmf").string(), s, coupling::wall_names(s),
                            scene.thermal.has_value());
    }
  } catch (const std::exception& e) {  // files that do not fit the checkpoint
    std::cerr << "error: " << out.string() << ": " << e.what() << '\n';
    return 2;
  }
  io::SeriesWriter& series = *series_writer;
  io::FramesWriter& frames = *frames_writer;
  auto write_cycle = [&](const coupling::Scene& sc, int cycle) {
    const analysis::CylinderPacking p = measure_cylinder_bed(sc.mechanics, *c.output.packing);
    const double T = sc.thermal ? sc.thermal->temperature.mean() : NAN;
    cycles->write({static_cast<double>(cycle), sc.mechanics.time, p.phi_core, p.phi_bed, p.bed_height, p.core_grains, T});
    cycle_rows.push_back({{"cycle", cycle}, {"time", sc.mechanics.time}, {"phi", p.phi_core}, {"phi_bed", p.phi_bed}});
  };
  std::vector<mechanics::Vec3> wall_start;  // [m] where the plane walls stood when the run began
  for (const auto& w : s.walls.planes) wall_start.push_back(w.point);
  if (resuming) {
    const auto& flat = resumed.real("run/wall_start");
    for (std::size_t w = 0; w < wall_start.size(); ++w) wall_start[w] = {flat.at(3 * w), flat.at(3 * w + 1), flat.at(3 * w + 2)};
  }

  const auto wall_clock_start = Clock::now();
  auto last_print = wall_clock_start;
  auto stage_clock = wall_clock_start;
  std::string stage_running;
  bool has_heat_stage = false;
  for (const auto& st : c.stages) has_heat_stage |= st.type == io::StageSpec::Type::heat;
  std::optional<double> series_f0;       // [N] <F> at the study's origin, for the series' ratio column
  double last_sample_time = -1.0, last_sample_force = 0.0;  // [s], [N]
  double wall_before = 0.0;  // [s] wall time of the run before it was resumed
  if (resuming) {
    const auto& run = resumed.real("run/values");
    series_f0 = std::isnan(run.at(0)) ? std::nullopt : std::optional<double>(run.at(0));
    last_sample_time = run.at(1);
    last_sample_force = run.at(2);
    wall_before = run.at(3);
  }
  auto measure = [&](const coupling::Scene& sc, const mechanics::ContactGraph& contacts) {
    const analysis::BedSnapshot snap =
        snapshot_of(sc.mechanics, contacts, sc.thermal ? sc.thermal->temperature.data() : nullptr);
    return std::make_pair(snap, analysis::measure_bed(snap));
  };

  coupling::StageObserver observer;
  // A line at every stage's start: the first relaxation of a heat stage can take a while before the
  // first progress line.
  observer.stage_starting = [&](const coupling::Scene& sc, const io::StageSpec& stage) {
    if (options.quiet) return;
    const bool relaxes = stage.type == io::StageSpec::Type::heat && sc.schedule.heat == coupling::HeatMode::split &&
                         sc.schedule.response == model::MechanicsMode::quasi_static;
    std::fprintf(stderr, "[%s] starting at t = %.6g s%s\n", stage.name.c_str(), sc.mechanics.time,
                 relaxes ? " (relaxing the packing first)" : "");
  };
  observer.stage_end = [&](const coupling::Scene& sc, const io::StageSpec& stage) {
    if (cycles && stage.ends_cycle) write_cycle(sc, stage.cycle);
  };
  observer.stage_begin = [&](const coupling::Scene& sc, const io::StageSpec& stage) {
    if (cycles && stage.cycle == 1 && !stage.ends_cycle) write_cycle(sc, 0);
    if (!analysis || study.origin()) return;
    if (has_heat_stage && stage.type != io::StageSpec::Type::heat) return;
    const double t = sc.mechanics.time;
    study.set_origin(t);
    if (last_sample_time == t) series_f0 = last_sample_force;
  };
  observer.sample = [&](const coupling::Scene& sc) {
    const MechanicsSystem& m = sc.mechanics;
    const mechanics::ContactGraph& contacts = mechanics::current_contacts(m);
    std::vector<double> row = {m.time, mechanics::kinetic_energy(m), static_cast<double>(contacts.pairs),
                               static_cast<double>(contacts.wall_contacts()), contacts.mean_coordination()};
    for (std::size_t w = 0; w < m.walls.planes.size(); ++w) {
      const auto& wall = m.walls.planes[w];
      row.push_back(-dot(wall.force, wall.normal));
      row.push_back(dot(wall.point - wall_start[w], wall.normal));
    }
    for (const auto& wall : m.walls.cylinders) row.push_back(wall.force.z);
    if (sc.thermal) {
      const coupling::ThermalState& th = *sc.thermal;
      const coupling::ThermalSample t = coupling::sample_thermal(th);
      row.insert(row.end(), {t.mean, t.min, t.max});
      for (std::size_t w = 0; w < th.program.size(); ++w) {
        if (!th.program[w]) continue;
        row.push_back(t.wall_heat[w]);
        row.push_back(th.wall_energy[w]);
      }
      row.push_back(t.energy_residual);
    }
    if (analysis) {
      const analysis::BedMeasures bed = measure(sc, contacts).second;
      if (study.origin() && m.time >= *study.origin() && (!series_f0 || m.time == *study.origin()))
        series_f0 = bed.mean_force;
      last_sample_time = m.time;
      last_sample_force = bed.mean_force;
      for (double v : bed_row(bed, series_f0, !sc.thermal)) row.push_back(v);
    }
    if (packing) {
      const analysis::CylinderPacking p = measure_cylinder_bed(m, *c.output.packing);
      row.insert(row.end(), {p.bed_height, p.phi_bed, p.phi_core});
    }
    series.write(row);
  };
  observer.frame = [&](const coupling::Scene& sc) {
    const mechanics::ContactGraph& contacts = mechanics::current_contacts(sc.mechanics);
    frames.write(sc.mechanics, contacts, sc.thermal ? sc.thermal->temperature.data() : nullptr);
    if (analysis) {
      const auto [snap, bed] = measure(sc, contacts);
      study.add(snap, bed);
    }
  };
  observer.progress = [&](const coupling::Scene& sc, const io::StageSpec& stage, double stage_start) {
    const MechanicsSystem& m = sc.mechanics;
    const auto now = Clock::now();
    if (stage.name != stage_running) {
      stage_running = stage.name;
      stage_clock = now;
      return;  // a rate needs some time spent in the stage
    }
    if (options.quiet) return;
    if (now - last_print < std::chrono::seconds(1)) return;
    last_print = now;
    const double wall = std::chrono::duration<double>(now - wall_clock_start).count();
    const double rate = m.time / wall;  // simulated seconds per wall second
    const double left = std::max(0.0, stage_start + stage.duration - m.time);
    const bool open_ended = stage.type == io::StageSpec::Type::settle || stage.until_steady;
    if (stage.type == io::StageSpec::Type::heat) {
      const double stage_rate = (m.time - stage_start) / std::max(1e-9, std::chrono::duration<double>(now - stage_clock).count());
      std::fprintf(stderr, "[%s] t = %.6g s  (%.3g sim-s per s)  stage ETA %s%s  <T> = %.6g K\n", stage.name.c_str(),
                   m.time, stage_rate, format_seconds(stage_rate > 0 ? left / stage_rate : 0.0).c_str(),
                   open_ended ? " at most" : "", sc.thermal->temperature.mean());
      return;
    }
    std::fprintf(stderr, "[%s] t = %.6g s  (%.3g sim-s per s)  stage ETA %s%s  E_k = %.3g J\n", stage.name.c_str(),
                 m.time, rate, format_seconds(rate > 0 ? left / rate : 0.0).c_str(), open_ended ? " at most" : "",
                 mechanics::kinetic_energy(m));
  };

  // checkpoint.h5: the whole state, at every point the stage loop offers (throttled to one per
  // options.checkpoint_seconds of wall time inside mechanics stages, where the state alone decides).
  long checkpoints = 0;
  auto last_checkpoint = Clock::now();
  std::optional<double> last_checkpoint_time;  // [s] simulated time of the last checkpoint written
  observer.checkpoint = [&](const coupling::Scene& sc, const coupling::StageCursor& cursor,
                            const std::vector<coupling::StageResult>& done, bool urgent) {
    const auto now = Clock::now();
    const bool mechanics_stage = cursor.mid_stage && c.stages[cursor.stage].type != io::StageSpec::Type::heat;
    if (mechanics_stage && !urgent && std::chrono::duration<double>(now - last_checkpoint).count() < options.checkpoint_seconds)
      return;
    io::CheckpointData d;
    coupling::capture_scene(sc, d);
    coupling::capture_progress(cursor, done, d);
    d.texts["case_file"] = case_file;
    d.texts["case_text"] = case_text;
    d.texts["from_frames_digest"] = c.particles.frame_digest;
    std::string joined;
    for (const std::string& o : overrides) joined += o + "\n";
    d.texts["overrides"] = joined;
    std::vector<double> start;
    for (const auto& x : wall_start) start.insert(start.end(), {x.x, x.y, x.z});
    d.reals["run/wall_start"] = start;
    d.reals["run/study_origin"] = {study.origin() ? *study.origin() : NAN};
    d.reals["run/values"] = {series_f0 ? *series_f0 : NAN, last_sample_time, last_sample_force,
                             wall_before + std::chrono::duration<double>(now - wall_clock_start).count()};
    d.integers["run/counts"] = {static_cast<std::int64_t>(series.rows()), static_cast<std::int64_t>(frames.frames()),
                                static_cast<std::int64_t>(cycles ? cycles->rows() : 0)};
    io::write_checkpoint((out / "checkpoint.h5").string(), d);
    last_checkpoint = now;
    last_checkpoint_time = sc.mechanics.time;
    if (options.stop_after_checkpoints > 0 && ++checkpoints == options.stop_after_checkpoints) coupling::request_stop();
  };

  std::vector<coupling::StageResult> results;
  std::optional<coupling::StageCursor> cursor;
  if (resuming) {
    cursor = resumed_cursor;
    if (!options.quiet)
      std::fprintf(stderr, "%s: resuming at t = %.6g s, stage %zu of %zu%s\n", c.name.c_str(), s.time, cursor->stage + 1,
                   c.stages.size(), cursor->mid_stage ? " (in the middle)" : "");
  }
  try {
    results = coupling::run_stages(scene, c, observer, cursor ? &*cursor : nullptr,
                                   resuming ? resumed_results : std::vector<coupling::StageResult>{});
  } catch (const coupling::Diverged& e) {
    // A broken state: nothing of it was written; summary.json says so and the last good checkpoint stays.
    const double wall = wall_before + std::chrono::duration<double>(Clock::now() - wall_clock_start).count();
    nlohmann::json j;
    j["case"] = c.name;
    j["case_file"] = c.file;
    j["overrides"] = c.overrides;
    j["status"] = "diverged";
    j["error"] = e.what();
    j["interrupted"] = false;
    j["resumed"] = resuming;
    j["wall_time"] = wall;
    j["last_good_checkpoint_time"] = last_checkpoint_time ? nlohmann::json(*last_checkpoint_time) : nlohmann::json(nullptr);
    j["outputs"] = {{"series", "series.csv"}, {"series_rows", series.rows()}, {"frames", "frames.h5"},
                    {"frame_count", frames.frames()}, {"xdmf", "frames.xmf"}, {"checkpoint", "checkpoint.h5"}};
    write_json_atomically(out / "summary.json", j);
    std::cerr << "error: " << e.what() << '\n';
    if (last_checkpoint_time)
      std::fprintf(stderr, "the outputs in %s hold the run up to its last healthy state; checkpoint.h5 is from t = %.6g s\n",
                   out.string().c_str(), *last_checkpoint_time);
    return 3;
  } catch (const io::WriteError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::runtime_error& e) {
    // A solver failure: say what failed and when; what was written so far stays.
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  } catch (const H5::Exception& e) {
    std::cerr << "error: writing the outputs in " << out.string() << " failed: " << e.getDetailMsg() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  const double wall_seconds = wall_before + std::chrono::duration<double>(Clock::now() - wall_clock_start).count();
  const bool interrupted = !results.empty() && results.back().ended_by == coupling::StageEnd::interrupted;

  const mechanics::ContactGraph& contacts = mechanics::current_contacts(s);
  nlohmann::json j;
  j["case"] = c.name;
  j["case_file"] = c.file;
  j["overrides"] = c.overrides;
  j["dimension"] = c.dimension;
  std::vector<std::string> effects;
  for (std::size_t k = 0; k < static_cast<std::size_t>(model::Effect::count_); ++k)
    if (c.effects.test(k)) effects.emplace_back(model::effect_name(static_cast<model::Effect>(k)));
  j["effects"] = effects;
  j["counts"] = {{"particles", s.particles.size()}, {"walls", s.walls.count()}, {"stages", c.stages.size()}};
  j["time_step"] = s.dt;
  j["threads"] = s.threads;
  j["simulated_time"] = s.time;
  j["wall_time"] = wall_seconds;
  j["steps"] = s.steps;
  j["particle_steps_per_second"] = wall_seconds > 0 ? static_cast<double>(s.steps) * s.particles.size() / wall_seconds : 0.0;
  j["neighbor_rebuilds"] = s.neighbors.rebuilds();
  j["final_kinetic_energy"] = mechanics::kinetic_energy(s);
  j["contacts"] = {{"particle_pairs", contacts.pairs}, {"wall_contacts", contacts.wall_contacts()}};
  j["mean_coordination"] = contacts.mean_coordination();
  j["status"] = interrupted ? "interrupted" : "done";
  j["interrupted"] = interrupted;
  j["resumed"] = resuming;
  nlohmann::json walls = nlohmann::json::object();
  for (const auto& w : s.walls.planes)
    walls[w.name] = {{"force", vec_json(w.force)}, {"normal_force", -dot(w.force, w.normal)}, {"point", vec_json(w.point)}};
  for (const auto& w : s.walls.cylinders) walls[w.name] = {{"force", vec_json(w.force)}};
  j["walls"] = walls;
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& r : results)
    stages.push_back({{"name", r.name}, {"type", coupling::name_of(r.type)}, {"ended_by", coupling::name_of(r.ended_by)}, {"start_time", r.start_time},
                      {"end_time", r.end_time}, {"steps", r.steps}, {"kinetic_energy", r.kinetic_energy}});
  j["stages"] = stages;
  // The schedule the run executed (coupling/schedule.hpp), by name.
  const coupling::Schedule& schedule = scene.schedule;
  std::vector<std::string> mechanics_step, heat_stage;
  for (coupling::MechanicsOp op : schedule.mechanics_step) mechanics_step.push_back(coupling::name_of(op, schedule.force_model));
  for (coupling::MacroOp op : schedule.macro_step) heat_stage.push_back(coupling::name_of(op, schedule.response));
  j["schedule"] = {{"mechanics_step", mechanics_step}, {"heat", coupling::name_of(schedule.heat)}, {"heat_stage", heat_stage}};
  if (scene.expansion) {
    const coupling::SplitStats& st = scene.expansion->stats;
    const io::CouplingSpec& cp = scene.expansion->spec;
    j["coupling"] = {{"splitting", model::name_of(cp.splitting)},
                     {"mechanics", model::name_of(cp.mechanics)},
                     {"adaptive", cp.adaptive},
                     {"cvode_after_rebuild", cp.reinit_after_rebuild ? "reinit" : "carry_on"},
                     {"force_criterion", mechanics::name_of(cp.force_criterion)},
                     {"relaxation", {{"method", mechanics::name_of(cp.relaxation)},
                                     {"density_scaling", cp.relaxation != mechanics::RelaxMethod::damped && cp.density_scaling},
                                     {"relaxations", st.relaxations},
                                     {"substeps", st.substeps},
                                     {"newton_steps", st.iterations},
                                     {"linear_solves", st.linear_solves},
                                     {"finished_by_fire", st.fire_finishes},
                                     {"max_unbalanced", st.max_unbalanced},
                                     {"unconverged", st.unconverged}}},
                     {"macro_steps", st.macro_steps},
                     {"mechanics_substeps", st.substeps},
                     {"mean_substeps_per_macro_step", st.macro_steps ? double(st.substeps) / st.macro_steps : 0.0},
                     {"max_substeps_per_macro_step", st.max_substeps},
                     {"unconverged_relaxations", st.unconverged},
                     {"max_unbalanced_force_ratio", st.max_unbalanced},
                     {"macro_step_min", st.min_step},
                     {"macro_step_max", st.max_step},
                     {"thermal_steps", st.thermal_steps}};
  }
  if (scene.thermal) {
    coupling::ThermalState& th = *scene.thermal;
    th.follow(s, s.time);
    const coupling::ThermalSample t = coupling::sample_thermal(th);
    const thermal::IntegratorStats st = th.total_stats();
    nlohmann::json heat = nlohmann::json::object();
    const auto names = coupling::wall_names(s);
    for (std::size_t w = 0; w < names.size(); ++w)
      if (th.program[w])
        heat[names[w]] = {{"temperature", th.wall_temperatures(s.time)[w]}, {"heat_rate", t.wall_heat[w]},
                          {"heat", th.wall_energy[w]}};
    j["thermal"] = {{"integrator", th.integrator->describe()},
                    {"temperature", {{"mean", t.mean}, {"min", t.min}, {"max", t.max}}},
                    {"walls", heat},
                    {"energy_balance_residual", t.energy_residual},
                    {"steady_state_time", th.steady_time ? nlohmann::json(*th.steady_time) : nlohmann::json(nullptr)},
                    {"solver", {{"steps", st.steps}, {"rhs_evaluations", st.rhs_evaluations},
                                {"linear_setups", st.linear_setups}, {"linear_iterations", st.linear_iterations},
                                {"error_test_failures", st.error_test_failures},
                                {"nonlinear_failures", st.nonlinear_failures}, {"restarts", st.restarts},
                                {"failed_carry_ons", st.failed_carry_ons}}},
                    // The heat operator's updates since the process started (thermal/heat_operator.hpp).
                    {"operator", {{"pattern_rebuilds", th.op.pattern_rebuilds()}, {"value_updates", th.op.value_updates()}}}};
  }
  if (analysis && study.origin()) {
    j["analysis"] = study_json(study.result(), *study.origin());
    if (scene.thermal)
      j["analysis"]["steady_state_time"] = scene.thermal->steady_time ? nlohmann::json(*scene.thermal->steady_time - *study.origin())
                                                                      : nlohmann::json(nullptr);
  }
  if (cycles) j["cycles"] = cycle_rows;
  j["outputs"] = {{"series", "series.csv"}, {"series_rows", series.rows()}, {"frames", "frames.h5"},
                  {"frame_count", frames.frames()}, {"xdmf", "frames.xmf"}, {"checkpoint", "checkpoint.h5"}};
  write_json_atomically(out / "summary.json", j);
  if (!options.quiet)
    std::fprintf(stderr, "%s: %s, %.4g s simulated in %s, %llu steps; output in %s\n", c.name.c_str(),
                 interrupted ? "interrupted" : "done", s.time, format_seconds(wall_seconds).c_str(),
                 static_cast<unsigned long long>(s.steps), out.string().c_str());
  if (interrupted && std::filesystem::exists(out / "checkpoint.h5"))
    std::fprintf(stderr, "go on with: tpd run --resume %s\n", out.string().c_str());
  else if (interrupted)
    std::fprintf(stderr, "stopped before the first checkpoint, so there is nothing to resume: run it again with --force\n");
  return interrupted ? 130 : 0;
}

}  // namespace

// Whatever the run could not write (its last summary included) is an exit code, not an exception.
int run_case(const RunOptions& options) {
  try {
    return run_case_here(options);
  } catch (const io::WriteError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const H5::Exception& e) {
    std::cerr << "error: writing the outputs failed: " << e.getDetailMsg() << '\n';
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace tpd::app
