// The walls' candidate lists (mechanics/wall_neighbors.hpp): one O(W N) pass per neighbour-list rebuild, so
// that the force loop visits the few grains near each wall instead of every grain for every wall.
#include "mechanics/wall_neighbors.hpp"

#include <algorithm>

#include <cmath>

namespace tpd::mechanics {

void WallNeighbors::build(const Particles& p, const Walls& walls, double skin, std::uint64_t list_stamp) {
  const std::size_t n = p.mobile;  // a glued grain is part of its wall: it touches none
  offset.assign(1, 0);
  candidate.clear();
  plane_point_at_build_.clear();
  for (const PlaneWall& w : walls.planes) {
    for (std::size_t i = 0; i < n; ++i)
      if (dot(p.position[i] - w.point, w.normal) - p.radius[i] < skin) candidate.push_back(static_cast<std::uint32_t>(i));
    offset.push_back(static_cast<std::uint32_t>(candidate.size()));
    plane_point_at_build_.push_back(w.point);
  }
  for (const CylinderWall& w : walls.cylinders) {
    for (std::size_t i = 0; i < n; ++i) {
      const double rho = std::hypot(p.position[i].x - w.axis_x, p.position[i].y - w.axis_y);
      if (w.radius - rho - p.radius[i] < skin) candidate.push_back(static_cast<std::uint32_t>(i));
    }
    offset.push_back(static_cast<std::uint32_t>(candidate.size()));
  }
  particles_ = p.size();
  list_stamp_ = list_stamp;
  cylinders_ = walls.cylinders.size();
}

bool WallNeighbors::valid(const Particles& p, const Walls& walls, double skin, std::uint64_t list_stamp) const {
  if (list_stamp != list_stamp_ || particles_ != p.size() || plane_point_at_build_.size() != walls.planes.size() || cylinders_ != walls.cylinders.size())
    return false;
  for (std::size_t w = 0; w < walls.planes.size(); ++w) {
    const Vec3 moved = walls.planes[w].point - plane_point_at_build_[w];
    if (2.0 * norm(moved) >= skin) return false;
  }
  return true;
}

void WallNeighbors::renumber(const std::vector<std::uint32_t>& slot_of, std::uint64_t from, std::uint64_t to) {
  if (list_stamp_ != from || slot_of.size() != particles_) return;  // stale already: the next refresh rebuilds it
  for (std::uint32_t& c : candidate) c = slot_of[c];
  for (std::size_t w = 0; w + 1 < offset.size(); ++w)
    std::sort(candidate.begin() + offset[w], candidate.begin() + offset[w + 1]);
  list_stamp_ = to;
}

std::size_t WallNeighbors::bytes() const {
  return (offset.capacity() + candidate.capacity()) * sizeof(std::uint32_t) + plane_point_at_build_.capacity() * sizeof(Vec3);
}

}  // namespace tpd::mechanics
