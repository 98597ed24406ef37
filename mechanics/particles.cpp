// Particle storage: m = rho (4/3) pi r0^3, I = (2/5) m r^2.
#include "mechanics/particles.hpp"

#include <numbers>

namespace tpd::mechanics {

void Particles::add(const Vec3& x, double r, double density, std::uint16_t material_index) {
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  position.push_back(x);
  velocity.push_back({});
  angular_velocity.push_back({});
  force.push_back({});
  torque.push_back({});
  radius.push_back(r);
  reference_radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  material.push_back(material_index);
}

void Particles::set_radius(std::size_t i, double r) {
  radius[i] = r;
  inv_inertia[i] = 1.0 / (0.4 * mass[i] * r * r);
}

std::size_t Particles::bytes() const {
  return (position.capacity() + velocity.capacity() + angular_velocity.capacity() + force.capacity() +
          torque.capacity()) * sizeof(Vec3) +
         (radius.capacity() + reference_radius.capacity() + mass.capacity() + inv_mass.capacity() +
          inv_inertia.capacity()) * sizeof(double) +
         material.capacity() * sizeof(std::uint16_t);
}

}  // namespace tpd::mechanics
