// A random loose packing by random sequential insertion: grain after grain (in the order of its radius
// draw), a centre drawn uniformly in a box region (a seeded generator of our own draw, so the packing does
// not depend on the standard library), kept when the grain overlaps no grain placed before it and the
// walls accept it, else drawn again (at most max_attempts times per grain). Settled under gravity
// afterwards, it gives a random bed instead of a lattice (issue 17). 2D: centres in z = 0.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "mechanics/vec3.hpp"

namespace tpd::mechanics {

struct InsertionSpec {
  Vec3 region_min, region_max;  // [m] the box the centres are drawn in
  int dimension = 3;
  std::uint64_t max_attempts = 100000;  // per grain
};

// Centres for the radii [m], as many as fit (fewer than radii.size() when a grain found no place).
// accept(x, r): whether the walls allow a grain of radius r at x.
std::vector<Vec3> random_insertion(const InsertionSpec& spec, const std::vector<double>& radii, std::uint64_t seed,
                                   const std::function<bool(const Vec3&, double)>& accept);

}  // namespace tpd::mechanics
