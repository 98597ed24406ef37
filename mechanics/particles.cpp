// Particle storage: m = rho (4/3) pi r0^3, I = (2/5) m r^2.
#include "mechanics/particles.hpp"

#include <numbers>
#include <stdexcept>

namespace tpd::mechanics {

namespace {

// Appends grain fields: a sphere of radius r [m] and density [kg/m^3] at rest at x [m].
void append(Particles& p, const Vec3& x, double r, double density, std::uint16_t row) {
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  p.position.push_back(x);
  p.velocity.push_back({});
  p.angular_velocity.push_back({});
  p.force.push_back({});
  p.torque.push_back({});
  p.radius.push_back(r);
  p.reference_radius.push_back(r);
  p.mass.push_back(m);
  p.inv_mass.push_back(0.0);
  p.inv_inertia.push_back(0.0);
  p.material.push_back(row);
  p.id.push_back(static_cast<std::uint32_t>(p.id.size()));
  p.inv_mass.back() = p.true_inv_mass(p.size() - 1);
  p.inv_inertia.back() = p.true_inv_inertia(p.size() - 1);
}

}  // namespace

void Particles::add(const Vec3& x, double r, double density, std::uint16_t material_index) {
  if (glued() != 0) throw std::logic_error("Particles::add: a moving grain after a glued one");
  append(*this, x, r, density, material_index);
  ++mobile;
}

void Particles::add_glued(const Vec3& x, double r, double density, std::uint16_t law_row, std::uint32_t wall) {
  append(*this, x, r, density, law_row);
  inv_mass.back() = 0.0;  // never moved by any integrator
  inv_inertia.back() = 0.0;
  glued_wall.push_back(wall);
}

void Particles::set_radius(std::size_t i, double r) {
  radius[i] = r;
  if (i < mobile) inv_inertia[i] = true_inv_inertia(i);
}

std::size_t Particles::bytes() const {
  return (position.capacity() + velocity.capacity() + angular_velocity.capacity() + force.capacity() +
          torque.capacity()) * sizeof(Vec3) +
         (radius.capacity() + reference_radius.capacity() + mass.capacity() + inv_mass.capacity() +
          inv_inertia.capacity()) * sizeof(double) +
         material.capacity() * sizeof(std::uint16_t) + (glued_wall.capacity() + id.capacity()) * sizeof(std::uint32_t);
}

}  // namespace tpd::mechanics
