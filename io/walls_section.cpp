// [[walls]]: planes (fixed, moving, load-driven) and vertical cylinders, with their materials and friction.
#include <set>

#include "io/case_reading.hpp"

namespace tpd::io::detail {
namespace {

// `rough` and, for a cylinder, `rough_top`: a layer of glued grains (mechanics/rough_wall.hpp).
void read_roughness(TomlReader& w, const Case& c, WallSpec& ws) {
  ws.rough = w.boolean("rough", false);
  if (!ws.rough) {
    if (w.has("rough_top")) w.fail("rough_top", "belongs to a rough wall: set rough = true or remove it");
    return;
  }
  if (c.dimension != 3) w.fail("rough", "rough walls (glued grains) are built for dimension = 3 only");
  if (ws.motion != mechanics::WallMotion::fixed)
    w.fail("rough", "a rough wall's glued grains do not move: only a fixed wall can be rough (motion = \"fixed\")");
  if (!ws.material)
    w.fail("rough", "the glued grains take the wall's material: give this wall a material (e.g. material = \"glass\")");
  if (!c.particles.from_frames.empty()) {  // the frames bring the glued grains
    if (w.has("rough_top")) w.fail("rough_top", "the glued grains come from particles.from_frames; remove rough_top");
    return;
  }
  if (c.particles.arrangement != ParticleSpec::Arrangement::insertion)
    w.fail("rough", "rough walls are made with a poured packing: give [particles.insert] instead of a lattice "
                    "(lattice sites would overlap the glued grains)");
  if (ws.type == WallSpec::Type::cylinder) {
    const mechanics::InsertionSpec& ins = c.particles.insertion;
    ws.rough_top = w.number("rough_top", std::nullopt, Range{ins.region_min.z, ins.region_max.z, true, false});
  } else if (w.has("rough_top")) {
    w.fail("rough_top", "belongs to a rough cylinder; a plane's layer covers the particles' region");
  }
}

}  // namespace

std::vector<WallSpec> read_walls(TomlReader& root, const Case& c) {
  using mechanics::Vec3;
  std::vector<WallSpec> walls;
  std::set<std::string> wall_names;
  if (root.has("walls") && !model::has(c.effects, model::Effect::contact))
    root.fail("walls", "walls act on the grains through contacts: add effect 'contact' or remove the walls");
  for (TomlReader& w : root.tables("walls")) {
    WallSpec ws;
    ws.name = checked_name(w, "name", w.string("name", std::nullopt));
    if (!wall_names.insert(ws.name).second) w.fail("name", "wall name \"" + ws.name + "\" is used twice");
    const std::string type = w.choice("type", "plane", {"plane", "cylinder"});
    if (type == "plane") {
      ws.type = WallSpec::Type::plane;
      ws.point = w.vec3("point", std::nullopt);
      ws.normal = unit_normal(w);
      if (c.dimension == 2 && ws.normal.z != 0.0) w.fail("normal", "must lie in the plane (z = 0) in 2D");
      ws.motion = read_motion(w, "fixed");
      if (ws.motion == mechanics::WallMotion::velocity) ws.speed = w.number("speed", std::nullopt);
      if (ws.motion == mechanics::WallMotion::load) {
        ws.load = w.number("load", std::nullopt);
        ws.mass = w.number("mass", std::nullopt, positive);
      }
    } else {
      if (c.dimension == 2) w.fail("type", "a cylinder wall needs dimension = 3");
      ws.type = WallSpec::Type::cylinder;
      const Vec3 axis = w.vec3("axis_point", Vec3{});
      ws.axis_x = axis.x;
      ws.axis_y = axis.y;
      ws.radius = w.number("radius", std::nullopt, positive);
    }
    if (w.has("material")) {
      ws.material = w.string("material", std::nullopt);
      check_material(c, w, "material", *ws.material);
    } else {
      w.string("material", "");
    }
    if (w.has("friction")) {
      if (!model::has(c.effects, model::Effect::friction)) w.fail("friction", "wall friction belongs to effect 'friction', which the scene does not enable");
      ws.friction = w.number("friction", std::nullopt, non_negative);
    }
    read_roughness(w, c, ws);
    w.finish();
    walls.push_back(ws);
  }
  return walls;
}

}  // namespace tpd::io::detail
