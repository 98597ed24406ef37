// Per wall, the particles that can touch it before the next rebuild of the neighbour list: those whose
// gap g = h - r (plane, h = (x - p).n) or g = R - rho - r (cylinder) was below the skin at the build.
// Valid while every particle has moved plus grown by less than skin/2 (the neighbour list's own test)
// and no plane wall has moved by skin/2: then g > skin - skin/2 - skin/2 = 0 for everyone left out.
#pragma once
#include <cstdint>
#include <vector>

#include "mechanics/particles.hpp"
#include "mechanics/walls.hpp"

namespace tpd::mechanics {

class WallNeighbors {
 public:
  // Wall w (planes first, then cylinders) may touch the particles candidate[offset[w] .. offset[w+1]), ascending.
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> candidate;

  // list_stamp: NeighborList::stamp() of the neighbour list built (or restored) with it.
  void build(const Particles& p, const Walls& walls, double skin, std::uint64_t list_stamp);
  // False when the list belongs to another neighbour list (rebuilt or restored since), other particles or
  // walls, or a plane wall has moved by skin/2 since.
  bool valid(const Particles& p, const Walls& walls, double skin, std::uint64_t list_stamp) const;
  // After the grains were permuted (old slot i is now slot_of[i]) and the neighbour list renumbered from
  // stamp `from` to stamp `to`: a list that belonged to `from` names the new slots and belongs to `to`.
  void renumber(const std::vector<std::uint32_t>& slot_of, std::uint64_t from, std::uint64_t to);
  std::size_t bytes() const;

 private:
  std::size_t particles_ = 0;
  std::uint64_t list_stamp_ = 0;
  std::vector<Vec3> plane_point_at_build_;  // [m]
  std::size_t cylinders_ = 0;
};

}  // namespace tpd::mechanics
