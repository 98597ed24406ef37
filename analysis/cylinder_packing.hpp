// Packing fraction of a bed in a vertical cylinder (the paper's Fig. 10): of the whole bed from its height,
//   phi_bed = sum V_i / (pi R^2 H),  H = 2 <z_i - z_bottom>  (a uniform column's centre of mass is at H/2),
// and of a measuring cylinder `gap` away from the side wall, the bottom and the free surface,
//   phi_core = sum_i |sphere_i inside| / (pi (R - gap)^2 (H - 2 gap)),
// with each sphere's part inside computed exactly (caps) or by Gauss-Legendre over its slices (discs
// cut by the measuring circle) when it straddles the measuring cylinder's side. The rest of the bed is
// split the same way into the ring (within `gap` of the side wall, below H - gap), the top layer (the
// last `gap` below H, wall to wall) and the bottom layer (the first `gap`, inside the ring), so that
// compaction can be told apart by region (issue 17).
#pragma once
#include <vector>

#include "mechanics/vec3.hpp"

namespace tpd::analysis {

struct CylinderPacking {
  double bed_height = 0.0;  // [m] H
  double phi_bed = 0.0;     // [-]
  double phi_core = 0.0;    // [-] 0 when the bed is too small for the measuring cylinder
  double core_grains = 0.0; // [-] grain volume inside the measuring cylinder, in mean grain volumes
  double phi_ring = 0.0;    // [-] the side wall's ring
  double phi_top = 0.0;     // [-] the top layer
  double phi_bottom = 0.0;  // [-] the bottom layer
};

CylinderPacking cylinder_packing(const std::vector<mechanics::Vec3>& positions, const std::vector<double>& radii,
                                 double axis_x, double axis_y, double radius, double bottom_z, double gap);

// The volume of a sphere (centre at distance d from the axis, height zc, radius r) inside the cylinder
// of radius R between z_lo and z_hi [m^3].
double sphere_volume_in_cylinder(double d, double zc, double r, double R, double z_lo, double z_hi);

}  // namespace tpd::analysis
