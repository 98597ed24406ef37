// Recursive coordinate bisection (mechanics/bisection.hpp): nth_element on the widest coordinate per cut, so
// O(N log R) for the whole tree; every rank that runs it on the same positions gets the same cuts.
#include "mechanics/bisection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace tpd::mechanics {
namespace {

double coordinate(const Vec3& x, int axis) { return axis == 0 ? x.x : axis == 1 ? x.y : x.z; }
double& coordinate(Vec3& x, int axis) { return axis == 0 ? x.x : axis == 1 ? x.y : x.z; }

struct Builder {
  const std::vector<Vec3>& x;
  int axes;

  // Splits the grains idx (all finite) among ranks [a, b) inside `box`; returns the node's index.
  template <class Nodes, class Boxes>
  int split(Nodes& nodes, Boxes& boxes, std::vector<std::uint32_t> idx, int a, int b, Box box) {
    const int me = static_cast<int>(nodes.size());
    nodes.emplace_back();
    if (b - a == 1) {
      nodes[me].rank = a;
      boxes[static_cast<std::size_t>(a)] = box;
      return me;
    }
    const int m = a + (b - a) / 2;
    // The widest axis of the grains' bounding box (of the box itself when there are no grains).
    int axis = 0;
    double widest = -1.0;
    for (int k = 0; k < axes; ++k) {
      double lo = std::numeric_limits<double>::max(), hi = -lo;
      for (std::uint32_t i : idx) lo = std::min(lo, coordinate(x[i], k)), hi = std::max(hi, coordinate(x[i], k));
      if (idx.empty()) lo = std::max(coordinate(box.lo, k), -1.0), hi = std::min(coordinate(box.hi, k), 1.0);
      if (hi - lo > widest) widest = hi - lo, axis = k;
    }
    // The cut between the k-th and (k+1)-th grain along that axis, k = N (m - a) / (b - a); with too few
    // grains for that, the middle of their extent (of the box's, clamped to +-1 m, with none).
    const std::size_t k = idx.size() * static_cast<std::size_t>(m - a) / static_cast<std::size_t>(b - a);
    auto by_axis = [&](std::uint32_t p, std::uint32_t q) { return coordinate(x[p], axis) < coordinate(x[q], axis); };
    double cut = 0.5 * (std::max(coordinate(box.lo, axis), -1.0) + std::min(coordinate(box.hi, axis), 1.0));
    if (k > 0 && k < idx.size()) {
      std::nth_element(idx.begin(), idx.begin() + static_cast<long>(k), idx.end(), by_axis);
      const double above = coordinate(x[idx[k]], axis);
      const double below = coordinate(x[*std::max_element(idx.begin(), idx.begin() + static_cast<long>(k), by_axis)], axis);
      cut = 0.5 * (below + above);
    } else if (!idx.empty()) {
      const auto [lo, hi] = std::minmax_element(idx.begin(), idx.end(), by_axis);
      cut = 0.5 * (coordinate(x[*lo], axis) + coordinate(x[*hi], axis));
    }
    std::vector<std::uint32_t> left, right;
    for (std::uint32_t i : idx) (coordinate(x[i], axis) < cut ? left : right).push_back(i);
    idx.clear();
    idx.shrink_to_fit();
    Box lbox = box, rbox = box;
    coordinate(lbox.hi, axis) = cut;
    coordinate(rbox.lo, axis) = cut;
    const int l = split(nodes, boxes, std::move(left), a, m, lbox);
    const int r = split(nodes, boxes, std::move(right), m, b, rbox);
    nodes[me].axis = axis;
    nodes[me].cut = cut;
    nodes[me].left = l;
    nodes[me].right = r;
    return me;
  }
};

}  // namespace

double Box::distance2(const Vec3& x) const {
  auto gap = [](double v, double lo, double hi) { return v < lo ? lo - v : (v > hi ? v - hi : 0.0); };
  const double gx = gap(x.x, lo.x, hi.x), gy = gap(x.y, lo.y, hi.y), gz = gap(x.z, lo.z, hi.z);
  return gx * gx + gy * gy + gz * gz;
}

Bisection::Bisection(const std::vector<Vec3>& x, int ranks, int dimension) {
  nodes_.clear();
  boxes_.assign(static_cast<std::size_t>(std::max(1, ranks)), Box{});
  std::vector<std::uint32_t> idx;
  idx.reserve(x.size());
  for (std::uint32_t i = 0; i < x.size(); ++i)
    if (std::isfinite(x[i].x) && std::isfinite(x[i].y) && std::isfinite(x[i].z)) idx.push_back(i);
  Builder b{x, dimension == 2 ? 2 : 3};
  const double big = 1e300;  // [m] what stands for the unbounded outside
  b.split(nodes_, boxes_, std::move(idx), 0, std::max(1, ranks), Box{Vec3{-big, -big, -big}, Vec3{big, big, big}});
}

int Bisection::owner(const Vec3& x) const {
  int n = 0;
  while (nodes_[static_cast<std::size_t>(n)].axis >= 0) {
    const Node& node = nodes_[static_cast<std::size_t>(n)];
    n = coordinate(x, node.axis) < node.cut ? node.left : node.right;
  }
  return nodes_[static_cast<std::size_t>(n)].rank;
}

double imbalance(const std::vector<std::size_t>& counts) {
  std::size_t total = 0, most = 0;
  for (std::size_t c : counts) total += c, most = std::max(most, c);
  if (total == 0 || counts.empty()) return 1.0;
  return static_cast<double>(most) * static_cast<double>(counts.size()) / static_cast<double>(total);
}

}  // namespace tpd::mechanics
