// Observed orders of accuracy from a sweep: for errors e_k at values h_k of a setting (sorted by h), the
// log-log slope between neighbours p_k = ln(e_{k+1} / e_k) / ln(h_{k+1} / h_k), so that e ~ h^p.
#pragma once
#include <optional>
#include <vector>

namespace tpd::analysis {

// values: h_k > 0, ascending; errors: one per value (none: unknown). One slope per neighbouring pair:
// none unless both errors are known and positive.
std::vector<std::optional<double>> observed_orders(const std::vector<double>& values,
                                                   const std::vector<std::optional<double>>& errors);

}  // namespace tpd::analysis
