// Recursive coordinate bisection of a bed among R ranks: ranks [a, b) split into [a, m) and [m, b) with
// m = a + (b - a) / 2; the grains split along the widest axis of their bounding box at the (m - a) / (b - a)
// quantile of that coordinate, and each half again, down to one rank. Each rank gets an axis-aligned box,
// unbounded where the bed ends, and the boxes tile space: a grain's owner is the box it lies in.
#pragma once
#include <cstddef>
#include <vector>

#include "mechanics/vec3.hpp"

namespace tpd::mechanics {

struct Box {
  Vec3 lo, hi;  // [m] corners; +-1e300 (unbounded) on the outside of the bed
  // [m^2] squared distance from x to the box (0 inside).
  double distance2(const Vec3& x) const;
};

class Bisection {
 public:
  Bisection() = default;  // one rank owning all space
  // The cuts for the positions x among `ranks` ranks; dimension 2 cuts along x and y only.
  Bisection(const std::vector<Vec3>& x, int ranks, int dimension);
  int ranks() const { return static_cast<int>(boxes_.size()); }
  int owner(const Vec3& x) const;  // a NaN position goes to the upper side of each cut (the last rank)
  const Box& box(int rank) const { return boxes_[static_cast<std::size_t>(rank)]; }

 private:
  struct Node {
    int axis = -1;     // 0, 1, 2; -1 for a leaf
    double cut = 0.0;  // [m] x[axis] < cut goes left
    int left = -1, right = -1;
    int rank = 0;  // a leaf's rank
  };
  std::vector<Node> nodes_{Node{}};
  std::vector<Box> boxes_{Box{Vec3{-1e300, -1e300, -1e300}, Vec3{1e300, 1e300, 1e300}}};
};

// The load imbalance of per-rank grain counts: max / mean (1 when balanced, or with no grains).
double imbalance(const std::vector<std::size_t>& counts);

}  // namespace tpd::mechanics
