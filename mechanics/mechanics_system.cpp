// Memory accounting of a mechanics run (bytes per particle for the benchmark).
#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

std::size_t MechanicsSystem::bytes() const {
  return particles.bytes() + neighbors.bytes() + wall_history.capacity() * sizeof(Vec3);
}

}  // namespace tpd::mechanics
