// The bed study of analysis/bed_study.hpp as tpd writes it: snapshots from a live run or from a
// frames.h5 frame, the analysis columns of series.csv / analysis.csv, and the JSON of the study
// (summary.json "analysis" and analysis.json share it).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/bed_study.hpp"
#include "app/column_table.hpp"
#include "io/frames_reader.hpp"
#include "mechanics/mechanics_system.hpp"
#include "mechanics/contact_graph.hpp"

namespace tpd::app {

// temperature: one per particle [K], or nullptr without conduction.
analysis::BedSnapshot snapshot_of(const mechanics::MechanicsSystem& s,
                                  const mechanics::ContactGraph& contacts, const double* temperature);
analysis::BedSnapshot snapshot_of(io::Frame&& f);

// One row of the bed study: the measures of a frame, and <F> at the study's origin [N] (nullopt: the
// ratio is NaN).
struct BedRow {
  const analysis::BedMeasures* measures;
  std::optional<double> ratio_origin;
};
// The bed study's columns of series.csv and analysis.csv; <T> only with_temperature (a run's series.csv
// has its own temperature columns).
ColumnTable<BedRow> bed_columns(bool with_temperature);

nlohmann::json study_json(const analysis::StudyResult& r, double origin);

}  // namespace tpd::app
