// The in-place assembly of C + gamma L.
#include "thermal/shifted_laplacian.hpp"

#include <algorithm>

namespace tpd::thermal {

void ShiftedLaplacian::assemble(const HeatOperator& op, double gamma) {
  const Eigen::SparseMatrix<double>& L = op.laplacian();
  // The operator says when its pattern changed; another operator (or a rebuilt pattern) may still have
  // this one, and then the solver's symbolic analysis is kept too.
  const bool same_id = op.pattern_id() == pattern_id_;
  const bool equal_pattern = same_id || (static_cast<Eigen::Index>(outer_.size()) == L.outerSize() + 1 &&
                                         static_cast<Eigen::Index>(inner_.size()) == L.nonZeros() &&
                                         std::equal(outer_.begin(), outer_.end(), L.outerIndexPtr()) &&
                                         std::equal(inner_.begin(), inner_.end(), L.innerIndexPtr()));
  same_pattern_ = equal_pattern;
  if (!equal_pattern) {
    a_ = L;
    outer_.assign(L.outerIndexPtr(), L.outerIndexPtr() + L.outerSize() + 1);
    inner_.assign(L.innerIndexPtr(), L.innerIndexPtr() + L.nonZeros());
    diagonal_.assign(static_cast<std::size_t>(L.outerSize()), -1);
    for (Eigen::Index c = 0; c < L.outerSize(); ++c)
      for (Eigen::Index k = L.outerIndexPtr()[c]; k < L.outerIndexPtr()[c + 1]; ++k)
        if (L.innerIndexPtr()[k] == c) diagonal_[static_cast<std::size_t>(c)] = k;
  }
  pattern_id_ = op.pattern_id();
  const double* l = L.valuePtr();
  double* a = a_.valuePtr();
  for (Eigen::Index k = 0; k < L.nonZeros(); ++k) a[k] = gamma * l[k];
  const Eigen::VectorXd& c = op.capacity();
  for (std::size_t i = 0; i < diagonal_.size(); ++i) a[diagonal_[i]] += c[static_cast<Eigen::Index>(i)];
}

}  // namespace tpd::thermal
