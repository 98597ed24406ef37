// A scene's grains in another order: the mechanics (mechanics/spatial_sort.hpp) and, with them, every
// per-grain array of the heat side (temperatures, capacities, the operator's nodes) and of the split (the
// dynamic response's radius targets), so the run goes on as before with only the order of its sums changed.
// A run sorts at its restart points (a mechanics stage's checks; a heat stage's checks, where the thermal
// integrator restarts in every run alike) once sort_interval DEM steps have passed since the last sort.
#pragma once
#include <cstdint>
#include <vector>

#include "coupling/scene.hpp"

namespace tpd::coupling {

// Grain order[k] goes to slot k (moving grains stay before glued ones); the heat operator is rebuilt on
// the new numbering and the thermal integrator restarts.
void apply_order(Scene& scene, const std::vector<std::uint32_t>& order);

// Puts the grains in spatial order when sort_interval steps have passed since the last sort (nothing to
// do when they already are). Returns whether it moved any grain.
bool sort_if_due(Scene& scene);

}  // namespace tpd::coupling
