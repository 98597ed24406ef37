// Histograms of f = F/<F>; the KS distance sup_x |F_a(x) - F_b(x)| of the empirical CDFs of f.
#include "analysis/force_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace tpd::analysis {

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

namespace {
Histogram fill(const std::vector<double>& forces, std::vector<double> edges) {
  Histogram h;
  h.edges = std::move(edges);
  const std::size_t bins = h.edges.size() - 1;
  h.density.assign(bins, 0.0);
  const double m = mean(forces);
  if (forces.empty() || m <= 0.0) return h;
  for (double F : forces) {
    const double f = F / m;
    const auto it = std::upper_bound(h.edges.begin(), h.edges.end(), f);
    if (it == h.edges.begin()) continue;
    std::size_t k = static_cast<std::size_t>(it - h.edges.begin()) - 1;
    if (k >= bins) {
      if (f == h.edges.back()) k = bins - 1;
      else continue;
    }
    h.density[k] += 1.0;
  }
  for (std::size_t k = 0; k < bins; ++k)
    h.density[k] /= static_cast<double>(forces.size()) * (h.edges[k + 1] - h.edges[k]);
  return h;
}
}  // namespace

Histogram force_distribution_linear(const std::vector<double>& forces, int bins, double f_max) {
  const double m = mean(forces);
  double top = f_max;
  if (top <= 0.0) {
    top = 0.0;
    for (double F : forces) top = std::max(top, m > 0 ? F / m : 0.0);
  }
  std::vector<double> edges(static_cast<std::size_t>(bins) + 1);
  for (int k = 0; k <= bins; ++k) edges[static_cast<std::size_t>(k)] = top * k / bins;
  return fill(forces, edges);
}

Histogram force_distribution_log(const std::vector<double>& forces, int bins) {
  const double m = mean(forces);
  double lo = 1e300, hi = 0.0;
  for (double F : forces)
    if (F > 0.0 && m > 0.0) lo = std::min(lo, F / m), hi = std::max(hi, F / m);
  if (hi <= 0.0) return fill(forces, {0.0, 1.0});
  std::vector<double> edges(static_cast<std::size_t>(bins) + 1);
  for (int k = 0; k <= bins; ++k) edges[static_cast<std::size_t>(k)] = lo * std::pow(hi / lo, static_cast<double>(k) / bins);
  return fill(forces, edges);
}

double ks_distance(std::vector<double> a, std::vector<double> b, bool normalise) {
  if (a.empty() || b.empty()) return 1.0;
  if (normalise) {
    const double ma = mean(a), mb = mean(b);
    for (double& x : a) x /= ma;
    for (double& x : b) x /= mb;
  }
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::size_t i = 0, j = 0;
  double d = 0.0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] <= x) ++i;
    while (j < b.size() && b[j] <= x) ++j;
    d = std::max(d, std::abs(static_cast<double>(i) / a.size() - static_cast<double>(j) / b.size()));
  }
  return d;
}

}  // namespace tpd::analysis
