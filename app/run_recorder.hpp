// What a run writes while it runs: the recorder behind the stage loop's observer. It owns the output
// writers (series.csv, frames.h5 + frames.xmf, cycles.csv), the bed study, the progress lines and
// checkpoint.h5, and the run's own state that a checkpoint carries (run/*): where the walls began, the
// study's origin, the series' <F> reference, the wall time so far and the output counts.
#pragma once
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/bed_study.hpp"
#include "analysis/cylinder_packing.hpp"
#include "app/bed_study_output.hpp"
#include "app/column_table.hpp"
#include "app/run_frames.hpp"
#include "app/run_command.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "io/checkpoint_file.hpp"
#include "io/series_writer.hpp"

namespace tpd::app {

// What makes the run the run it is, stored in every checkpoint so that --resume reads the same case.
struct RunIdentity {
  std::string case_file, case_text;
  std::vector<std::string> overrides;
};

// The run's own state that a checkpoint carries beside the scene's (run/*), and what the outputs held then.
struct RecorderState {
  std::vector<mechanics::Vec3> wall_start;  // [m] where the plane walls stood when the run began
  std::optional<double> study_origin;       // [s] the bed study's origin, once it is known
  std::optional<double> series_f0;          // [N] <F> at the study's origin, for the series' ratio column
  double last_sample_time = -1.0, last_sample_force = 0.0;  // [s], [N] of the last series row
  double wall_seconds = 0.0;                // [s] wall time of the run up to the checkpoint
  std::int64_t series_rows = 0, frames = 0, cycle_rows = 0;  // rows or frames each output held

  bool counts_valid() const { return series_rows >= 0 && frames >= 0 && cycle_rows >= 0; }
};

// The checkpointed fields (io/checkpoint_archive.hpp), named once for capture and restore.
template <class Archive, class Self>
  requires std::is_same_v<std::remove_const_t<Self>, RecorderState>
void checkpoint_fields(Archive& a, Self& st) {
  a.reals("run/wall_start", st.wall_start);
  a.real_pack("run/study_origin", st.study_origin);
  a.real_pack("run/values", st.series_f0, st.last_sample_time, st.last_sample_force, st.wall_seconds);
  a.integer_pack("run/counts", 3, st.series_rows, st.frames, st.cycle_rows);
}

// What one series.csv row reads: the scene and what is measured once per sample (each pointer null when
// its section is off).
struct SeriesSample {
  const coupling::Scene* scene = nullptr;
  const mechanics::ContactGraph* contacts = nullptr;
  const std::vector<mechanics::Vec3>* wall_start = nullptr;  // [m] RecorderState::wall_start
  double kinetic_energy = 0.0;                               // [J]
  const thermal::ThermalSample* thermal = nullptr;          // effect conduction
  BedRow bed{nullptr, std::nullopt};                         // [output.analysis]
  const analysis::CylinderPacking* packing = nullptr;        // [output.packing]
};
ColumnTable<SeriesSample> series_table(const coupling::Scene& scene, bool analysis, bool packing);

// One cycles.csv row: the bed at the end of a thermal cycle (cycle 0: before the first).
struct CycleSample {
  int cycle = 0;
  double time = 0.0;  // [s]
  analysis::CylinderPacking packing;
  double mean_temperature = 0.0;  // [K]; NaN without conduction
};
ColumnTable<CycleSample> cycle_table();

// "42 s", "3.5 min", "2.1 h": the progress lines' and the final line's durations.
std::string format_seconds(double s);

class RunRecorder {
 public:
  using Clock = std::chrono::steady_clock;
  // Opens (or, resuming, reopens at the checkpoint's counts) the outputs in `out` but frames.h5; throws
  // what the files do not fit. `resumed`: the state at the checkpoint a resumed run goes on from (null for
  // a new run). `share`: rank 0 of a run on several MPI ranks, whose other ranks write frames.h5 and
  // checkpoint.h5 with it (app/run_frames.hpp, app/run_checkpoint.hpp).
  RunRecorder(const io::Case& c, const coupling::Scene& scene, std::filesystem::path out, const RunOptions& options,
              RunIdentity identity, const RecorderState* resumed, const io::RankShare& share = {});
  // Then frames.h5, on several ranks with the others at once; before observer().
  void open_frames(const coupling::Scene& scene);

  // The observer the stage loop calls; it refers to this recorder, which must outlive the run.
  coupling::StageObserver observer();

  double wall_seconds() const;  // [s] of wall time, the run's before a resume included
  std::optional<double> last_checkpoint_time() const { return last_checkpoint_time_; }  // [s] simulated
  // summary.json's parts that are the recorder's: the bed study, the cycles and the outputs.
  void add_to_summary(nlohmann::json& j, const coupling::Scene& scene) const;
  nlohmann::json outputs_json() const;

 private:
  void sample(const coupling::Scene& sc);
  void frame(const coupling::Scene& sc);
  void progress(const coupling::Scene& sc, const io::StageSpec& stage, double stage_start);
  void checkpoint(const coupling::Scene& sc, const coupling::StageCursor& cursor,
                  const std::vector<coupling::StageResult>& done, bool urgent);
  void stage_begin(const coupling::Scene& sc, const io::StageSpec& stage);
  void write_cycle(const coupling::Scene& sc, int cycle);
  std::pair<analysis::BedSnapshot, analysis::BedMeasures> measure(const coupling::Scene& sc,
                                                                  const mechanics::ContactGraph& contacts) const;

  const io::Case& c_;
  std::filesystem::path out_;
  ColumnTable<SeriesSample> series_table_;
  ColumnTable<CycleSample> cycle_table_;
  std::vector<double> row_;  // the series row being written
  RunOptions options_;
  RunIdentity identity_;
  bool analysis_ = false, packing_ = false, has_heat_stage_ = false;
  std::optional<io::SeriesWriter> series_;
  std::optional<io::SeriesWriter> cycles_;  // one row per completed thermal cycle (and cycle 0), with [output.packing]
  io::RankShare share_;
  RunFrames frames_;
  std::optional<std::int64_t> resumed_frames_;  // resuming: the frames the checkpoint counted
  nlohmann::json cycle_rows_ = nlohmann::json::array();
  analysis::HeatingStudy study_;  // counts from the start of the first heat stage, or of the run
  // The run's checkpointed state; its study origin and counts are the study's and the writers' own.
  RecorderState state_;
  double wall_before_ = 0.0;  // [s] wall time of the run before it was resumed
  // Wall clocks and the progress lines.
  Clock::time_point start_ = Clock::now(), last_print_ = start_, stage_clock_ = start_, last_checkpoint_ = start_;
  std::string stage_running_;
  long checkpoints_ = 0;
  std::optional<double> last_checkpoint_time_;
};

}  // namespace tpd::app
