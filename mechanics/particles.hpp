// Particle state in field-wise structure-of-arrays form: one contiguous array per field, indexed by
// particle. Spheres: m = rho 4/3 pi r0^3 is fixed for ever; I = 2/5 m r^2 follows the current radius.
// Grains 0..mobile-1 move; the grains after them are glued to a wall (a rough wall's grains): they touch
// and conduct like grains but are part of their wall, so they never move, turn or expand.
#pragma once
#include <type_traits>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mechanics/vec3.hpp"

namespace tpd::mechanics {

struct Particles {
  std::vector<Vec3> position;          // [m]
  std::vector<Vec3> velocity;          // [m/s]
  std::vector<Vec3> angular_velocity;  // [rad/s]
  std::vector<Vec3> force;             // [N] accumulated each step
  std::vector<Vec3> torque;            // [N m] accumulated each step
  std::vector<double> radius;          // [m] current radius r
  std::vector<double> reference_radius;  // [m] r0, the radius at the reference temperature
  std::vector<double> mass;            // [kg]
  std::vector<double> inv_mass;        // [1/kg]; 0 for a glued grain
  std::vector<double> inv_inertia;     // [1/(kg m^2)] 1 / (2/5 m r^2); 0 for a glued grain
  // Row of the run's contact table: the grain's material, or for a glued grain its wall's row, so that
  // a grain touching it meets the wall's material and friction.
  std::vector<std::uint16_t> material;
  std::size_t mobile = 0;                 // grains 0..mobile-1 move; the rest are glued
  std::vector<std::uint32_t> glued_wall;  // per glued grain (i - mobile): its wall, in the run's wall numbering
  // Each grain's identity: its index when it was added. mechanics/spatial_sort.hpp moves it with the grain.
  std::vector<std::uint32_t> id;

  std::size_t size() const { return radius.size(); }
  std::size_t glued() const { return size() - mobile; }

  // A moving grain; all of them come before the first glued one.
  void add(const Vec3& x, double r, double density, std::uint16_t material_index);
  // A grain glued to wall `wall`, with the contact-table row `law_row` (the wall's).
  void add_glued(const Vec3& x, double r, double density, std::uint16_t law_row, std::uint32_t wall);
  // Sets the current radius and recomputes the moment of inertia; the mass does not change.
  void set_radius(std::size_t i, double r);
  // Moving grain i's own inverse mass [1/kg] and moment of inertia [1/(kg m^2)], what add and set_radius
  // store; a relaxation's density scaling (mechanics/density_scaling.hpp) raises them for a while and puts
  // these back, wherever the grain has travelled meanwhile.
  double true_inv_mass(std::size_t i) const { return 1.0 / mass[i]; }
  double true_inv_inertia(std::size_t i) const { return 1.0 / (0.4 * mass[i] * radius[i] * radius[i]); }
  std::size_t bytes() const;
};

// The checkpointed fields (io/checkpoint_archive.hpp), named once for capture and restore.
template <class Archive, class Self>
  requires std::is_same_v<std::remove_const_t<Self>, Particles>
void checkpoint_fields(Archive& a, Self& p) {
  a.reals("particles/position", p.position);
  a.reals("particles/velocity", p.velocity);
  a.reals("particles/angular_velocity", p.angular_velocity);
  a.reals("particles/force", p.force);
  a.reals("particles/torque", p.torque);
  a.reals("particles/radius", p.radius);
  a.reals("particles/reference_radius", p.reference_radius);
  a.reals("particles/mass", p.mass);
  a.reals("particles/inv_mass", p.inv_mass);
  a.reals("particles/inv_inertia", p.inv_inertia);
  // Each grain's identity. coupling/checkpoint.cpp first puts the fresh scene's grains in the checkpoint's
  // order by these ids, so that the fields here are then the same grains' and what never changes in a
  // run (the ids, the materials, the glued grains' walls) is compared, not restored. Files from before
  // sorting hold no ids: their grains were in id order.
  a.integers_fixed_if_present("particles/id", p.id);
  a.integers_fixed("particles/material", p.material);
  // The scene made the glued grains (from the case or its frames); files without them hold none.
  if (!p.glued_wall.empty()) a.integers_fixed("particles/glued_wall", p.glued_wall);
}

}  // namespace tpd::mechanics
