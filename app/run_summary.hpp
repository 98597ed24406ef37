// summary.json: what a finished (or stopped) run reports, written last and atomically; and the short
// summary of a run that diverged.
#pragma once
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "io/case_file.hpp"

namespace tpd::app {

// Writes path.tmp, then renames it over path; io::WriteError if the file cannot be written.
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& j);

// The run's state at its end: counts, time, contacts, walls, stages, the schedule it executed, the split's
// and the heat side's statistics. Brings the heat operator to the final contacts first.
nlohmann::json run_summary(const io::Case& c, coupling::Scene& scene, const std::vector<coupling::StageResult>& results,
                           double wall_seconds, bool interrupted, bool resumed);

// "status": "diverged", the error, and where the last healthy checkpoint stands.
nlohmann::json diverged_summary(const io::Case& c, const std::string& error, double wall_seconds, bool resumed,
                                std::optional<double> last_good_checkpoint_time);

}  // namespace tpd::app
