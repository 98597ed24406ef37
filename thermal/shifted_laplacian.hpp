// A = C + gamma L, the matrix of an implicit step of C dT/dt = b - L T (SPD: C > 0 diagonal, L a graph
// Laplacian), assembled in place from the heat operator so that its pattern (and any symbolic analysis of
// the solver that factors it, numerics/spd_solver.hpp) is kept while the contact graph's pattern holds.
#pragma once
#include <Eigen/Sparse>
#include <cstdint>
#include <vector>

#include "thermal/heat_operator.hpp"

namespace tpd::thermal {

class ShiftedLaplacian {
 public:
  void assemble(const HeatOperator& op, double gamma);
  const Eigen::SparseMatrix<double>& matrix() const { return a_; }
  bool same_pattern_as_before() const { return same_pattern_; }

 private:
  Eigen::SparseMatrix<double> a_;
  std::vector<Eigen::Index> diagonal_;
  std::uint64_t pattern_id_ = 0;  // HeatOperator::pattern_id() of the pattern a_ has
  std::vector<int> outer_, inner_;
  bool same_pattern_ = false;
};

}  // namespace tpd::thermal
