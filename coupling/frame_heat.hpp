// The heat side of a frame of a run with conduction (io/frames_writer.hpp: FrameHeat): the temperatures,
// the conductance H = 2 k a of each contact of the frame's graph (thermal/conductance_network.hpp) and the
// walls' temperatures at the frame's time.
#pragma once
#include <vector>

#include "coupling/scene.hpp"
#include "io/frames_writer.hpp"
#include "mechanics/contact_graph.hpp"
#include "thermal/conductance_network.hpp"

namespace tpd::coupling {

// What a FrameHeat points into, kept from one frame to the next.
struct FrameHeatBuffers {
  thermal::ConductanceNetwork network;
  std::vector<double> conductance;       // [W/K] per contact
  std::vector<double> wall_temperature;  // [K] per wall
};

// sc must have conduction; g is the graph of its current state. The result points into sc and b.
io::FrameHeat frame_heat(const Scene& sc, const mechanics::ContactGraph& g, FrameHeatBuffers& b);

}  // namespace tpd::coupling
