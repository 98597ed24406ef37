// The fit command; see fit_command.hpp.
#include "app/fit_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "analysis/relaxation_fit.hpp"
#include "io/case_error.hpp"
#include "io/series_reader.hpp"

namespace tpd::app {

namespace {

// The finite (x, y) rows of the two columns; throws CaseError when they cannot be fitted.
void read_points(const FitOptions& o, std::vector<double>& x, std::vector<double>& y) {
  const io::SeriesTable t = io::read_series(o.series);
  const std::vector<double>& cx = t.column(o.x);
  const std::vector<double>& cy = t.column(o.y);
  std::size_t dropped = 0;
  for (std::size_t k = 0; k < cx.size(); ++k) {
    if (std::isfinite(cx[k]) && std::isfinite(cy[k])) x.push_back(cx[k]), y.push_back(cy[k]);
    else ++dropped;
  }
  if (dropped)
    std::fprintf(stderr, "%s: %zu of %zu rows skipped (no number in '%s' or '%s')\n", o.series.c_str(), dropped,
                 cx.size(), o.x.c_str(), o.y.c_str());
  for (std::size_t k = 0; k < x.size(); ++k)
    if (std::abs(x[k]) > 1e100 || std::abs(y[k]) > 1e100)
      throw io::CaseError(o.series + ": row " + std::to_string(k + 1) + " holds a value beyond 1e100; a compaction law fits "
                          "finite, moderate numbers");
  if (!x.empty() && *std::max_element(y.begin(), y.end()) == *std::min_element(y.begin(), y.end()))
    throw io::CaseError(o.series + ": column '" + o.y + "' is constant (" + std::to_string(y.front()) +
                        "): there is no relaxation to fit");
  if (x.size() < 4)
    throw io::CaseError(o.series + ": columns '" + o.x + "' and '" + o.y + "' have " + std::to_string(x.size()) +
                        " rows with numbers in both; a fit needs at least 4");
}

// One model's fit: printed as a table line, returned as JSON with its curve on 200 points over the
// data's range (for plots: no Mittag-Leffler needed there).
nlohmann::json fit_one(analysis::RelaxationModel m, const std::vector<double>& x, const std::vector<double>& y,
                       double& aic) {
  const analysis::RelaxationFit f = analysis::fit_relaxation(m, x, y);
  std::printf("%-22s %.6f +- %-11.2g %.4f +- %-11.2g %.4g +- %-11.2g %-11.3g %.2f%s\n", analysis::model_name(m),
              f.value.phi_inf, f.standard_error.phi_inf, f.value.alpha, f.standard_error.alpha, f.value.tau,
              f.standard_error.tau, f.rms, f.aic, f.converged ? "" : "  (not converged)");
  nlohmann::json j = {{"phi_0", f.phi_0},
                      {"phi_inf", f.value.phi_inf}, {"phi_inf_se", f.standard_error.phi_inf},
                      {"alpha", f.value.alpha}, {"alpha_se", f.standard_error.alpha},
                      {"tau", f.value.tau}, {"tau_se", f.standard_error.tau},
                      {"rss", f.rss}, {"rms", f.rms}, {"aic", f.aic}, {"converged", f.converged},
                      {"evaluations", f.evaluations}, {"alpha_held_at_1", f.alpha_held}};
  if (f.alpha_held)
    std::printf("  note: the free fit gave alpha > 1, outside the law's 0 < alpha <= 1: refitted with alpha = 1\n");
  std::vector<double> cx, cy;
  for (int k = 0; k <= 200; ++k) {
    const double xv = x.front() + (x.back() - x.front()) * k / 200.0;
    cx.push_back(xv);
    cy.push_back(analysis::relaxation_curve(m, f.value, f.phi_0, xv));
  }
  j["curve"] = {{"x", cx}, {"y", cy}};
  const bool plateau = f.value.tau <= x.back() && std::isfinite(f.standard_error.tau);
  j["plateau_determined"] = plateau;
  if (!plateau)
    std::printf("  warning: tau is beyond the data or undetermined: the series has not reached its plateau, "
                "so phi_inf and tau are extrapolations\n");
  aic = f.aic;
  return j;
}

}  // namespace

int fit_series(const FitOptions& o) {
  std::vector<analysis::RelaxationModel> models;
  if (o.model == "mittag-leffler" || o.model == "both") models.push_back(analysis::RelaxationModel::mittag_leffler);
  if (o.model == "stretched-exponential" || o.model == "both")
    models.push_back(analysis::RelaxationModel::stretched_exponential);
  if (models.empty()) {
    std::cerr << "error: --model " << o.model << ": allowed: mittag-leffler, stretched-exponential, both\n";
    return 2;
  }
  std::vector<double> x, y;
  try {
    read_points(o, x, y);
  } catch (const io::CaseError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  nlohmann::json out = {{"series", o.series}, {"x", o.x}, {"y", o.y}, {"points", x.size()}};
  nlohmann::json fits = nlohmann::json::object();
  std::printf("%s: %zu points of %s against %s, phi_0 = %.6g\n", o.series.c_str(), x.size(), o.y.c_str(), o.x.c_str(),
              y.front());
  std::printf("%-22s %-24s %-22s %-22s %-11s %s\n", "model", "phi_inf", "alpha", "tau", "rms", "AIC");
  const char* better = nullptr;
  double best_aic = INFINITY;
  for (analysis::RelaxationModel m : models) {
    double aic = INFINITY;
    fits[analysis::model_name(m)] = fit_one(m, x, y, aic);
    if (aic < best_aic) best_aic = aic, better = analysis::model_name(m);
  }
  out["fits"] = fits;
  if (models.size() > 1) {
    out["better"] = better;
    std::printf("better fit (lower AIC = m ln(RSS/m) + 2 k, k the fitted parameters): %s\n", better);
  }
  std::filesystem::path file = o.out;
  if (file.empty()) file = std::filesystem::path(o.series).replace_extension(".fit.json");
  {
    std::ofstream f(file);
    f << out.dump(2) << '\n';
    f.flush();
    if (!f) {
      std::fprintf(stderr, "error: cannot write %s (does its folder exist?)\n", file.string().c_str());
      return 2;
    }
  }
  std::printf("written: %s\n", file.string().c_str());
  return 0;
}

}  // namespace tpd::app
