// The order of a 3D bed (issue 17's measures): the fraction of crystalline grains by the ten Wolde test
// (analysis/crystalline_order.hpp) over all grains and over the core, and the contacts' fabric. The core
// is the grains whose centres lie 2 mean diameters inside every wall (planes and cylinders) and between
// the bottom + gap and the bed height H = 2 <z - z_bottom> - gap: in a cylinder bed, the centres inside
// the measuring cylinder of analysis/cylinder_packing.hpp, whose solid fractions (core, ring, top and
// bottom layers, gap 2 mean diameters) come with it for a bed in a cylinder.
#pragma once
#include <cstdint>
#include <vector>

#include "analysis/bed_study.hpp"
#include "analysis/crystalline_order.hpp"
#include "analysis/cylinder_packing.hpp"

namespace tpd::analysis {

std::vector<std::uint8_t> core_grains(const BedSnapshot& s, double gap);

struct BedOrder {
  double crystalline = 0.0;       // [-] fraction of all grains; NaN in 2D
  double crystalline_core = 0.0;  // [-] of the core's grains; NaN in 2D or without a core
  std::size_t core = 0;           // grains in the core
  Fabric fabric;                  // of the particle-particle contacts
  CylinderPacking packing;        // in the first cylinder on the bottom; NaN without a cylinder
};
BedOrder bed_order(const BedSnapshot& s);

}  // namespace tpd::analysis
