// The radius ramp of mechanics/radius_ramp.hpp: r_k = r_from + (k / n) (r_to - r_from), r_n = r_to.
#include "mechanics/radius_ramp.hpp"

#include <stdexcept>

namespace tpd::mechanics {

void RadiusRamp::apply(Particles& p, std::uint64_t k, std::uint64_t n) const {
  const double f = static_cast<double>(k) / static_cast<double>(n);
  for (std::size_t i = 0; i < p.mobile; ++i) {
    const std::uint32_t id = p.id[i];
    p.set_radius(i, k == n ? to[id] : from[id] + f * (to[id] - from[id]));
  }
}

void advance_ramped(MechanicsSystem& s, const RadiusRamp& ramp, std::uint64_t n, StepHalo* halo) {
  if (ramp.from.size() != ramp.to.size())
    throw std::logic_error("advance_ramped: the ramp's start and end radii differ in count");
  for (std::size_t i = 0; i < s.particles.mobile; ++i)
    if (s.particles.id[i] >= ramp.to.size()) throw std::logic_error("advance_ramped: a moving grain's id is past the ramp's radii");
  for (std::uint64_t k = 1; k <= n; ++k) {
    ramp.apply(s.particles, k, n);
    advance(s, 1, {}, halo);
  }
}

}  // namespace tpd::mechanics
