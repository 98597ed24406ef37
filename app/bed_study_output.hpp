// The bed study of analysis/bed_study.hpp as tpd writes it: snapshots from a live run or from a
// frames.h5 frame, the analysis columns of series.csv / analysis.csv, and the JSON of the study
// (summary.json "analysis" and analysis.json share it).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/bed_study.hpp"
#include "io/frames_reader.hpp"
#include "mechanics/mechanics_system.hpp"
#include "mechanics/contact_graph.hpp"

namespace tpd::app {

// temperature: one per particle [K], or nullptr without conduction.
analysis::BedSnapshot snapshot_of(const mechanics::MechanicsSystem& s,
                                  const mechanics::ContactGraph& contacts, const double* temperature);
analysis::BedSnapshot snapshot_of(io::Frame&& f);

// The columns bed_row writes, after the time column; <T> only with_temperature (a run's series.csv has
// its own temperature columns).
std::vector<std::string> bed_columns(bool with_temperature);
// ratio_origin: <F> at the study's origin [N], or nullopt (the ratio is then NaN).
std::vector<double> bed_row(const analysis::BedMeasures& m, std::optional<double> ratio_origin, bool with_temperature);

nlohmann::json study_json(const analysis::StudyResult& r, double origin);

}  // namespace tpd::app
