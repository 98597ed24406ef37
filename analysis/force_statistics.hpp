// Statistics of contact normal forces (the paper's Fig. 4 and 5): the mean <F> and the distribution
// P(f) of f = F / <F>, on linear or logarithmic bins, normalised so that sum P(f_k) df_k = 1.
#pragma once
#include <vector>

namespace tpd::analysis {

struct Histogram {
  std::vector<double> edges;    // [-] bin edges in f, size bins + 1
  std::vector<double> density;  // [-] P(f) per bin, sum density * width = 1
};

double mean(const std::vector<double>& values);
// Linear bins on [0, f_max]; f_max <= 0 takes the largest f.
Histogram force_distribution_linear(const std::vector<double>& forces, int bins, double f_max = 0.0);
// Logarithmic bins between the smallest and largest positive f.
Histogram force_distribution_log(const std::vector<double>& forces, int bins);

// The two-sample Kolmogorov-Smirnov distance between the distributions of two force sets, each
// normalised by its mean (f = F/<F>) unless normalise is false.
double ks_distance(std::vector<double> a, std::vector<double> b, bool normalise = true);

}  // namespace tpd::analysis
