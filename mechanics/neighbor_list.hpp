// Verlet half neighbour list built from a cell list (cost linear in N). A pair i < j is listed when
// |x_i - x_j| < r_i + r_j + skin; the list stays valid while 2 max|dx| + 2 max|dr| < skin.
// Each listed pair carries its tangential history, carried over when the list is rebuilt.
#pragma once
#include <cstdint>
#include <vector>

#include "mechanics/particles.hpp"

namespace tpd::mechanics {

class NeighborList {
 public:
  // skin [m]; keep_history: allocate the per-pair tangential history (only with friction).
  NeighborList(double skin, bool keep_history) : skin_(skin), keep_history_(keep_history) {}

  // Rebuilds if any particle moved or grew enough to break the list; returns true if it rebuilt.
  bool update(const Particles& p);
  void rebuild(const Particles& p);

  // CSR rows: for particle i the partners are partner[offset[i] .. offset[i+1]), all > i, sorted.
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> partner;
  std::vector<Vec3> history;  // [m] tangential spring per listed pair; empty without friction

  double skin() const { return skin_; }
  std::size_t rebuilds() const { return rebuilds_; }
  std::size_t bytes() const;

 private:
  double skin_;  // [m]
  bool keep_history_;
  std::size_t rebuilds_ = 0;
  std::vector<Vec3> position_at_build_;  // [m]
  std::vector<double> radius_at_build_;  // [m]
  // Cell-list scratch, kept between rebuilds to avoid reallocation.
  std::vector<std::uint32_t> cell_start_, cell_particles_, particle_cell_;
  std::vector<std::uint32_t> new_offset_, new_partner_;
  std::vector<Vec3> new_history_;
};

}  // namespace tpd::mechanics
