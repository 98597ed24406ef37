// What a mechanics state is measured by besides its contacts (mechanics/contact_graph.hpp): the kinetic
// energy E_k = sum 1/2 m v^2 + 1/2 I w^2.
#pragma once

#include "mechanics/mechanics_system.hpp"

namespace tpd::mechanics {

double kinetic_energy(const MechanicsSystem& s);  // [J]
// [J] of the grains 0..count-1 (moving ones: a rank of a decomposed bed passes its own).
double kinetic_energy(const Particles& p, std::size_t count);

}  // namespace tpd::mechanics
