// The run's health check: a state worth writing has finite positions, velocities, spins, radii,
// temperatures and wall states; no contact overlapping more than max_overlap of the smaller radius
// (Hertz, d << r, is far outside its range there); and every grain inside every wall:
// (x_i - p).n >= r_i (1 - max_overlap) for a plane, rho_i + r_i (1 - max_overlap) <= R for a cylinder.
#pragma once
#include <optional>
#include <stdexcept>
#include <string>

#include "coupling/scene.hpp"

namespace tpd::coupling {

// Thrown by the stage loop when a check fails: the state is broken and nothing of it is written.
class Diverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The first thing wrong with the scene, in words that name the grain (or wall), the quantity and its
// value; nothing when the state is healthy. O(N) plus one pass over the contact candidates.
std::optional<std::string> find_health_problem(const Scene& scene, double max_overlap);
// The same test of the mechanics alone: what a rank of a decomposed stage makes of its own part (its
// grains, ghosts and walls) at every check, so that a grain escaping with a finite state is seen there.
std::optional<std::string> find_mechanics_problem(const mechanics::MechanicsSystem& s, double max_overlap);

}  // namespace tpd::coupling
