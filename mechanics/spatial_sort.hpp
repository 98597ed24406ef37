// Grains kept in spatial order, as LAMMPS's atom sorting keeps atoms: every per-grain array is permuted
// so that the grains follow bins of half the neighbour grid's cell (edge r_max + skin/2) in row-major
// order (z, then y, then x), as LAMMPS's bins do, and grains that touch sit close in memory. The permutation moves each grain's whole
// state (Particles, with its id, the walls' tangential springs, the listed pairs' springs), so that the
// physics is the same up to the order of the sums. Moving grains stay before glued ones.
#pragma once
#include <cstdint>
#include <vector>

#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

// The new order: order[k] = the slot whose grain goes to slot k (moving grains, then glued ones).
std::vector<std::uint32_t> spatial_order(const Particles& p, double cell_edge);

// Permutes every per-grain field of s by `order` (the forces and torques too: they stay valid) and rebuilds
// the neighbour list with its springs carried over, the walls' candidate lists and the pair constants.
// Caches derived from the old order go stale (state_revision).
void apply_order(MechanicsSystem& s, const std::vector<std::uint32_t>& order);

// spatial_order with bins of half the neighbour grid's cell edge (edge r_max + skin / 2).
std::vector<std::uint32_t> spatial_order(const MechanicsSystem& s);
// Whether `order` leaves every grain where it is.
bool is_identity(const std::vector<std::uint32_t>& order);

// apply_order(s, spatial_order(s)).
void sort_spatially(MechanicsSystem& s);

}  // namespace tpd::mechanics
