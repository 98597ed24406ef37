// The per-pair constants of mechanics/pair_constants.hpp, one pass over the listed pairs at each build.
#include "mechanics/pair_constants.hpp"

#include <cmath>

namespace tpd::mechanics {
namespace {
bool same_law(const PairLaw& a, const PairLaw& b) {
  return a.e_star == b.e_star && a.g_star == b.g_star && a.friction == b.friction && a.damping_factor == b.damping_factor;
}
}  // namespace

bool PairConstants::valid(const NeighborList& nl, const ContactTable& laws) const {
  if (list_stamp_ != nl.stamp() || laws_.size() != laws.count() * laws.count()) return false;
  for (std::size_t a = 0; a < laws.count(); ++a)
    for (std::size_t b = 0; b < laws.count(); ++b)
      if (!same_law(laws_[a * laws.count() + b], laws(a, b))) return false;
  return true;
}

void PairConstants::build(const Particles& p, const NeighborList& nl, const ContactTable& laws) {
  const std::size_t count = laws.count();
  laws_.resize(count * count);
  lanes.resize(count * count);
  for (std::size_t a = 0; a < count; ++a)
    for (std::size_t b = 0; b < count; ++b) {
      laws_[a * count + b] = laws(a, b);
      lanes[a * count + b] = law_lane(laws(a, b));
    }
  const std::size_t pairs = nl.partner.size();
  damping.resize(pairs);
  law.resize(pairs);
  const std::size_t rows = nl.offset.empty() ? 0 : nl.offset.size() - 1;
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      const std::size_t row = static_cast<std::size_t>(p.material[i]) * count + p.material[j];
      const PairLaw& l = laws_[row];
      // A glued partner is part of its wall: infinite mass, m* = m_i.
      const double m_star = j < p.mobile ? p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]) : p.mass[i];  // [kg]
      damping[k] = l.damping_factor * std::sqrt(2.0 * l.e_star * m_star);
      law[k] = static_cast<std::uint32_t>(row);
    }
  }
  single_law = pairs > 0 ? law[0] : (lanes.empty() ? kMixed : 0);
  for (std::size_t k = 1; k < pairs && single_law != kMixed; ++k)
    if (law[k] != single_law) single_law = kMixed;
  if (single_law != kMixed) law = {};  // nothing to stream per pair
  list_stamp_ = nl.stamp();
}

std::size_t PairConstants::bytes() const {
  return damping.capacity() * sizeof(double) + law.capacity() * sizeof(std::uint32_t) +
         lanes.capacity() * sizeof(LawLane) + laws_.capacity() * sizeof(PairLaw);
}

}  // namespace tpd::mechanics
