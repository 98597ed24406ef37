// The case checks that need the initial packing; see case_checks.hpp.
#include "io/case_checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "io/toml_reader.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::io {

using mechanics::Vec3;

namespace {
// A settled bed touches its walls with overlaps of nanometres; a deep one would start the run with a
// Hertz blow-up.
constexpr double max_wall_overlap = 0.05;  // [-] of the grain's radius
}  // namespace

void check_walls_enclose_grains(const toml::table& doc, const Case& c, const InitialPacking& packing) {
  const toml::array* walls = doc["walls"].as_array();
  std::size_t plane = 0;
  for (std::size_t k = 0; k < c.walls.size(); ++k) {
    const WallSpec& w = c.walls[k];
    const TomlReader reader(*walls->at(k).as_table(), "walls." + std::to_string(k));
    Vec3 point = w.point;
    if (w.type == WallSpec::Type::plane && plane < packing.plane_points.size()) point = packing.plane_points[plane];
    if (w.type == WallSpec::Type::plane) ++plane;
    for (std::size_t i = 0; i < packing.positions.size(); ++i) {
      const Vec3& x = packing.positions[i];
      const double r = packing.radii[i];
      // gap: the distance [m] from the centre to the wall on the grains' side (negative: the wrong side).
      const double gap = w.type == WallSpec::Type::plane ? mechanics::dot(x - point, w.normal)
                                                         : w.radius - std::hypot(x.x - w.axis_x, x.y - w.axis_y);
      const std::string key = w.type == WallSpec::Type::plane ? "point" : "radius";
      std::ostringstream at;
      at << "grain " << i << " at (" << x.x << ", " << x.y << ", " << x.z << ") m";
      if (gap < 0.0)
        reader.fail(key, at.str() + " lies outside wall \"" + w.name + "\": the walls must enclose the grains" +
                             (w.type == WallSpec::Type::plane ? " (a plane's normal points into the bed)" : ""));
      if (r - gap > max_wall_overlap * r) {
        std::ostringstream m;
        m << at.str() << " overlaps wall \"" << w.name << "\" by " << 100.0 * (r - gap) / r
          << " % of its radius at the start; at most " << 100.0 * max_wall_overlap << " % is allowed";
        reader.fail(key, m.str());
      }
    }
  }
}

void check_rough_walls(const toml::table& doc, const Case& c, const InitialPacking& packing) {
  for (std::uint32_t w : packing.glued.wall)
    if (w >= c.walls.size())
      TomlReader(*doc["particles"].as_table(), "particles")
          .fail("from_frames", "the frames hold grains glued to wall " + std::to_string(w) + "; the case has " +
                                   std::to_string(c.walls.size()) + " walls: give it the walls of the run that made them");
  const toml::array* walls = doc["walls"].as_array();
  const bool from_frames = !c.particles.from_frames.empty();
  for (std::size_t k = 0; k < c.walls.size(); ++k) {
    const TomlReader reader(*walls->at(k).as_table(), "walls." + std::to_string(k));
    const std::uint32_t w = run_wall_index(c, k);
    const auto glued = static_cast<std::size_t>(std::count(packing.glued.wall.begin(), packing.glued.wall.end(), w));
    if (c.walls[k].rough && glued == 0)
      reader.fail("rough", from_frames ? "the frames of particles.from_frames hold no grains glued to wall \"" + c.walls[k].name +
                                             "\": start from a run made with this wall rough, or set rough = false"
                                       : "no grain could be glued to wall \"" + c.walls[k].name + "\" inside the other walls and the particles' region");
    if (!c.walls[k].rough && glued > 0)
      reader.fail("rough", "the frames of particles.from_frames hold " + std::to_string(glued) + " grains glued to wall \"" +
                               c.walls[k].name + "\": set rough = true (and keep its material)");
  }
}

// A macro-step shorter than the mechanics step [s] (a fraction of the Rayleigh time of the smallest grain)
// cannot hold a mechanics step: the operator split would be meaningless.
void check_time_step(const toml::table& doc, const Case& c, const InitialPacking& packing) {
  if (!c.time_step || packing.radii.empty()) return;
  const double limit = 0.5 * smallest_rayleigh_time(c, packing);
  if (*c.time_step <= limit) return;
  std::ostringstream msg;
  msg << "is " << *c.time_step << " s, above half the smallest grain's Rayleigh time (" << limit
      << " s): the explicit mechanics would be unstable; use at most that";
  TomlReader(*doc["contact"].as_table(), "contact").fail("time_step", msg.str());
}

void check_macro_step(const toml::table& doc, const Case& c, const InitialPacking& packing) {
  if (packing.radii.empty()) return;
  const double dt = mechanics_time_step(c, packing);
  const toml::table* table = doc["coupling"].as_table();  // absent: the defaults, reported on the root
  const TomlReader reader(table ? *table : doc, table ? "coupling" : "");
  const CouplingSpec& cp = *c.coupling;
  for (const auto& [key, value] : {std::pair{"macro_step", cp.macro_step}, std::pair{"min_step", cp.min_step}}) {
    if (value >= dt) continue;
    if (std::string(key) == "min_step" && !cp.adaptive) continue;
    std::ostringstream msg;
    msg << "is " << value << " s, below the mechanics time step " << dt
        << " s (contact.time_step, or time_step_fraction of the smallest grain's Rayleigh time): a macro-step must hold mechanics steps";
    if (table) reader.fail(key, msg.str());
    reader.fail("coupling", std::string("the default ") + key + " " + msg.str());
  }
}

}  // namespace tpd::io
