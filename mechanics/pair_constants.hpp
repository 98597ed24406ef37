// Per listed pair of the neighbour list, the constants of its contact law that hold until the list is
// rebuilt: the damping coefficient c sqrt(2 E* m*) (gamma_n = c sqrt(S_n m*) with S_n = 2 E* a, and the
// masses never change) and the pair's law. R* is not among them: the grains expand between two builds,
// so the kernel takes R* = r_i r_j / (r_i + r_j) from the current radii.
#pragma once
#include <cstdint>
#include <vector>

#include "mechanics/contact_batch.hpp"
#include "mechanics/contact_law.hpp"
#include "mechanics/neighbor_list.hpp"
#include "mechanics/particles.hpp"

namespace tpd::mechanics {

struct PairConstants {
  std::vector<double> damping;     // [kg/(s m^(1/2))] per listed pair
  std::vector<std::uint32_t> law;  // per listed pair: its row of `lanes`; empty when they all share one
  std::vector<LawLane> lanes;      // per ordered pair of law indices (a, b): row a * count + b
  // The row every listed pair uses when they all use the same one (one material among the grains, the
  // common case: the walls' rows are the walls' business), so the kernel reads it once and `law` holds
  // nothing; kMixed otherwise.
  static constexpr std::uint32_t kMixed = ~std::uint32_t{0};
  std::uint32_t single_law = kMixed;

  // Whether these belong to the list with this stamp and to this table of laws.
  bool valid(const NeighborList& nl, const ContactTable& laws) const;
  void build(const Particles& p, const NeighborList& nl, const ContactTable& laws);
  std::size_t bytes() const;

 private:
  std::uint64_t list_stamp_ = 0;
  std::vector<PairLaw> laws_;  // the table they were built from
};

}  // namespace tpd::mechanics
