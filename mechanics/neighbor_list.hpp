// Verlet half neighbour list built from a cell list (cost linear in N). A pair i < j is listed when
// |x_i - x_j| < r_i + r_j + skin; the list stays valid while 2 max|dx| + 2 max|dr| < skin.
// Each listed pair carries its tangential history, carried over when the list is rebuilt.
#pragma once
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "mechanics/particles.hpp"

namespace tpd::mechanics {

class NeighborList {
 public:
  // skin [m]; keep_history: allocate the per-pair tangential history (only with friction).
  NeighborList(double skin, bool keep_history) : skin_(skin), keep_history_(keep_history) {}

  // Rebuilds if any particle moved or grew enough to break the list; returns true if it rebuilt.
  bool update(const Particles& p);
  // Whether the list still holds every pair that can touch: the test update() makes before it rebuilds.
  bool valid(const Particles& p) const;
  // What that test measures over the grains [0, count): the largest squared displacement [m^2] and growth
  // [m] since the build; the list holds while 2 sqrt(dx2) + 2 dr < skin. Infinite when the list was built
  // for other particles.
  struct Drift {
    double dx2 = 0.0, dr = 0.0;
  };
  Drift drift(const Particles& p, std::size_t count) const;
  bool holds(const Drift& d) const { return 2.0 * std::sqrt(d.dx2) + 2.0 * d.dr < skin_; }
  void rebuild(const Particles& p);
  // The same pairs with their springs after the grains were permuted (grain order[k] is now grain k):
  // rows, partners and the reference state renumbered, rows sorted again; a new stamp.
  void renumber(const std::vector<std::uint32_t>& order);

  // CSR rows: for particle i the partners are partner[offset[i] .. offset[i+1]), all > i, sorted.
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> partner;
  std::vector<Vec3> history;  // [m] tangential spring per listed pair; empty without friction

  double skin() const { return skin_; }
  std::size_t rebuilds() const { return rebuilds_; }
  // Grains of the reference state (positions and radii at the last build); ~0 when the two differ.
  std::size_t particles_at_build() const {
    return position_at_build_.size() == radius_at_build_.size() ? radius_at_build_.size() : ~std::size_t{0};
  }
  // The checkpointed fields (io/checkpoint_archive.hpp): the rows, their history and the reference state
  // the validity test compares against, so a restored list rebuilds exactly when the original would have.
  // The loader takes any sizes; coupling/checkpoint.cpp then checks the rows against the particles.
  template <class Archive, class Self>
  static void checkpoint_fields(Archive& a, Self& nb) {
    a.integers_resized("neighbors/offset", nb.offset);
    a.integers_resized("neighbors/partner", nb.partner);
    a.reals_resized("neighbors/history", nb.history);
    a.reals_resized("neighbors/position_at_build", nb.position_at_build_);
    a.reals_resized("neighbors/radius_at_build", nb.radius_at_build_);
    a.integer_pack("neighbors/rebuilds", 1, nb.rebuilds_);
    if constexpr (Archive::loading) nb.stamp_ = next_stamp();
  }
  // Changes whenever the list is rebuilt or restored (unique over the process): what lists derived from
  // this one (the walls' candidates) compare to know they belong to the current list.
  std::uint64_t stamp() const { return stamp_; }
  std::size_t bytes() const;

 private:
  double skin_;  // [m]
  bool keep_history_;
  std::size_t rebuilds_ = 0;
  std::uint64_t stamp_ = 0;
  static std::uint64_t next_stamp();
  // The three passes of a rebuild: bin the grains into cells, list each grain's partners in its own and
  // the adjacent cells, carry the tangential history of the pairs that stay over to the new list.
  struct CellGrid;
  void bin(const Particles& p, const CellGrid& g);
  void find_partners(const Particles& p, const CellGrid& g);
  void carry_history();
  std::vector<Vec3> position_at_build_;  // [m]
  std::vector<double> radius_at_build_;  // [m]
  // Cell-list scratch, kept between rebuilds to avoid reallocation.
  std::vector<std::uint32_t> cell_start_, cell_particles_, particle_cell_;
  std::vector<std::uint32_t> new_offset_, new_partner_;
  std::vector<Vec3> new_history_;
};

}  // namespace tpd::mechanics
