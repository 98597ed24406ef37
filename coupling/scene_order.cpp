// The scene's grains renumbered (coupling/scene_order.hpp): the mechanics permutes its own arrays, the
// heat side its per-node ones; the network is then rebuilt from the renumbered contacts.
#include "coupling/scene_order.hpp"

#include "mechanics/spatial_sort.hpp"

namespace tpd::coupling {
namespace {

template <class V>
void permute(V& v, const std::vector<std::uint32_t>& order) {
  if (static_cast<std::size_t>(v.size()) > order.size()) return;
  V out = v;
  for (std::size_t k = 0; k < static_cast<std::size_t>(v.size()); ++k) out[static_cast<Eigen::Index>(k)] = v[static_cast<Eigen::Index>(order[k])];
  v.swap(out);
}

}  // namespace

void apply_order(Scene& scene, const std::vector<std::uint32_t>& order) {
  mechanics::MechanicsSystem& s = scene.mechanics;
  mechanics::apply_order(s, order);
  if (scene.thermal) {
    thermal::ThermalState& th = *scene.thermal;
    permute(th.temperature, order);
    permute(th.capacity, order);
    th.op.set_capacity(th.capacity);
    th.op_revision = ~std::uint64_t{0};  // the network names the old slots: follow() rebuilds it
    th.follow(s, s.time);
    th.integrator->changed(thermal::Change::state);
  }
  // The coupling's radius ramp is kept by grain id: it follows the grains without a permutation.
}

bool sort_if_due(Scene& scene) {
  mechanics::MechanicsSystem& s = scene.mechanics;
  if (s.sort_interval == 0) return false;
  // The DEM steps that moved the grains so far: a relaxation's substeps are not in s.steps (relax() keeps
  // the clock), so with quasi-static expansion the split's count of them is added.
  std::uint64_t moves = s.steps;
  if (scene.coupling && scene.schedule.response == model::MechanicsMode::quasi_static)
    moves += static_cast<std::uint64_t>(scene.coupling->stats.substeps);
  if (moves < s.sorted_at + s.sort_interval) return false;
  s.sorted_at = moves;
  const std::vector<std::uint32_t> order = mechanics::spatial_order(s);
  if (mechanics::is_identity(order)) return false;
  apply_order(scene, order);
  ++s.sorts;
  return true;
}

}  // namespace tpd::coupling
