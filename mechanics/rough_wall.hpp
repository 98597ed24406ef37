// A rough wall: one layer of grains glued to a wall, as the paper's "rough wall" (section III.B). Random
// sequential adsorption on the wall's surface: grain after grain (radii drawn in turn), a point of the
// wall's patch is drawn uniformly and the grain is placed touching the wall there, centre at its own
// radius r inside; it is kept when it overlaps no grain glued before it and the other walls accept it.
// The layer is complete after `misses` draws in a row found no place (RSA's jamming coverage, about
// 0.547 of the surface for equal disks). Seeded, reproducible.
#pragma once
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "mechanics/vec3.hpp"

namespace tpd::mechanics {

// Where a layer goes: a plane's patch (the box lo..hi projected onto it) or a vertical cylinder's inside
// between two heights.
struct GluePatch {
  enum class Kind { plane, cylinder } kind = Kind::plane;
  Vec3 point, normal;             // plane: [m] a point of it, [-] unit normal into the grains
  Vec3 lo, hi;                    // plane: [m] the box whose projection is the patch
  double axis_x = 0.0, axis_y = 0.0, radius = 0.0;  // cylinder [m]
  double z_min = 0.0, z_max = 0.0;                  // cylinder: [m] the band the centres lie in
  double area() const;            // [m^2] of the patch
};

struct GluedLayer {
  std::vector<Vec3> position;         // [m]
  std::vector<double> radius;         // [m]
  std::vector<std::uint32_t> wall;    // the wall each grain is glued to
};

// Adds wall `wall`'s layer on `patch` to `layer` (whose grains it avoids). radius(k): the k-th radius
// [m] to try; accept(x, r): whether the other walls allow a grain of radius r at x.
void glue_layer(const GluePatch& patch, std::uint32_t wall, const std::function<double(std::size_t)>& radius,
                double r_max, std::uint64_t seed, const std::function<bool(const Vec3&, double)>& accept,
                GluedLayer& layer, std::uint64_t misses = 2000);

// Whether a grain of radius r at x overlaps a grain of the layer (a linear scan per call is too slow for
// insertion: build once, then query).
class LayerIndex {
 public:
  // r_max [m]: at least every radius of the layer (also of grains added later) and of the queries.
  LayerIndex(const GluedLayer& layer, double r_max);
  bool overlaps(const Vec3& x, double r) const;
  void add(std::uint32_t k);  // grain k of the layer, appended since

 private:
  const GluedLayer& layer_;
  double cell_;  // [m]
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;  // cell key -> grains in it
  static std::uint64_t key(long a, long b, long c);
  long cell(double v) const;  // the cell index along one axis
};

}  // namespace tpd::mechanics
