// The case runner. Everything that can be wrong with the input is found before the output folder is
// touched; output files are flushed as they grow (app/run_recorder.hpp), and summary.json is written last
// (atomically, app/run_summary.hpp).
#include "app/run_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/interrupt_handler.hpp"
#include "app/run_checkpoint.hpp"
#include "app/run_ranks.hpp"
#include "app/run_recorder.hpp"
#include "app/run_summary.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/health_check.hpp"
#include "coupling/stop_request.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "io/case_error.hpp"
#include "io/checkpoint_archive.hpp"
#include "io/checkpoint_file.hpp"
#include "io/h5.hpp"
#include "io/write_error.hpp"
#include "numerics/mpi_session.hpp"

namespace tpd::app {
namespace {

using mechanics::MechanicsSystem;

// The output folder's guard: an earlier run's outputs are never replaced silently, only with --force, and
// then only those files. Returns 0, or 2 after saying why.
int prepare_output_folder(const std::filesystem::path& out, const RunOptions& options, bool resuming) {
  std::error_code ec;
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
  return 0;
}

// What a run starts from: its case (read from the file, or as a resumed run read it), the scene, and for a
// resumed run the checkpoint with the stage cursor and the results so far.
struct LoadedRun {
  io::Case c;
  std::optional<coupling::Scene> scene;
  bool resuming = false;
  io::CheckpointData resumed;
  std::optional<RecorderState> recorder_state;  // resuming: the recorder's state at the checkpoint
  RunIdentity identity;
  std::optional<coupling::StageCursor> cursor;
  std::vector<coupling::StageResult> results;
};

// A resumed run whose --set repeats a block more often must find the stages it has done where they
// were: a block that other stages follow cannot grow once the run is past it (names differ).
void check_stages_done(const io::Case& c, const std::vector<coupling::StageResult>& done,
                       const std::vector<std::string>& more) {
  for (std::size_t k = 0; k < done.size(); ++k)
    if (k >= c.stages.size() || c.stages[k].name != done[k].name)
      throw io::CaseError("the run's stage " + std::to_string(k) + " was " + done[k].name + ", the resumed case has " +
                          (k < c.stages.size() ? c.stages[k].name : std::string("no such stage")) +
                          (more.empty() ? std::string() : " (after --set " + more.front() + ")") +
                          ": only the last block of stages can be repeated more often once the run is past it");
}

// Reads and checks everything before the output folder is touched. Returns an exit code when the run ends
// here (2: bad input or a damaged checkpoint; 0: a finished run asked to resume), nothing otherwise.
std::optional<int> load_run(const RunOptions& options, LoadedRun& run, const RankRun& ranks) {
  io::Case& c = run.c;
  std::optional<coupling::Scene>& system = run.scene;
  const bool resuming = run.resuming = !options.resume_dir.empty();
  io::CheckpointData& resumed = run.resumed;
  std::vector<std::string>& overrides = run.identity.overrides;
  overrides = options.overrides;
  std::string& case_file = run.identity.case_file;
  std::string& case_text = run.identity.case_text;
  case_file = options.case_file;
  std::optional<coupling::StageCursor>& resumed_cursor = run.cursor;
  std::vector<coupling::StageResult>& resumed_results = run.results;
  bool finished = false;  // summary.json says the run ended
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
          finished = true;
          if (!options.overrides.empty() && j.value("status", std::string()) == "diverged")
            throw io::CaseError(options.resume_dir + " holds a run that diverged (summary.json): going on from its last "
                                "checkpoint would repeat the divergence. Change the case and start it again (tpd run "
                                "CASE.toml --out " + options.resume_dir + " --force)");
          if (options.overrides.empty()) {
            std::fprintf(stderr, "%s: the run has finished; nothing to resume\n", options.resume_dir.c_str());
            return 0;  // nothing to do
          }
        }
      }
      case_file = resumed.text("case_file");
      case_text = resumed.text("case_text");
      overrides.clear();
      std::stringstream lines(resumed.text("overrides"));
      for (std::string line; std::getline(lines, line);) overrides.push_back(line);
      // More repetitions of a repeated block (stages.N.count=M, the only --set main.cpp lets through with
      // --resume): applied after the run's own overrides, so they win.
      for (const std::string& more : options.overrides) overrides.push_back(more);
    } else {
      case_text = io::read_case_text(case_file);
    }
    c = io::parse_case(case_text, case_file, overrides);
    share_heat_solve(c, ranks);  // several ranks: the heat solve on all of them
    if (resuming && resumed.texts.count("from_frames_digest") &&
        resumed.text("from_frames_digest") != c.particles.frame_digest)
      throw io::CaseError(c.particles.from_frames + " (particles.from_frames) has changed since the run began: the frame it "
                          "started from is not the same, so the resumed run would not continue it. Put the file back, "
                          "or start the run again (tpd run " + case_file + " --force)");
    system.emplace(coupling::build_scene(c));
    system->decomposed = ranks.shared();  // several ranks: the mechanics stages decomposed in space
    if (resuming) {
      // Everything the resumed run takes from the checkpoint is checked here, before anything is written.
      coupling::restore_scene(*system, resumed);
      resumed_cursor = coupling::restore_cursor(resumed);
      resumed_results = coupling::restore_results(resumed);
      if (resumed_cursor->stage > c.stages.size())
        throw io::CaseError(options.overrides.empty()
                                ? "the run's progress (its stage cursor) does not fit its case"
                                : "the run has done " + std::to_string(resumed_cursor->stage) + " stages, more than the " +
                                      std::to_string(c.stages.size()) + " that --set " + options.overrides.front() +
                                      " leaves: a resumed run can repeat a block more often, not less");
      check_stages_done(c, resumed_results, options.overrides);
      if (finished && resumed_cursor->stage == c.stages.size()) {
        std::fprintf(stderr, "%s: the run has finished all %zu stages; nothing to resume\n", options.resume_dir.c_str(),
                     c.stages.size());
        return 0;
      }
      RecorderState& st = run.recorder_state.emplace();
      st.wall_start.resize(system->mechanics.walls.planes.size());
      io::LoadArchive archive(resumed);
      checkpoint_fields(archive, st);
      if (!st.counts_valid()) throw io::CaseError("the run's output counts are negative");
    }
  } catch (const io::CaseError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::logic_error& e) {  // an entry of the checkpoint shorter than its reader expects
    std::cerr << "error: " << options.resume_dir << "/checkpoint.h5 is damaged (" << e.what() << "); start the run again\n";
    return 2;
  }
  return std::nullopt;
}

// A failure that only this rank may have met (writing the outputs, on rank 0): with several ranks the
// others may be waiting in a collective, so they are ended too. Returns `code`.
int end_alone(int code, const RankRun& ranks) {
  if (ranks.shared()) numerics::abort_other_ranks(code);
  return code;
}

// A rank other than 0: the same stages, writing its share of each frame and checkpoint (collective writes:
// app/run_frames.hpp, app/run_checkpoint.hpp) and nothing else. A divergence is every rank's (the state is
// the same everywhere) and rank 0 reports it; any other failure here may be this rank's alone.
int follow_run(coupling::Scene& scene, const io::Case& c, LoadedRun& run, const RankRun& ranks,
               const std::filesystem::path& out, RunFrames& frames) {
  const io::RankShare& share = ranks;
  try {
    coupling::StageObserver observer = coupling::silent_observer();
    observer.frame = [&frames](const coupling::Scene& sc) { frames.write(sc); };
    observer.checkpoint = [&](const coupling::Scene& sc, const coupling::StageCursor& cursor,
                              const std::vector<coupling::StageResult>& done, bool) {
      if (checkpoint_now(false, share)) write_run_checkpoint(out, sc, cursor, done, {}, share);  // rank 0 decides
    };
    const std::vector<coupling::StageResult> results =
        coupling::run_stages(scene, c, observer, run.cursor ? &*run.cursor : nullptr,
                             run.resuming ? run.results : std::vector<coupling::StageResult>{});
    return !results.empty() && results.back().ended_by == coupling::StageEnd::interrupted ? 130 : 0;
  } catch (const coupling::Diverged&) {
    return 3;
  } catch (const io::WriteError& e) {
    std::cerr << "error on rank " << ranks.rank << ": " << e.what() << '\n';
    return end_alone(2, ranks);
  } catch (const std::runtime_error&) {
    return 1;  // a solver failure: every rank's (CVODE's and hypre's tests are global), rank 0 says it
  } catch (const std::exception& e) {
    std::cerr << "error on rank " << ranks.rank << ": " << e.what() << '\n';
    return end_alone(1, ranks);
  }
}

int run_case_here(const RunOptions& options) {
  const RankRun ranks = join_ranks(options.alone);
  LoadedRun run;
  std::optional<int> loaded;
  {
    // Every rank reads the same case and meets the same errors: rank 0 says them.
    const MutedStderr muted(ranks.shared() && !ranks.records());
    loaded = load_run(options, run, ranks);
  }
  if (ranks.shared()) {
    // All ranks have read the case, its frames and checkpoint before rank 0 touches the folder, and they
    // agree on whether to go on: a rank that could not read what rank 0 read (no shared file system) ends
    // the run on every rank instead of leaving rank 0 waiting.
    const int worst = numerics::max_over_ranks({loaded ? *loaded : -1}).front();
    if (worst >= 0 && !loaded && ranks.records())
      std::cerr << "error: another rank could not start the run (exit " << worst << "): every rank must see the case, "
                << "its frames and the output folder at the same paths (a shared file system)\n";
    if (worst >= 0) return loaded ? *loaded : worst;
  } else if (loaded) {
    return *loaded;
  }
  io::Case& c = run.c;
  std::optional<coupling::Scene>& system = run.scene;
  const bool resuming = run.resuming;
  std::optional<coupling::StageCursor>& resumed_cursor = run.cursor;
  coupling::Scene& scene = *system;
  MechanicsSystem& s = scene.mechanics;
  s.threads = options.threads;
  const std::filesystem::path out = resuming ? std::filesystem::path(options.resume_dir)
                                    : options.out_dir.empty() ? std::filesystem::path("runs") / c.name
                                                              : std::filesystem::path(options.out_dir);
  // Rank 0 alone touches the output folder and records the run; the others follow it silently.
  if (const int code = agree_on(ranks.records() ? prepare_output_folder(out, options, resuming) : 0, ranks)) return code;
  install_interrupt_handler();
  const io::RankShare& share = ranks;
  std::optional<RunRecorder> recorder_slot;
  int recorder_code = 0;
  if (ranks.records()) {
    try {
      recorder_slot.emplace(c, scene, out, options, run.identity, resuming ? &*run.recorder_state : nullptr, share);
    } catch (const std::exception& e) {  // files that do not fit the checkpoint
      std::cerr << "error: " << out.string() << ": " << e.what() << '\n';
      recorder_code = 2;
    }
  }
  if (const int code = agree_on(recorder_code, ranks)) return code;
  // frames.h5: every rank opens it at once, for its collective writes on several ranks.
  RunFrames follower_frames;
  int frames_code = 0;
  std::string frames_error;
  try {
    if (ranks.records())
      recorder_slot->open_frames(scene);
    else
      follower_frames.open(out, scene, resuming ? std::optional<std::int64_t>(run.recorder_state->frames) : std::nullopt,
                           share);
  } catch (const std::exception& e) {  // a frames.h5 that does not fit the checkpoint, or none
    frames_error = out.string() + ": " + e.what();
    frames_code = 2;
  }
  if (ranks.records() && frames_code) std::cerr << "error: " << frames_error << '\n';
  if (ranks.shared()) {
    // HDF5's collective calls fail on every rank alike, and rank 0 says why; a rank that failed alone
    // says it itself.
    const int zero = numerics::from_rank_zero(frames_code);
    const int worst = numerics::max_over_ranks({frames_code}).front();
    if (frames_code && !zero) std::cerr << "error on rank " << ranks.rank << ": " << frames_error << '\n';
    frames_code = worst;
  }
  if (frames_code) return frames_code;
  if (!ranks.records()) return follow_run(scene, c, run, ranks, out, follower_frames);
  RunRecorder& recorder = *recorder_slot;

  std::vector<coupling::StageResult> results;
  if (ranks.shared() && !options.quiet)
    std::fprintf(stderr,
                 "%s: on %d MPI ranks: the mechanics decomposed in space, the heat solve shared, frames.h5 "
                 "written by every rank, the other outputs by rank 0\n",
                 c.name.c_str(), ranks.ranks);
  if (resuming && !options.quiet)
    std::fprintf(stderr, "%s: resuming at t = %.6g s, stage %zu of %zu%s\n", c.name.c_str(), s.time, resumed_cursor->stage + 1,
                 c.stages.size(), resumed_cursor->mid_stage ? " (in the middle)" : "");
  try {
    results = coupling::run_stages(scene, c, recorder.observer(), resumed_cursor ? &*resumed_cursor : nullptr,
                                   resuming ? run.results : std::vector<coupling::StageResult>{});
  } catch (const coupling::Diverged& e) {
    // A broken state: nothing of it was written; summary.json says so and the last good checkpoint stays.
    nlohmann::json j = diverged_summary(c, e.what(), recorder.wall_seconds(), resuming, recorder.last_checkpoint_time());
    j["outputs"] = recorder.outputs_json();
    write_json_atomically(out / "summary.json", j);
    std::cerr << "error: " << e.what() << '\n';
    if (recorder.last_checkpoint_time())
      std::fprintf(stderr, "the outputs in %s hold the run up to its last healthy state; checkpoint.h5 is from t = %.6g s\n",
                   out.string().c_str(), *recorder.last_checkpoint_time());
    return 3;
  } catch (const io::WriteError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return end_alone(2, ranks);
  } catch (const std::runtime_error& e) {
    // A solver failure: say what failed and when; what was written so far stays.
    std::cerr << "error: " << e.what() << '\n';
    return end_alone(1, ranks);
  } catch (const io::h5::Error& e) {
    std::cerr << "error: writing the outputs in " << out.string() << " failed: " << e.detail() << '\n';
    return end_alone(2, ranks);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return end_alone(2, ranks);
  }
  const double wall_seconds = recorder.wall_seconds();
  const bool interrupted = !results.empty() && results.back().ended_by == coupling::StageEnd::interrupted;
  nlohmann::json j = run_summary(c, scene, results, wall_seconds, interrupted, resuming);
  recorder.add_to_summary(j, scene);
  j["ranks"] = ranks.ranks;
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
// These are rank 0's (the one that writes): on several ranks the others are ended with it.
int run_case(const RunOptions& options) {
  const RankRun ranks = ranks_of(options.alone);
  try {
    return run_case_here(options);
  } catch (const io::WriteError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return end_alone(2, ranks);
  } catch (const io::h5::Error& e) {
    std::cerr << "error: writing the outputs failed: " << e.detail() << '\n';
    return end_alone(2, ranks);
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "error: " << e.what() << '\n';
    return end_alone(2, ranks);
  }
}

}  // namespace tpd::app
