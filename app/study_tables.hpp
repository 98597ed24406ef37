// The three formats of a `tpd study`'s results: study.csv (one row per run), study.md (a table and the
// observed orders of accuracy, analysis/observed_order.hpp) and study.json, each written atomically.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/run_comparison.hpp"

namespace tpd::app {

// One run of the study: its label ("key=value, ...") and its overrides beyond the common ones.
struct Variant {
  std::string label;
  std::vector<std::string> settings;
  std::string key;  // the swept key (sweep mode), "grid" otherwise, "reference" for the reference
  std::string value;
};

struct Row {
  Variant variant;
  std::string dir;
  std::string status;  // ok, reused, failed (exit N), interrupted
  std::optional<RunFacts> facts;
  std::optional<RunErrors> errors;
};

std::string number_text(double x);                  // 6 significant digits
std::string cell(const std::optional<double>& x);  // 4 significant digits; "" for none
void write_tables(const std::filesystem::path& out, const std::string& case_file, const Row& reference,
                  const std::vector<Row>& rows);

}  // namespace tpd::app
