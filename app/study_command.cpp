// `tpd study`: the case over settings against a tight reference; each run's error (run_comparison) and
// wall time in study.csv / study.md / study.json, and error against wall time in study.png.
#include "app/study_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "app/run_command.hpp"
#include "app/run_comparison.hpp"
#include "app/study_tables.hpp"
#include "model/effects.hpp"
#include "coupling/stop_request.hpp"
#include "io/case_error.hpp"
#include "io/case_file.hpp"
#include "numerics/mpi_session.hpp"

namespace tpd::app {
namespace {

namespace fs = std::filesystem;

struct Knob {
  std::string key;
  std::vector<std::string> values;
};

Knob parse_knob(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw io::CaseError("--vary " + text + ": expected KEY=V1,V2,... (e.g. conduction.rtol=1e-4,1e-6)");
  Knob k{text.substr(0, eq), {}};
  std::stringstream values(text.substr(eq + 1));
  for (std::string v; std::getline(values, v, ',');) {
    if (v.empty()) throw io::CaseError("--vary " + text + ": an empty value");
    if (std::find(k.values.begin(), k.values.end(), v) != k.values.end())
      throw io::CaseError("--vary " + text + ": the value " + v + " is given twice");
    k.values.push_back(v);
  }
  return k;
}

std::string key_of(const std::string& assignment) { return assignment.substr(0, assignment.find('=')); }

std::vector<Variant> variants(const std::vector<Knob>& knobs, bool grid) {
  std::vector<Variant> out;
  if (!grid) {
    for (const Knob& k : knobs)
      for (const std::string& v : k.values) out.push_back({k.key + "=" + v, {k.key + "=" + v}, k.key, v});
    return out;
  }
  out.push_back({"", {}, "grid", ""});
  for (const Knob& k : knobs) {
    std::vector<Variant> next;
    for (const Variant& base : out)
      for (const std::string& v : k.values) {
        Variant x = base;
        x.label += (x.label.empty() ? "" : ", ") + k.key + "=" + v;
        x.settings.push_back(k.key + "=" + v);
        x.value += (x.value.empty() ? "" : ",") + v;
        next.push_back(x);
      }
    out = std::move(next);
  }
  return out;
}

std::string last_component(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}


// The identity of a run: the case text and every override. A run folder whose study_run.json holds the
// same is reused.
nlohmann::json identity(const std::string& case_text, const std::vector<std::string>& overrides) {
  return {{"case_text", case_text}, {"overrides", overrides}};
}

bool reusable(const fs::path& dir, const nlohmann::json& id) {
  std::ifstream in(dir / "study_run.json");
  if (!in || !fs::exists(dir / "summary.json")) return false;
  try {
    if (nlohmann::json::parse(in) != id) return false;
    return !read_run_facts(dir.string()).interrupted;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::vector<std::string> default_reference(const std::string& case_file, const std::vector<std::string>& overrides,
                                           const std::vector<std::string>& vary) {
  const io::Case c = io::load_case(case_file, overrides);
  std::vector<std::string> out;
  if (model::has(c.effects, model::Effect::conduction))
    out = {"conduction.integrator=\"cvode\"", "conduction.rtol=1e-9", "conduction.atol=1e-9"};
  if (c.coupling) {
    if (c.coupling->adaptive)
      out.push_back("coupling.target_change=" + number_text(c.coupling->target_change / 4.0));
    else
      out.push_back("coupling.macro_step=" + number_text(c.coupling->macro_step / 4.0));
    out.push_back("coupling.force_tolerance=" + number_text(c.coupling->force_tolerance / 10.0));
  }
  static const std::map<std::string, double> tightening = {
      {"rtol", 0.1}, {"atol", 0.1}, {"target_change", 0.25}, {"macro_step", 0.25}, {"max_step", 0.25},
      {"force_tolerance", 0.25}, {"time_step_fraction", 0.25}, {"euler_fraction", 0.25}};
  for (const std::string& v : vary) {
    const Knob k = parse_knob(v);
    const auto t = tightening.find(last_component(k.key));
    if (t == tightening.end()) continue;
    double smallest = std::numeric_limits<double>::infinity();
    for (const std::string& value : k.values) {
      char* end = nullptr;
      const double x = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0') throw io::CaseError("--vary " + v + ": \"" + value + "\" is not a number");
      smallest = std::min(smallest, x);
    }
    const double tight = smallest * t->second;
    const auto existing = std::find_if(out.begin(), out.end(), [&](const std::string& s) { return key_of(s) == k.key; });
    if (existing == out.end()) {
      out.push_back(k.key + "=" + number_text(tight));
    } else if (tight < std::strtod(existing->substr(existing->find('=') + 1).c_str(), nullptr)) {
      *existing = k.key + "=" + number_text(tight);
    }
  }
  return out;
}

namespace {

// A study laid out before anything runs: its folder, the case text, the reference and the runs.
struct StudyPlan {
  fs::path out;
  std::string case_text;
  Row reference;
  std::vector<Row> rows;
};

std::vector<std::string> all_overrides(const StudyOptions& options, const Variant& v) {
  std::vector<std::string> o = options.overrides;
  o.insert(o.end(), v.settings.begin(), v.settings.end());
  return o;
}

// Reads the options and checks every setting of every run; throws CaseError.
StudyPlan plan_study(const StudyOptions& options) {
  StudyPlan plan;
  if (options.vary.empty()) throw io::CaseError("tpd study: give at least one --vary KEY=V1,V2,...");
  std::vector<Knob> knobs;
  for (const std::string& v : options.vary) knobs.push_back(parse_knob(v));
  for (const std::string& r : options.reference)
    if (r.find('=') == std::string::npos || r.front() == '=') throw io::CaseError("--reference " + r + ": expected KEY=VALUE");
  plan.case_text = io::read_case_text(options.case_file);
  const io::Case c = io::load_case(options.case_file, options.overrides);
  const fs::path out = plan.out = options.out_dir.empty() ? fs::path("runs") / (c.name + "_study") : fs::path(options.out_dir);

  // The reference: the defaults, then every --reference on top.
  std::vector<std::string> ref_settings = default_reference(options.case_file, options.overrides, options.vary);
  for (const std::string& r : options.reference) {
    const auto same = std::find_if(ref_settings.begin(), ref_settings.end(), [&](const std::string& s) { return key_of(s) == key_of(r); });
    if (same != ref_settings.end()) *same = r;
    else ref_settings.push_back(r);
  }
  std::string ref_label;
  for (const std::string& s : ref_settings) ref_label += (ref_label.empty() ? "" : ", ") + s;
  plan.reference.variant = {ref_label, ref_settings, "reference", ""};
  plan.reference.dir = (out / "reference").string();
  for (const Variant& v : variants(knobs, options.grid)) {
    Row r;
    r.variant = v;
    const std::size_t n = plan.rows.size() + 1;
    r.dir = (out / ("run_" + std::string(n < 10 ? "0" : "") + std::to_string(n))).string();
    plan.rows.push_back(r);
  }
  // Every setting is checked before anything runs; the user's values first, so that an error names a
  // value the user gave (the reference's are derived).
  for (const Row& r : plan.rows) io::load_case(options.case_file, all_overrides(options, r.variant));
  io::load_case(options.case_file, all_overrides(options, plan.reference.variant));
  if (fs::exists(out) && !fs::is_directory(out)) throw io::CaseError("--out " + out.string() + ": a file, not a folder");
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw io::CaseError("--out " + out.string() + ": cannot create the folder (" + ec.message() + ")");
  return plan;
}

// The outcome of one run as the ranks exchange it: run_case's exit code, or reused.
constexpr int reused_code = 1000;

// This process's name in progress lines: "study" alone, "study (rank r/R)" under mpirun.
std::string speaker() {
  const int ranks = numerics::world_size();
  if (ranks == 1) return "study";
  return "study (rank " + std::to_string(numerics::world_rank()) + "/" + std::to_string(ranks) + ")";
}

// One run of the study, or its earlier output when that was made from the same case and settings.
// Returns run_case's exit code, or reused_code.
int run_one(const StudyOptions& options, const StudyPlan& plan, const Row& r, std::size_t done, std::size_t total) {
  const std::vector<std::string> o = all_overrides(options, r.variant);
  const nlohmann::json id = identity(plan.case_text, o);
  // Each line written whole (std::cerr writes every << at once), so that the ranks' lines do not interleave.
  std::ostringstream line;
  line << speaker() << ": [" << done << "/" << total << "] " << (r.variant.label.empty() ? "as in the case" : r.variant.label);
  if (reusable(r.dir, id)) {
    line << ": reused (" << number_text(read_run_facts(r.dir).wall_time) << " s)\n";
    std::cerr << line.str();
    return reused_code;
  }
  line << "\n";
  std::cerr << line.str();
  RunOptions ro;
  ro.case_file = options.case_file;
  ro.out_dir = r.dir;
  ro.overrides = o;
  ro.force = true;
  ro.quiet = options.quiet;
  ro.alone = true;  // each rank runs its own share of the study
  fs::remove(fs::path(r.dir) / "study_run.json");
  const int code = run_case(ro);
  if (code != 0) return code;
  std::ofstream(fs::path(r.dir) / "study_run.json") << id.dump() << "\n";
  std::cerr << speaker() + ":   " + number_text(read_run_facts(r.dir).wall_time) + " s wall\n";
  return 0;
}

// A row's status and facts from its run's outcome.
void record(Row& r, int code) {
  if (code == 0 || code == reused_code) {
    r.status = code == 0 ? "ok" : "reused";
    r.facts = read_run_facts(r.dir);
  } else {
    r.status = code == 130 ? "interrupted" : "failed (exit " + std::to_string(code) + ")";
  }
}

// scripts/plot_study.py: beside an installed binary (PREFIX/bin/tpd -> PREFIX/share/tpd/scripts), else in the
// source tree the binary was built from.
std::string plot_script() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = self.parent_path().parent_path() / "share" / "tpd" / "scripts" / "plot_study.py";
    if (fs::exists(installed, ec)) return installed.string();
  }
  return std::string(TPD_SCRIPTS_DIR) + "/plot_study.py";
}

// study.png by scripts/plot_study.py; a missing matplotlib leaves the tables and says how to draw it.
void draw_plot(const fs::path& out) {
  const std::string script = plot_script();
  // Debian's python3 (python3-matplotlib, scripts/setup.sh) before whatever python3 the PATH finds first.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command =
      python + " '" + script + "' '" + (out / "study.csv").string() + "' '" + (out / "study.png").string() + "'";
  if (std::system(command.c_str()) != 0)
    std::cerr << "tpd study: could not draw study.png (python3 with matplotlib needed); the tables are written. "
              << "Draw it with: " << command << "\n";
}

// The runs: run k (0 the reference, then the rows) is rank k % R's of R ranks (under mpirun; all of them
// on one). On one rank a failed reference ends the study (nothing to compare with); a run interrupted
// (exit 130) ends this rank's share. Returns every run's outcome on every rank (-1: not run).
std::vector<int> run_share(const StudyOptions& options, const StudyPlan& plan) {
  const int rank = numerics::world_rank(), ranks = numerics::world_size();
  const std::size_t total = plan.rows.size() + 1;
  std::vector<int> codes(total, -1);
  for (std::size_t k = 0; k < total; ++k) {
    if (static_cast<int>(k % static_cast<std::size_t>(ranks)) != rank) continue;
    const Row& r = k == 0 ? plan.reference : plan.rows[k - 1];
    try {
      codes[k] = run_one(options, plan, r, k + 1, total);
    } catch (const std::exception& e) {
      if (ranks == 1) throw;  // as a serial study has always done: the error and exit 2 (or 1)
      // On several ranks the others wait for this rank's outcomes: the run counts as failed.
      std::cerr << speaker() + ": run " + std::to_string(k + 1) + " failed: " + e.what() + "\n";
      codes[k] = 1;
    }
    if (codes[k] == 130) break;
    if (k == 0 && ranks == 1 && codes[k] != 0 && codes[k] != reused_code) break;
  }
  return numerics::max_over_ranks(codes);
}

// Rank 0's part once every run is done: every run against the reference; the tables, the plot.
int compare_and_report(const StudyOptions& options, StudyPlan& plan, const std::vector<int>& codes) {
  Row& reference = plan.reference;
  const bool interrupted = std::find(codes.begin(), codes.end(), 130) != codes.end();
  record(reference, codes[0]);
  if (!reference.facts) {
    for (std::size_t k = 1; k < codes.size(); ++k)
      if (codes[k] != -1) record(plan.rows[k - 1], codes[k]);
    std::cerr << "tpd study: the reference run " << reference.status << "; nothing to compare with\n";
    write_tables(plan.out, options.case_file, reference, plan.rows);
    return interrupted ? 130 : 1;
  }
  bool failures = false;
  for (std::size_t k = 1; k < codes.size(); ++k) {
    Row& r = plan.rows[k - 1];
    if (codes[k] == -1) continue;  // not run: the study was interrupted first
    record(r, codes[k]);
    if (!r.facts) {
      failures |= codes[k] != 130;
      continue;
    }
    try {
      r.errors = compare_runs(r.dir, reference.dir);
    } catch (const io::CaseError& e) {
      r.status = std::string("not comparable: ") + e.what();
      failures = true;
      continue;
    }
    std::cerr << "study: " << r.variant.label << ": max |T - T_ref| " << cell(r.errors->temperature_max) << " K, <T> "
              << cell(r.errors->mean_temperature) << " K, <F> " << cell(r.errors->mean_force) << ", phi "
              << cell(r.errors->packing_fraction) << "\n";
  }
  write_tables(plan.out, options.case_file, reference, plan.rows);
  if (interrupted) {
    std::cerr << "tpd study: interrupted; " << plan.out.string() << "/study.csv holds the runs that finished\n";
    return 130;
  }
  if (options.plot) draw_plot(plan.out);
  std::cout << "study: " << plan.rows.size() << " runs against the reference (" << reference.variant.label << ")\n"
            << "tables: " << (plan.out / "study.md").string() << ", " << (plan.out / "study.csv").string() << "\n";
  std::ifstream md(plan.out / "study.md");
  std::cout << md.rdbuf();
  return failures ? 1 : 0;
}

int run_planned(const StudyOptions& options, StudyPlan& plan) {
  const std::vector<int> codes = run_share(options, plan);
  if (numerics::world_size() == 1) return compare_and_report(options, plan, codes);
  int code = 0;
  if (numerics::world_rank() == 0) {
    // The other ranks wait for rank 0's exit code: an error here must still reach them.
    try {
      code = compare_and_report(options, plan, codes);
    } catch (const io::CaseError& e) {
      std::cerr << "error: " << e.what() << "\n";
      code = 2;
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      code = 1;
    }
  }
  return numerics::from_rank_zero(code);
}

}  // namespace

int run_study(const StudyOptions& options) {
  try {
    StudyPlan plan = plan_study(options);
    return run_planned(options, plan);
  } catch (const io::CaseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace tpd::app
