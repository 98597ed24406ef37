// Case file reader: TOML (toml++) -> Case, strict about keys, types, ranges and effects. parse_case reads
// the top level (name, dimension, effects, gravity, contact, materials), hands each section to its reader
// (io/case_reading.hpp) and makes the initial packing once, for the checks that need it and for the scene.
#include "io/case_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/case_checks.hpp"
#include "io/case_reading.hpp"

namespace tpd::io {

using namespace detail;
using model::Effect;
using mechanics::Vec3;

namespace {

void read_effects(TomlReader& root, Case& c) {
  const std::vector<std::string> effect_names = root.strings("effects");
  if (!root.has("effects")) root.fail("effects", "missing; list the effects the scene needs, from: " +
                                                   model::effect_names_allowed());
  for (const std::string& e : effect_names) {
    const auto effect = model::effect_from_name(e);
    if (!effect) root.fail("effects", "unknown effect \"" + e + "\"; allowed: " + model::effect_names_allowed());
    if (model::has(c.effects, *effect)) root.fail("effects", "effect \"" + e + "\" is listed twice");
    model::add(c.effects, *effect);
  }
  if (const std::string problem = model::check_dependencies(c.effects); !problem.empty()) root.fail("effects", problem);
}

// A section that belongs to an effect is an error when the effect is off.
std::optional<TomlReader> section_for(TomlReader& root, const Case& c, const std::string& key, Effect effect) {
  const bool enabled = model::has(c.effects, effect);
  if (root.has(key) && !enabled)
    root.fail(key, "this section belongs to effect '" + std::string(model::effect_name(effect)) +
                       "', which the scene does not enable (add it to 'effects' or remove the section)");
  return enabled ? root.table(key) : std::nullopt;
}

// [gravity] and [contact].
void read_body_and_contact(TomlReader& root, Case& c) {
  if (auto g = section_for(root, c, "gravity", Effect::gravity)) {
    c.gravity = g->vec3("acceleration", Vec3{0.0, 0.0, -9.81});
    if (c.dimension == 2 && c.gravity.z != 0.0) g->fail("acceleration", "must lie in the plane (z = 0) in 2D");
    g->finish();
  } else if (model::has(c.effects, Effect::gravity)) {
    c.gravity = c.dimension == 2 ? Vec3{0.0, -9.81, 0.0} : Vec3{0.0, 0.0, -9.81};
  }
  if (auto t = section_for(root, c, "contact", Effect::contact)) {
    c.restitution = t->number("restitution", 0.5, Range{0.0, 1.0, true, false});
    if (t->has("time_step") && t->has("time_step_fraction"))
      t->fail("time_step", "give either time_step [s] or time_step_fraction [-] of the Rayleigh time, not both");
    c.time_step_fraction = t->number("time_step_fraction", 0.15, Range{0.0, 0.5, true, false});
    if (t->has("time_step")) c.time_step = t->number("time_step", std::nullopt, Range{0.0, 1.0, true, false});
    c.skin = t->number("skin", 0.0, non_negative);  // 0: a tenth of the mean diameter (set below)
    c.max_overlap = t->number("max_overlap", 0.2, Range{0.0, 1.0, true, false});
    c.sort_interval = t->integer("sort_interval", 1000, 0, 1000000000);
    t->finish();
  }
}

// [conduction] and [coupling] (the split of effect expansion).
void read_heat(TomlReader& root, Case& c) {
  if (auto t = section_for(root, c, "conduction", Effect::conduction)) c.conduction = read_conduction(*t, c);
  else if (model::has(c.effects, Effect::conduction)) c.conduction = ConductionSpec{};
  if (auto t = section_for(root, c, "coupling", Effect::expansion)) {
    c.coupling = read_coupling(*t, c);
  } else if (model::has(c.effects, Effect::expansion)) {
    CouplingSpec cp;
    cp.reference_temperature = c.conduction->initial_temperature;
    c.coupling = cp;
  }
}

// The packing, made (or its frame read) once: the checks that need it read it, and the scene is built from
// it. The checks stay with the reader because their errors name the file, line and key of the setting.
std::shared_ptr<const InitialPacking> packing_checked(const toml::table& doc, const Case& c, const Frame* frame) {
  auto packing = std::make_shared<InitialPacking>();
  try {
    *packing = initial_packing(c, frame);
  } catch (const CaseError& e) {
    TomlReader(*doc["particles"].as_table(), "particles").fail("count", e.what());
  }
  check_walls_enclose_grains(doc, c, *packing);
  check_rough_walls(doc, c, *packing);
  check_time_step(doc, c, *packing);
  if (c.coupling) check_macro_step(doc, c, *packing);
  return packing;
}

}  // namespace

Case parse_case(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  toml::table doc;
  try {
    doc = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw CaseError(where(e.source()) + ": not valid TOML: " + std::string(e.description()));
  }
  for (const std::string& o : overrides) apply_override(doc, o);

  Case c;
  c.file = file;
  c.overrides = overrides;
  TomlReader root(doc, "");
  c.name = checked_name(root, "name", root.string("name", std::nullopt));
  c.dimension = static_cast<int>(root.integer("dimension", std::nullopt, 2, 3));
  read_effects(root, c);
  read_body_and_contact(root, c);
  // Materials: the built-in ones, overridden or extended by [materials.NAME].
  for (const auto& [name, m] : mechanics::builtin_materials()) c.materials[name] = m;
  if (auto mats = root.table("materials"))
    for (const std::string& name : mats->keys()) {
      auto t = mats->table(name);
      c.materials[name] = read_material(*t, name);
    }
  std::optional<Frame> frame;
  c.particles = read_particles(root, c, file, frame);
  if (c.skin == 0.0) c.skin = 0.1 * c.particles.radii.mean_diameter;
  c.walls = read_walls(root, c);
  read_heat(root, c);
  c.stages = read_stages(root, c);
  auto packing = packing_checked(doc, c, frame ? &*frame : nullptr);
  if (c.stages.empty()) root.fail_here("no [[stages]]: a case needs at least one stage (type \"settle\" or \"run\")");
  c.output = read_output(root, c);
  root.finish();
  c.packing = std::move(packing);
  return c;
}


std::string read_case_text(const std::string& file) {
  // A folder, a FIFO or a device (/dev/zero) would give a wrong message or never end.
  std::error_code ec;
  if (std::filesystem::exists(file, ec) && !std::filesystem::is_regular_file(file, ec))
    throw CaseError(file + ": not a regular file; give a case file (TOML)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaseError(file + ": cannot open the case file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

Case load_case(const std::string& file, const std::vector<std::string>& overrides) {
  return parse_case(read_case_text(file), file, overrides);
}

}  // namespace tpd::io
