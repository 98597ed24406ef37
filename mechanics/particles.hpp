// Particle state in field-wise structure-of-arrays form: one contiguous array per field, indexed by
// particle. Spheres: m = rho 4/3 pi r0^3 is fixed for ever; I = 2/5 m r^2 follows the current radius.
#pragma once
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

}  // namespace tpd::mechanics
