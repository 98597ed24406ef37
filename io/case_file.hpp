// A case: everything one run needs, read from a TOML file (plus --set overrides) and fully checked
// before anything is written. cases/README.md documents every key.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "coupling/effects.hpp"
#include "mechanics/material.hpp"
#include "mechanics/packing.hpp"
#include "mechanics/walls.hpp"

namespace tpd::io {

struct WallSpec {
  enum class Type { plane, cylinder } type = Type::plane;
  std::string name;
  mechanics::Vec3 point, normal;  // [m], [-] plane
  double axis_x = 0.0, axis_y = 0.0, radius = 0.0;  // [m] cylinder (axis along z)
  mechanics::WallMotion motion = mechanics::WallMotion::fixed;
  double speed = 0.0;  // [m/s]
  double load = 0.0;   // [N]
  double mass = 1.0;   // [kg]
  std::optional<std::string> material;  // none: rigid
  std::optional<double> friction;       // [-] none: the particle material's
};

// A change a stage makes to a wall when it starts.
struct WallChange {
  std::string wall;
  mechanics::WallMotion motion = mechanics::WallMotion::fixed;
  double speed = 0.0, load = 0.0;  // [m/s], [N]
  std::optional<double> mass;      // [kg]
  bool touch = false;  // move the wall along its normal until it just touches the nearest grain
};

struct StageSpec {
  enum class Type { settle, run } type = Type::settle;
  std::string name;
  double duration = 0.0;      // [s] run: the time to advance; settle: the time limit
  double ke_tolerance = 0.0;  // [J] settle: stop when the kinetic energy falls below this
  double min_duration = 0.0;  // [s] settle: never stop before this
  double local_damping = 0.0; // [-] Cundall alpha
  std::vector<WallChange> wall_changes;
};

struct ParticleSpec {
  std::string material;
  std::size_t count = 0;
  mechanics::LatticeSpec lattice;
  mechanics::RadiusSpec radii;
  std::uint64_t seed = 1;
};

struct OutputSpec {
  double frame_interval = 0.0;   // [s] 0: first and last frame only
  double series_interval = 0.0;  // [s]
};

struct Case {
  std::string file;  // path of the case file
  std::string name;
  int dimension = 3;
  coupling::EffectSet effects;
  mechanics::Vec3 gravity;                          // [m/s^2]
  std::map<std::string, mechanics::Material> materials;  // the ones the case uses or defines
  ParticleSpec particles;
  std::vector<WallSpec> walls;
  double restitution = 0.5;         // [-]
  double time_step_fraction = 0.15; // [-] of the Rayleigh time
  double skin = 0.0;                // [m] neighbour-list skin
  std::vector<StageSpec> stages;
  OutputSpec output;
  std::vector<std::string> overrides;  // the --set assignments applied
};

// The initial packing the case describes: lattice sites inside the region and inside every wall
// (with room for the largest grain), lowest first, and the seeded radii. Fewer sites than
// particles.count is a CaseError.
struct InitialPacking {
  std::vector<mechanics::Vec3> positions;  // [m]
  std::vector<double> radii;               // [m]
};
InitialPacking initial_packing(const Case& c);

// Reads and checks the case; throws CaseError with file:line, key and what is allowed.
Case load_case(const std::string& file, const std::vector<std::string>& overrides = {});
Case parse_case(const std::string& text, const std::string& file, const std::vector<std::string>& overrides = {});

}  // namespace tpd::io
