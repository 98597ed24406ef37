// p_k = ln(e_{k+1} / e_k) / ln(h_{k+1} / h_k) between neighbouring values of a sweep.
#include "analysis/observed_order.hpp"

#include <cmath>

namespace tpd::analysis {

std::vector<std::optional<double>> observed_orders(const std::vector<double>& values,
                                                   const std::vector<std::optional<double>>& errors) {
  std::vector<std::optional<double>> out;
  for (std::size_t k = 0; k + 1 < values.size() && k + 1 < errors.size(); ++k) {
    const std::optional<double>& a = errors[k];
    const std::optional<double>& b = errors[k + 1];
    if (a && b && *a > 0.0 && *b > 0.0) out.push_back(std::log(*b / *a) / std::log(values[k + 1] / values[k]));
    else out.push_back(std::nullopt);
  }
  return out;
}

}  // namespace tpd::analysis
