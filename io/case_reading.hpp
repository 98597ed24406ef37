// The pieces of the case reader (io/case_file.cpp) that its section readers share: value ranges, small
// readers (materials, wall motion, unit normals, names, heat-stage timing, wall-temperature tables) and
// one reader per section of the case file, each returning the plain spec of its section.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/frames_reader.hpp"
#include "io/toml_reader.hpp"

namespace tpd::io::detail {

inline const Range positive{0.0, 1e300, true, false};
inline const Range non_negative{0.0, 1e300, false, false};
inline const Range fraction_open{0.0, 1.0, true, false};

mechanics::Material read_material(TomlReader& t, const std::string& name);
mechanics::WallMotion read_motion(TomlReader& t, const std::string& fallback);
mechanics::Vec3 unit_normal(TomlReader& t);
// How long a heat stage (or a cycle's phase) runs: `duration_key` seconds, or until steady state.
void read_heat_timing(TomlReader& s, StageSpec& st, const std::string& default_until, const char* duration_key);
// A table WALL = K of isothermal walls' temperatures.
std::vector<std::pair<std::string, double>> read_wall_temperatures(TomlReader& t, const ConductionSpec& cs);
double physical_memory_bytes();  // [B] the machine's physical memory (0 when unknown)
// A name that becomes part of a path (the case's: runs/NAME) or of a CSV header (a wall's): letters,
// digits, '_', '-' and '.', not starting with '.', at most 64 characters.
std::string checked_name(TomlReader& t, const std::string& key, const std::string& name);
// A material of c.materials, or a CaseError at `key` listing the known ones.
void check_material(const Case& c, TomlReader& t, const std::string& key, const std::string& name);

// The sections, read in this order by parse_case (each may use what the ones before put into c).
// [particles]; with from_frames, `frame` receives the frame read (so it is read once).
ParticleSpec read_particles(TomlReader& root, const Case& c, const std::string& file, std::optional<Frame>& frame);
std::vector<WallSpec> read_walls(TomlReader& root, const Case& c);
ConductionSpec read_conduction(TomlReader& t, const Case& c);  // [conduction]
CouplingSpec read_coupling(TomlReader& t, const Case& c);      // [coupling]
std::vector<StageSpec> read_stages(TomlReader& root, const Case& c);
OutputSpec read_output(TomlReader& root, const Case& c);

}  // namespace tpd::io::detail
