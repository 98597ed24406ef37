// A frame's heat side: the network of the frame's contacts built afresh (the one the heat operator holds
// may be of an earlier state), its conductances per contact, the walls' temperatures at the scene's time.
#include "coupling/frame_heat.hpp"

namespace tpd::coupling {

io::FrameHeat frame_heat(const Scene& sc, const mechanics::ContactGraph& g, FrameHeatBuffers& b) {
  const thermal::ThermalState& th = *sc.thermal;
  thermal::build_network(g, sc.mechanics.particles.material, th.conductivity, th.wall_conduction, b.network);
  thermal::contact_conductances(g, b.network, b.conductance);
  th.wall_temperatures(sc.mechanics.time, b.wall_temperature);
  return {th.temperature.data(), &b.conductance, &b.wall_temperature};
}

}  // namespace tpd::coupling
