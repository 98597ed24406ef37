// What a mechanics state is measured by: kinetic energy E_k = sum 1/2 m v^2 + 1/2 I w^2, the contact
// list with elastic Hertz normal forces F_n = 4/3 E* sqrt(R*) d^(3/2), and the mean coordination number.
#pragma once
#include <cstdint>
#include <vector>

#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

struct ContactRecord {
  std::uint32_t i = 0;
  std::int32_t j = 0;         // partner particle, or -(1 + w) for wall w (planes first, then cylinders)
  double overlap = 0.0;       // [m]
  double normal_force = 0.0;  // [N] elastic Hertz normal force
};

double kinetic_energy(const MechanicsSystem& s);  // [J]

// Every current contact (overlap > 0) of particle pairs and particle-wall pairs.
std::vector<ContactRecord> collect_contacts(const MechanicsSystem& s);

struct ContactCounts {
  std::size_t particle_pairs = 0;
  std::size_t wall_contacts = 0;
  double mean_coordination = 0.0;  // [-] 2 pairs / N: particle-particle contacts only, rattlers included
};
ContactCounts count_contacts(const std::vector<ContactRecord>& contacts, std::size_t particle_count);

}  // namespace tpd::mechanics
