// study.csv, study.md and study.json from the rows of a study (app/study_tables.hpp).
#include "app/study_tables.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/observed_order.hpp"

namespace tpd::app {

namespace fs = std::filesystem;

std::string number_text(double x) {
  std::ostringstream s;
  s << std::setprecision(6) << x;
  return s.str();
}

std::string cell(const std::optional<double>& x) {
  if (!x) return "";
  std::ostringstream s;
  s << std::setprecision(4) << *x;
  return s.str();
}

namespace {


void write_csv(const fs::path& out, const Row& reference, const std::vector<Row>& rows) {
  const std::string header =
      "run,key,value,settings,status,wall_time [s],temperature_max_error [K],temperature_rms_error [K],mean_temperature_error [K],"
      "mean_force_error [-],packing_fraction_error [-],steady_time_error [-],steady_time [s],macro_steps [-],"
      "thermal_steps [-],mechanics_steps [-],frames_compared [-]";
  auto csv_quote = [](const std::string& s) { return "\"" + s + "\""; };
  {
    std::ofstream csv(out / "study.csv.tmp");
    csv << header << "\n";
    auto line = [&](const std::string& name, const Row& r) {
      csv << name << "," << csv_quote(r.variant.key) << "," << csv_quote(r.variant.value) << "," << csv_quote(r.variant.label)
          << "," << r.status << ",";
      if (r.facts) csv << std::setprecision(6) << r.facts->wall_time;
      csv << ",";
      if (r.errors)
        csv << cell(r.errors->temperature_max) << "," << cell(r.errors->temperature_rms) << "," << cell(r.errors->mean_temperature)
            << "," << cell(r.errors->mean_force)
            << "," << cell(r.errors->packing_fraction) << "," << cell(r.errors->steady_time);
      else
        csv << ",,,,,";
      csv << ",";
      if (r.facts)
        csv << cell(r.facts->steady_time) << "," << r.facts->macro_steps << "," << r.facts->thermal_steps << ","
            << r.facts->mechanics_steps;
      else
        csv << ",,,";
      csv << "," << (r.errors ? std::to_string(r.errors->frames_compared) : "") << "\n";
    };
    line("reference", reference);
    for (std::size_t i = 0; i < rows.size(); ++i) line(fs::path(rows[i].dir).filename().string(), rows[i]);
  }
  fs::rename(out / "study.csv.tmp", out / "study.csv");
}

void write_markdown(const fs::path& out, const std::string& case_file, const Row& reference, const std::vector<Row>& rows) {
  std::ofstream md(out / "study.md.tmp");
  md << "# Study of " << case_file << "\n\nReference: " << reference.variant.label << " ("
     << (reference.facts ? number_text(reference.facts->wall_time) + " s" : reference.status) << ")\n\n"
     << "| settings | status | wall [s] | max dT [K] | RMS dT [K] | <T> [K] | <F> rel. | phi abs. | t_steady rel. | t_steady [s] | macro-steps | thermal steps |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    md << "| " << r.variant.label << " | " << r.status << " | " << (r.facts ? number_text(r.facts->wall_time) : "") << " | ";
    if (r.errors)
      md << cell(r.errors->temperature_max) << " | " << cell(r.errors->temperature_rms) << " | "
         << cell(r.errors->mean_temperature) << " | " << cell(r.errors->mean_force)
         << " | " << cell(r.errors->packing_fraction) << " | " << cell(r.errors->steady_time) << " | ";
    else
      md << " | | | | | | ";
    if (r.facts)
      md << cell(r.facts->steady_time) << " | " << r.facts->macro_steps << " | " << r.facts->thermal_steps << " |\n";
    else
      md << " | | |\n";
  }
  // Observed orders: for each swept numeric key, the log-log slope of the error against the value
  // between neighbouring values (error ~ value^p).
  const std::vector<std::pair<std::string, std::optional<double> RunErrors::*>> measures = {
      {"max dT", &RunErrors::temperature_max}, {"RMS dT", &RunErrors::temperature_rms},
      {"<T>", &RunErrors::mean_temperature}, {"<F>", &RunErrors::mean_force}};
  std::vector<std::string> keys;
  for (const Row& r : rows)
    if (r.variant.key != "grid" && std::find(keys.begin(), keys.end(), r.variant.key) == keys.end()) keys.push_back(r.variant.key);
  bool header_written = false;
  for (const std::string& key : keys) {
    std::vector<std::pair<double, const Row*>> points;
    for (const Row& r : rows) {
      if (r.variant.key != key || !r.errors) continue;
      char* end = nullptr;
      const double v = std::strtod(r.variant.value.c_str(), &end);
      if (end != r.variant.value.c_str() && *end == '\0' && v > 0.0) points.push_back({v, &r});
    }
    if (points.size() < 2) continue;
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (!header_written) {
      md << "\nObserved orders p (error ~ value^p) between neighbouring values:\n\n| key | values | max dT | RMS dT | <T> | <F> |\n|---|---|---|---|---|---|\n";
      header_written = true;
    }
    std::vector<double> values;
    for (const auto& point : points) values.push_back(point.first);
    std::vector<std::vector<std::optional<double>>> orders;  // per measure, per neighbouring pair
    for (const auto& measure : measures) {
      std::vector<std::optional<double>> errors;
      for (const auto& point : points) errors.push_back((*point.second->errors).*measure.second);
      orders.push_back(analysis::observed_orders(values, errors));
    }
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      md << "| " << key << " | " << number_text(values[k]) << " -> " << number_text(values[k + 1]) << " |";
      for (const auto& order : orders) {
        md << " ";
        if (order[k]) md << std::fixed << std::setprecision(2) << *order[k] << std::defaultfloat;
        md << " |";
      }
      md << "\n";
    }
  }
  md.close();
  fs::rename(out / "study.md.tmp", out / "study.md");
}

void write_json(const fs::path& out, const std::string& case_file, const Row& reference, const std::vector<Row>& rows) {
  nlohmann::json js;
  js["case_file"] = case_file;
  auto row_json = [](const Row& r) {
    nlohmann::json j{{"settings", r.variant.settings}, {"label", r.variant.label}, {"key", r.variant.key},
                     {"value", r.variant.value}, {"status", r.status}, {"dir", r.dir}};
    if (r.facts)
      j["facts"] = {{"wall_time", r.facts->wall_time}, {"simulated_time", r.facts->simulated_time},
                    {"steady_time", r.facts->steady_time ? nlohmann::json(*r.facts->steady_time) : nlohmann::json()},
                    {"macro_steps", r.facts->macro_steps}, {"thermal_steps", r.facts->thermal_steps},
                    {"mechanics_steps", r.facts->mechanics_steps}};
    if (r.errors) {
      auto opt = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(); };
      j["errors"] = {{"frames_compared", r.errors->frames_compared}, {"temperature_max", opt(r.errors->temperature_max)},
                     {"temperature_rms", opt(r.errors->temperature_rms)}, {"mean_temperature", opt(r.errors->mean_temperature)}, {"mean_force", opt(r.errors->mean_force)},
                     {"packing_fraction", opt(r.errors->packing_fraction)}, {"steady_time", opt(r.errors->steady_time)}};
    }
    return j;
  };
  js["reference"] = row_json(reference);
  js["runs"] = nlohmann::json::array();
  for (const Row& r : rows) js["runs"].push_back(row_json(r));
  std::ofstream(out / "study.json.tmp") << js.dump(1) << "\n";
  fs::rename(out / "study.json.tmp", out / "study.json");
}

}  // namespace

void write_tables(const fs::path& out, const std::string& case_file, const Row& reference, const std::vector<Row>& rows) {
  write_csv(out, reference, rows);
  write_markdown(out, case_file, reference, rows);
  write_json(out, case_file, reference, rows);
}


}  // namespace tpd::app
