// Particle state in field-wise structure-of-arrays form: one contiguous array per field, indexed by
// particle. Spheres: m = rho 4/3 pi r0^3 is fixed for ever; I = 2/5 m r^2 follows the current radius.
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
  std::vector<double> inv_mass;        // [1/kg]
  std::vector<double> inv_inertia;     // [1/(kg m^2)] 1 / (2/5 m r^2)
  std::vector<std::uint16_t> material;  // index into the run's material table

  std::size_t size() const { return radius.size(); }

  void add(const Vec3& x, double r, double density, std::uint16_t material_index);
  // Sets the current radius and recomputes the moment of inertia; the mass does not change.
  void set_radius(std::size_t i, double r);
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
  a.integers_fixed("particles/material", p.material);  // never changes in a run: compared, not restored
}

}  // namespace tpd::mechanics
