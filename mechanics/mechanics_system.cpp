// Memory accounting of a mechanics run (bytes per particle for the benchmark).
#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

std::size_t MechanicsSystem::bytes() const {
  std::size_t scratch = wall_partials.capacity();
  for (const auto& v : thread_force) scratch += v.capacity();
  for (const auto& v : thread_torque) scratch += v.capacity();
  return particles.bytes() + neighbors.bytes() + wall_neighbors.bytes() + pair_constants.bytes() + contacts.bytes() +
         (wall_history.capacity() + scratch) * sizeof(Vec3);
}

}  // namespace tpd::mechanics
