// Tangential springs keyed by grain id, as they travel between the ranks of a decomposed bed
// (mechanics/domain_mechanics.hpp): a pair's key is lower id << 32 | higher id, its spring [m] as the lower
// id's row holds it; a wall spring's key is wall << 32 | grain id. Taken from a system's neighbour list and
// wall history, and put back into a rebuilt one.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

struct KeyedSpring {
  std::uint64_t key;
  Vec3 spring;  // [m]
};

inline std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
}
inline std::uint64_t wall_key(std::size_t w, std::uint32_t id) { return (std::uint64_t{w} << 32) | id; }

// The non-zero springs of s's rows [0, rows) whose pair has a grain `keep` accepts (keep(slot) -> bool),
// and the wall springs of those grains. Nothing without friction.
template <class Keep>
void collect_springs(const MechanicsSystem& s, std::size_t rows, Keep keep, std::vector<KeyedSpring>& pairs,
                     std::vector<KeyedSpring>& walls) {
  pairs.clear();
  walls.clear();
  if (!s.model.friction) return;
  const Particles& p = s.particles;
  const NeighborList& nl = s.neighbors;
  auto nonzero = [](const Vec3& h) { return h.x != 0.0 || h.y != 0.0 || h.z != 0.0; };
  if (nl.offset.size() == p.size() + 1 && nl.history.size() == nl.partner.size()) {
    pairs.reserve(nl.offset[rows]);
    for (std::size_t i = 0; i < rows; ++i)
      for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
        const std::uint32_t j = nl.partner[k];
        if (!nonzero(nl.history[k]) || !(keep(i) || keep(j))) continue;
        const std::uint32_t a = p.id[i], b = p.id[j];
        pairs.push_back({pair_key(a, b), a < b ? nl.history[k] : -nl.history[k]});
      }
  }
  const std::size_t n = p.size();
  if (s.wall_history.size() != s.walls.count() * n) return;
  for (std::size_t w = 0; w < s.walls.count(); ++w)
    for (std::size_t i = 0; i < rows; ++i)
      if (nonzero(s.wall_history[w * n + i]) && keep(i)) walls.push_back({wall_key(w, p.id[i]), s.wall_history[w * n + i]});
}

// Rebuilds s's neighbour list and wall candidates and gives every listed pair of the rows [0, rows) and
// every wall contact of those grains its spring from the lists (zero where there is none). A spring's
// grains are found by id through slot_of (id -> slot, refilled here); a key listed twice (a pair across a
// cut, from both its owners) keeps its first value, so the callers' order decides, the same on every rank.
void install_springs(MechanicsSystem& s, std::size_t rows, const std::vector<KeyedSpring>& pairs,
                     const std::vector<KeyedSpring>& walls, std::vector<std::uint32_t>& slot_of);

}  // namespace tpd::mechanics
