// study.csv, study.md and study.json from the rows of a study (app/study_tables.hpp).
#include "app/study_tables.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/observed_order.hpp"
#include "app/column_table.hpp"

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

// One cell of the study's tables: empty, a number (to `digits` significant digits), a count or a text.
struct Cell {
  enum class Kind { empty, number, count, text } kind = Kind::empty;
  double number = 0.0;
  int digits = 4;
  long count = 0;
  std::string text;
  bool quoted = false;  // study.csv quotes it (settings, keys and values hold commas)

  static Cell of(const std::optional<double>& x, int digits = 4) {
    Cell c;
    if (x) c.kind = Kind::number, c.number = *x, c.digits = digits;
    return c;
  }
  static Cell of(long n) {
    Cell c;
    c.kind = Kind::count, c.count = n;
    return c;
  }
  static Cell of(std::string t, bool quoted = false) {
    Cell c;
    c.kind = Kind::text, c.text = std::move(t), c.quoted = quoted;
    return c;
  }
  std::string csv() const {
    const std::string text = plain();
    if (!quoted) return text;
    std::string s(1, '"');
    for (char ch : text) {
      if (ch == '"') s.push_back('"');  // CSV doubles a quote inside a quoted cell
      s.push_back(ch);
    }
    s.push_back('"');
    return s;
  }
  std::string plain() const {
    switch (kind) {
      case Kind::number: {
        std::ostringstream s;
        s << std::setprecision(digits) << number;
        return s.str();
      }
      case Kind::count: return std::to_string(count);
      case Kind::text: return text;
      case Kind::empty: break;
    }
    return "";
  }
  nlohmann::json json() const {
    switch (kind) {
      case Kind::number: return number;
      case Kind::count: return count;
      case Kind::text: return text;
      case Kind::empty: break;
    }
    return nullptr;
  }
};

// The study's columns, each declared once: study.csv's header (name [unit]) and its value, study.md's
// header (empty: not in study.md) and study.json's key ("facts/..." and "errors/..." inside a run's
// groups, written when the run has them; empty: not in study.json).
struct StudyColumn {
  Column<Row, Cell> column;
  std::string label;
  std::string json;
  bool csv = true;
};

std::vector<StudyColumn> study_columns() {
  using R = const Row&;
  auto fact = [](auto get) {
    return [get](R r) { return r.facts ? get(*r.facts) : Cell(); };
  };
  auto error = [](std::optional<double> RunErrors::*m) {
    return [m](R r) { return r.errors ? Cell::of((*r.errors).*m) : Cell(); };
  };
  return {
      {{"run", "", [](R r) { return Cell::of(r.variant.key == "reference" ? std::string("reference") : fs::path(r.dir).filename().string()); }}, "", ""},
      {{"key", "", [](R r) { return Cell::of(r.variant.key, true); }}, "", "key"},
      {{"value", "", [](R r) { return Cell::of(r.variant.value, true); }}, "", "value"},
      {{"settings", "", [](R r) { return Cell::of(r.variant.label, true); }}, "settings", "label"},
      {{"status", "", [](R r) { return Cell::of(r.status); }}, "status", "status"},
      {{"dir", "", [](R r) { return Cell::of(r.dir); }}, "", "dir", false},
      {{"wall_time", "s", fact([](const RunFacts& f) { return Cell::of(f.wall_time, 6); })}, "wall [s]", "facts/wall_time"},
      {{"simulated_time", "s", fact([](const RunFacts& f) { return Cell::of(f.simulated_time, 6); })}, "", "facts/simulated_time", false},
      {{"temperature_max_error", "K", error(&RunErrors::temperature_max)}, "max dT [K]", "errors/temperature_max"},
      {{"temperature_rms_error", "K", error(&RunErrors::temperature_rms)}, "RMS dT [K]", "errors/temperature_rms"},
      {{"mean_temperature_error", "K", error(&RunErrors::mean_temperature)}, "<T> [K]", "errors/mean_temperature"},
      {{"mean_force_error", "-", error(&RunErrors::mean_force)}, "<F> rel.", "errors/mean_force"},
      {{"packing_fraction_error", "-", error(&RunErrors::packing_fraction)}, "phi abs.", "errors/packing_fraction"},
      {{"steady_time_error", "-", error(&RunErrors::steady_time)}, "t_steady rel.", "errors/steady_time"},
      {{"steady_time", "s", fact([](const RunFacts& f) { return Cell::of(f.steady_time); })}, "t_steady [s]", "facts/steady_time"},
      {{"macro_steps", "-", fact([](const RunFacts& f) { return Cell::of(f.macro_steps); })}, "macro-steps", "facts/macro_steps"},
      {{"thermal_steps", "-", fact([](const RunFacts& f) { return Cell::of(f.thermal_steps); })}, "thermal steps", "facts/thermal_steps"},
      {{"mechanics_steps", "-", fact([](const RunFacts& f) { return Cell::of(f.mechanics_steps); })}, "", "facts/mechanics_steps"},
      {{"frames_compared", "-", [](R r) { return r.errors ? Cell::of(static_cast<long>(r.errors->frames_compared)) : Cell(); }}, "",
       "errors/frames_compared"},
  };
}

void write_csv(const fs::path& out, const Row& reference, const std::vector<Row>& rows) {
  const std::vector<StudyColumn> columns = study_columns();
  {
    std::ofstream csv(out / "study.csv.tmp");
    auto line = [&](auto text) {
      bool first = true;
      for (const StudyColumn& c : columns) {
        if (!c.csv) continue;
        csv << (first ? "" : ",") << text(c);
        first = false;
      }
      csv << "\n";
    };
    line([](const StudyColumn& c) { return c.column.header(); });
    for (const Row* r : [&] {
           std::vector<const Row*> all = {&reference};
           for (const Row& x : rows) all.push_back(&x);
           return all;
         }())
      line([&](const StudyColumn& c) { return c.column.value(*r).csv(); });
  }
  fs::rename(out / "study.csv.tmp", out / "study.csv");
}

void write_markdown(const fs::path& out, const std::string& case_file, const Row& reference, const std::vector<Row>& rows) {
  std::ofstream md(out / "study.md.tmp");
  const std::vector<StudyColumn> columns = study_columns();
  md << "# Study of " << case_file << "\n\nReference: " << reference.variant.label << " ("
     << (reference.facts ? number_text(reference.facts->wall_time) + " s" : reference.status) << ")\n\n|";
  for (const StudyColumn& c : columns)
    if (!c.label.empty()) md << " " << c.label << " |";
  md << "\n|";
  for (const StudyColumn& c : columns)
    if (!c.label.empty()) md << "---|";
  md << "\n";
  for (const Row& r : rows) {
    md << "|";
    for (const StudyColumn& c : columns)
      if (!c.label.empty()) md << " " << c.column.value(r).plain() << " |";
    md << "\n";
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
  const std::vector<StudyColumn> columns = study_columns();
  auto row_json = [&](const Row& r) {
    nlohmann::json j{{"settings", r.variant.settings}};
    for (const StudyColumn& c : columns) {
      if (c.json.empty()) continue;
      const std::size_t slash = c.json.find('/');
      if (slash == std::string::npos) {
        j[c.json] = c.column.value(r).json();
        continue;
      }
      const std::string group = c.json.substr(0, slash);
      if ((group == "facts" && r.facts) || (group == "errors" && r.errors)) j[group][c.json.substr(slash + 1)] = c.column.value(r).json();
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
