// Case -> MechanicsSystem. Contact-table rows: 0..M-1 are the grain materials, M + w is wall w (its own
// row so every wall can carry its own friction and material; a wall without material is rigid).
#include "coupling/scene.hpp"

#include <algorithm>

#include "io/case_error.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::coupling {
namespace {

// The rough walls' grains, after the moving ones: each of its wall's material (case checks: every rough
// wall has one) and contact-table row, so a grain touching it meets that wall's law.
void add_glued_grains(const io::Case& c, const mechanics::GluedLayer& layer, mechanics::MechanicsSystem& s) {
  if (layer.position.empty()) return;
  if (c.coupling && c.coupling->relaxation == mechanics::RelaxMethod::newton)
    throw io::CaseError(c.file + ": coupling.relaxation = \"newton\" does not handle rough walls (glued grains); use \"fire\"");
  std::vector<std::size_t> case_wall(s.walls.count());  // run wall -> the case's wall
  for (std::size_t k = 0; k < c.walls.size(); ++k) case_wall[io::run_wall_index(c, k)] = k;
  const std::size_t species = c.particles.materials.size();
  for (std::size_t g = 0; g < layer.position.size(); ++g) {
    const std::size_t k = case_wall[layer.wall[g]];
    const mechanics::Material& m = c.materials.at(*c.walls[k].material);
    s.particles.add_glued(layer.position[g], layer.radius[g], m.density, static_cast<std::uint16_t>(species + k), layer.wall[g]);
  }
}

}  // namespace

mechanics::MechanicsSystem build_mechanics(const io::Case& c, const mechanics::ForceModel& model) {
  using namespace mechanics;
  MechanicsSystem s(model, c.skin);
  const bool friction = s.model.friction;
  std::vector<const Material*> grains;
  for (const std::string& name : c.particles.materials) grains.push_back(&c.materials.at(name));
  const std::size_t species = grains.size();

  const std::size_t rows = species + c.walls.size();
  std::vector<PairLaw> laws(rows * rows);
  ContactTable table(rows, std::move(laws));
  // Unlike materials meet with the smaller friction coefficient (as grains meet walls).
  for (std::size_t a = 0; a < species; ++a)
    for (std::size_t b = 0; b < species; ++b)
      table.at(a, b) = combine(grains[a], grains[b], c.restitution,
                               friction ? std::min(grains[a]->friction, grains[b]->friction) : 0.0);
  for (std::size_t w = 0; w < c.walls.size(); ++w) {
    const io::WallSpec& ws = c.walls[w];
    const Material* wall_material = ws.material ? &c.materials.at(*ws.material) : nullptr;
    for (std::size_t a = 0; a < species; ++a) {
      const Material& grain = *grains[a];
      const double mu = friction ? ws.friction.value_or(wall_material ? std::min(grain.friction, wall_material->friction)
                                                                      : grain.friction)
                                 : 0.0;
      table.at(a, species + w) = table.at(species + w, a) = combine(&grain, wall_material, c.restitution, mu);
    }
  }
  s.laws = std::move(table);

  for (std::size_t w = 0; w < c.walls.size(); ++w) {
    const io::WallSpec& ws = c.walls[w];
    const auto law_index = static_cast<std::uint16_t>(species + w);
    if (ws.type == io::WallSpec::Type::plane) {
      PlaneWall p;
      p.name = ws.name;
      p.point = ws.point;
      p.normal = ws.normal;
      p.motion = ws.motion;
      p.speed = ws.speed;
      p.load = ws.load;
      p.mass = ws.mass;
      p.law_index = law_index;
      s.walls.planes.push_back(p);
    } else {
      CylinderWall cyl;
      cyl.name = ws.name;
      cyl.axis_x = ws.axis_x;
      cyl.axis_y = ws.axis_y;
      cyl.radius = ws.radius;
      cyl.law_index = law_index;
      s.walls.cylinders.push_back(cyl);
    }
  }
  // Planes come first in the wall numbering (history, contact records): keep the case's order within each kind.

  const io::InitialPacking made = c.packing ? io::InitialPacking{} : io::initial_packing(c);
  const io::InitialPacking& packing = c.packing ? *c.packing : made;
  if (!packing.plane_points.empty()) {
    // A packing from an earlier run comes with its walls where that run left them (a load-driven lid).
    if (packing.plane_points.size() != s.walls.planes.size())
      throw io::CaseError(c.particles.from_frames + ": the frames have " + std::to_string(packing.plane_points.size()) +
                          " plane walls, the case " + std::to_string(s.walls.planes.size()));
    for (std::size_t w = 0; w < s.walls.planes.size(); ++w) s.walls.planes[w].point = packing.plane_points[w];
  }
  for (std::size_t i = 0; i < packing.positions.size(); ++i)
    s.particles.add(packing.positions[i], packing.radii[i], grains[packing.material[i]]->density, packing.material[i]);
  add_glued_grains(c, packing.glued, s);
  s.gravity = s.model.gravity ? c.gravity : Vec3{};
  s.dt = io::mechanics_time_step(c, packing);
  s.sort_interval = s.model.contact ? static_cast<std::uint64_t>(c.sort_interval) : 0;  // no list, nothing to keep local
  return s;
}

Scene build_scene(const io::Case& c) {
  Schedule schedule = build_schedule(c);
  mechanics::MechanicsSystem mechanics = build_mechanics(c, schedule.force_model);
  Scene scene{std::move(schedule), std::move(mechanics), std::nullopt, std::nullopt};
  if (scene.schedule.heat != HeatMode::none) {
    mechanics::advance(scene.mechanics, 0);  // contact list of the initial state
    scene.thermal = make_thermal_state(c, scene.mechanics);
  }
  if (scene.schedule.heat == HeatMode::split) {
    CouplingState e;
    for (const std::string& name : c.particles.materials) e.beta.push_back(c.materials.at(name).thermal_expansion);
    e.spec = *c.coupling;
    scene.coupling = std::move(e);
  }
  return scene;
}

}  // namespace tpd::coupling
