// What the world outside a run calls a grain: its id (Particles::id, its index when it was made). A run
// keeps its grains in spatial order (mechanics/spatial_sort.hpp); frames.h5 and the analyses see them in
// id order, so that a grain keeps its row in every frame and sorting changes no output beyond round-off.
// Contacts named by id come in one canonical order: grain pairs (lower id first) by (i, j), then the wall
// contacts by (wall, grain, force), a rough wall's glued grains among its own (before sorting existed,
// those came after every flat wall's contacts).
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "mechanics/contact_graph.hpp"
#include "mechanics/particles.hpp"

namespace tpd::mechanics {

// Whether slot k holds grain k for every k (nothing sorted yet, or the sort kept the order).
bool ids_in_order(const Particles& p);

// slot[id] = the slot of grain id, for every grain p holds (any ids); ~0 for the ids in between it does not.
void slots_by_id(const Particles& p, std::vector<std::uint32_t>& slot);

// The first n values of v (one per slot) in id order: out[id[k]] = v[k], k < n. The ids of slots 0..n-1
// must be 0..n-1 (n = size, or n = mobile: the moving grains' ids come before the glued ones').
template <class T>
void to_id_order(const Particles& p, const T* v, std::size_t n, std::vector<T>& out) {
  out.resize(n);
  for (std::size_t k = 0; k < n; ++k) out[p.id[k]] = v[k];
}

// The canonical order of g's contacts: contact order[k] of g is the k-th (ties, which only a grain
// touching two glued grains of one wall with the same force could make, keep g's order).
void canonical_contact_order(const Particles& p, const ContactGraph& g, std::vector<std::uint32_t>& order);

// The contacts of g with grains named by id, in the canonical order above; wall partners keep
// contact_graph.hpp's encoding (j < 0: wall -(1 + j)). In a pair the first grain has the lower id.
void contacts_by_id(const Particles& p, const ContactGraph& g, std::vector<std::pair<std::int64_t, std::int64_t>>& pair,
                    std::vector<double>& force);
// The same from an order made by canonical_contact_order (for callers that need the order as well).
void contacts_by_id(const Particles& p, const ContactGraph& g, const std::vector<std::uint32_t>& order,
                    std::vector<std::pair<std::int64_t, std::int64_t>>& pair, std::vector<double>& force);

}  // namespace tpd::mechanics
