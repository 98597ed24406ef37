// Case file reader: TOML (toml++) -> Case, strict about keys, types, ranges and effects.
#include "io/case_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <unistd.h>

#include "io/case_checks.hpp"
#include "io/frames_reader.hpp"
#include "io/toml_reader.hpp"

namespace tpd::io {
namespace {

using model::Effect;
using mechanics::Vec3;

const Range positive{0.0, 1e300, true, false};
const Range non_negative{0.0, 1e300, false, false};
const Range fraction_open{0.0, 1.0, true, false};

mechanics::Material read_material(TomlReader& t, const std::string& name) {
  const auto& builtin = mechanics::builtin_materials();
  const auto it = builtin.find(name);
  const std::optional<mechanics::Material> base =
      it == builtin.end() ? std::nullopt : std::optional<mechanics::Material>(it->second);
  auto field = [&](const char* key, double mechanics::Material::*member, Range r) {
    return t.number(key, base ? std::optional<double>((*base).*member) : std::nullopt, r);
  };
  mechanics::Material m;
  m.name = name;
  m.density = field("density", &mechanics::Material::density, positive);
  m.youngs_modulus = field("youngs_modulus", &mechanics::Material::youngs_modulus, positive);
  m.poisson_ratio = field("poisson_ratio", &mechanics::Material::poisson_ratio, Range{-1.0, 0.5, true, true});
  m.conductivity = field("conductivity", &mechanics::Material::conductivity, non_negative);
  m.heat_capacity = field("heat_capacity", &mechanics::Material::heat_capacity, positive);
  m.thermal_expansion = field("thermal_expansion", &mechanics::Material::thermal_expansion, Range{});
  m.friction = field("friction", &mechanics::Material::friction, non_negative);
  t.finish();
  return m;
}

mechanics::WallMotion read_motion(TomlReader& t, const std::string& fallback) {
  const std::string m = t.choice("motion", fallback, {"fixed", "velocity", "load"});
  if (m == "velocity") return mechanics::WallMotion::velocity;
  if (m == "load") return mechanics::WallMotion::load;
  return mechanics::WallMotion::fixed;
}

Vec3 unit_normal(TomlReader& t) {
  Vec3 n = t.vec3("normal", std::nullopt);
  const double len = mechanics::norm(n);
  if (!(len > 0.0)) t.fail("normal", "must be a non-zero vector");
  return (1.0 / len) * n;
}

// How long a heat stage (or a cycle's phase) runs: `duration_key` seconds, or until steady state.
void read_heat_timing(TomlReader& s, StageSpec& st, const std::string& default_until, const char* duration_key) {
  st.type = StageSpec::Type::heat;
  st.until_steady = s.choice("until", default_until, {"duration", "steady"}) == "steady";
  st.duration = st.until_steady ? s.number("max_time", std::nullopt, positive) : s.number(duration_key, std::nullopt, positive);
  if (st.until_steady) {
    st.steady_tolerance = s.number("steady_tolerance", 1e-3, Range{0.0, 1.0, true, true});
    st.min_duration = s.number("min_time", 0.0, non_negative);
    if (st.min_duration > st.duration) s.fail("min_time", "is longer than max_time; the stage could never end by its test");
  }
  st.check_interval = s.number("check_interval", 0.0, non_negative);
}

// A table WALL = K of isothermal walls' temperatures.
std::vector<std::pair<std::string, double>> read_wall_temperatures(TomlReader& t, const ConductionSpec& cs) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& wall : t.keys()) {
    bool isothermal = false;
    for (const WallTemperature& wt : cs.walls) isothermal |= wt.wall == wall;
    if (!isothermal) t.fail(wall, "no isothermal wall is named \"" + wall + "\" (list it under [conduction.walls])");
    out.emplace_back(wall, t.number(wall, std::nullopt, positive));
  }
  return out;
}

// [B] the machine's physical memory (0 when unknown).
double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// A name that becomes part of a path (the case's: runs/NAME) or of a CSV header (a wall's): letters,
// digits, '_', '-' and '.', not starting with '.', at most 64 characters.
std::string checked_name(TomlReader& t, const std::string& key, const std::string& name) {
  const bool allowed_chars = std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
  });
  if (name.empty() || name.size() > 64 || name[0] == '.' || !allowed_chars)
    t.fail(key, "\"" + name + "\" is not a valid name: use 1 to 64 letters, digits, '_', '-' or '.', not starting with '.'");
  return name;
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

  const std::vector<std::string> effect_names = root.strings("effects");
  if (!root.has("effects")) root.fail("effects", "missing; list the effects the scene needs, from: " +
                                                   model::effect_names_allowed());
  for (const std::string& e : effect_names) {
    const auto effect = model::effect_from_name(e);
    if (!effect) root.fail("effects", "unknown effect \"" + e + "\"; allowed: " + model::effect_names_allowed());
    if (model::has(c.effects, *effect)) root.fail("effects", "effect \"" + e + "\" is listed twice");
    model::add(c.effects, *effect);
  }
  if (const std::string problem = model::check_dependencies(c.effects); !problem.empty())
    root.fail("effects", problem);
  const bool contact = model::has(c.effects, Effect::contact);
  const bool friction = model::has(c.effects, Effect::friction);
  const bool gravity = model::has(c.effects, Effect::gravity);
  const bool conduction = model::has(c.effects, Effect::conduction);
  const bool expansion = model::has(c.effects, Effect::expansion);

  // Sections that belong to an effect are errors when the effect is off.
  auto section_for = [&](const std::string& key, bool enabled, const char* effect) {
    if (root.has(key) && !enabled)
      root.fail(key, std::string("this section belongs to effect '") + effect +
                         "', which the scene does not enable (add it to 'effects' or remove the section)");
    return enabled ? root.table(key) : std::nullopt;
  };
  if (auto g = section_for("gravity", gravity, "gravity")) {
    c.gravity = g->vec3("acceleration", Vec3{0.0, 0.0, -9.81});
    if (c.dimension == 2 && c.gravity.z != 0.0) g->fail("acceleration", "must lie in the plane (z = 0) in 2D");
    g->finish();
  } else if (gravity) {
    c.gravity = c.dimension == 2 ? Vec3{0.0, -9.81, 0.0} : Vec3{0.0, 0.0, -9.81};
  }
  if (auto t = section_for("contact", contact, "contact")) {
    c.restitution = t->number("restitution", 0.5, Range{0.0, 1.0, true, false});
    if (t->has("time_step") && t->has("time_step_fraction"))
      t->fail("time_step", "give either time_step [s] or time_step_fraction [-] of the Rayleigh time, not both");
    c.time_step_fraction = t->number("time_step_fraction", 0.15, Range{0.0, 0.5, true, false});
    if (t->has("time_step")) c.time_step = t->number("time_step", std::nullopt, Range{0.0, 1.0, true, false});
    c.skin = t->number("skin", 0.0, non_negative);  // 0: a tenth of the mean diameter (set below)
    c.max_overlap = t->number("max_overlap", 0.2, Range{0.0, 1.0, true, false});
    t->finish();
  }

  // Materials: the built-in ones, overridden or extended by [materials.NAME].
  for (const auto& [name, m] : mechanics::builtin_materials()) c.materials[name] = m;
  if (auto mats = root.table("materials")) {
    for (const std::string& name : mats->keys()) {
      auto t = mats->table(name);
      c.materials[name] = read_material(*t, name);
    }
  }
  std::string material_list;
  for (const auto& [name, m] : c.materials) material_list += (material_list.empty() ? "" : ", ") + name;
  auto check_material = [&](TomlReader& t, const std::string& key, const std::string& name) {
    if (!c.materials.count(name)) t.fail(key, "unknown material \"" + name + "\"; known: " + material_list);
  };

  {
    auto p = root.table("particles");
    if (!p) root.fail_here("missing table [particles]");
    ParticleSpec& ps = c.particles;
    if (p->has("material") == p->has("materials"))
      p->fail_here("give either particles.material (one material) or particles.materials with particles.fractions (a mixture)");
    if (p->has("material")) {
      ps.materials = {p->string("material", std::nullopt)};
      check_material(*p, "material", ps.materials.front());
      ps.fractions = {1.0};
      for (const char* key : {"fractions", "assign"})
        if (p->has(key)) p->fail(key, "only with particles.materials (a mixture)");
    } else {
      ps.materials = p->strings("materials");
      if (ps.materials.empty() || ps.materials.size() > 16) p->fail("materials", "expected 1 to 16 material names");
      std::set<std::string> seen;
      for (const std::string& m : ps.materials) {
        check_material(*p, "materials", m);
        if (!seen.insert(m).second) p->fail("materials", "material \"" + m + "\" is listed twice");
      }
      ps.fractions = p->numbers("fractions", {}, Range{0.0, 1.0, false, true});
      if (ps.fractions.size() != ps.materials.size())
        p->fail("fractions", "expected one number fraction per material (" + std::to_string(ps.materials.size()) + ")");
      double sum = 0.0;
      for (double f : ps.fractions) sum += f;
      if (std::abs(sum - 1.0) > 1e-9) p->fail("fractions", "the number fractions must sum to 1");
      const std::string assign = p->choice("assign", "random", {"random", "by_size"});
      ps.assign = assign == "by_size" ? ParticleSpec::Assign::by_size : ParticleSpec::Assign::random;
    }
    if (p->has("from_frames")) {
      // The packing of an earlier run: every lattice and size key would be ignored, so none is allowed
      // (a mixture's seed excepted: the materials are drawn again, as the earlier run drew them).
      for (const char* key : {"lattice", "diameter", "distribution", "spread"})
        if (p->has(key)) p->fail(key, "not used with particles.from_frames (the packing comes from the file)");
      if (p->has("seed") && ps.materials.size() == 1)
        p->fail("seed", "not used with particles.from_frames and one material (the packing comes from the file)");
      ps.seed = static_cast<std::uint64_t>(p->integer("seed", 1, 0, std::numeric_limits<long>::max()));
      std::string path = p->string("from_frames", std::nullopt);
      if (!path.empty() && path[0] != '/') {
        const auto dir = std::filesystem::path(file).parent_path();
        if (!dir.empty() && !std::filesystem::exists(path)) path = (dir / path).string();
      }
      ps.from_frames = path;
      ps.frame = p->integer("frame", -1, std::numeric_limits<long>::min(), std::numeric_limits<long>::max());
      Frame f;
      try {
        f = read_frame(ps.from_frames, ps.frame);
      } catch (const CaseError& e) {
        p->fail("from_frames", e.what());
      }
      ps.count = f.position.size();
      ps.frame_digest = frame_digest(f);
      if (p->has("count") && static_cast<std::size_t>(p->integer("count", std::nullopt, 1, 100000000)) != ps.count)
        p->fail("count", "the frame holds " + std::to_string(ps.count) + " particles");
      p->integer("count", 0, 0, 0);
      double mean = 0.0;
      for (double r : f.radius) mean += 2.0 * r / static_cast<double>(f.radius.size());
      ps.radii.mean_diameter = mean;
      p->finish();
    } else {
      p->string("from_frames", "");
      p->integer("frame", 0, 0, 0);
      ps.count = static_cast<std::size_t>(p->integer("count", std::nullopt, 1, 100000000));
      // A run holds about 0.5 KiB per grain (docs/performance.md); refuse before allocating what the
      // machine does not have.
      const double need = 600.0 * static_cast<double>(ps.count), have = physical_memory_bytes();
      if (have > 0.0 && need > 0.8 * have)
        p->fail("count", std::to_string(ps.count) + " grains need about " + std::to_string(std::llround(need / 1e9)) +
                             " GB; this machine has " + std::to_string(std::llround(have / 1e9)) +
                             " GB (at most about " + std::to_string(std::llround(0.8 * have / 600.0)) + " grains)");
      ps.seed = static_cast<std::uint64_t>(p->integer("seed", 1, 0, std::numeric_limits<long>::max()));
      ps.radii.mean_diameter = p->number("diameter", std::nullopt, positive);
      const std::string dist = p->choice("distribution", "monodisperse", {"monodisperse", "uniform", "normal"});
      ps.radii.distribution = dist == "uniform" ? mechanics::RadiusDistribution::uniform
                              : dist == "normal" ? mechanics::RadiusDistribution::normal
                                                 : mechanics::RadiusDistribution::monodisperse;
      ps.radii.spread = p->number("spread", 0.0, Range{0.0, dist == "normal" ? 0.45 : 0.9});
      if (dist != "monodisperse" && !p->has("spread")) p->fail("spread", "missing; a " + dist + " distribution needs it");
      auto l = p->table("lattice");
      if (!l) p->fail_here("missing table [particles.lattice] (or give particles.from_frames)");
      ps.lattice.dimension = c.dimension;
      const std::string kind = l->choice("type", c.dimension == 2 ? "hexagonal" : "hcp",
                                         c.dimension == 2 ? std::vector<std::string>{"hexagonal"}
                                                          : std::vector<std::string>{"cubic", "hcp"});
      ps.lattice.kind = kind == "cubic" ? mechanics::LatticeKind::cubic
                        : kind == "hcp" ? mechanics::LatticeKind::hcp
                                        : mechanics::LatticeKind::hexagonal;
      const double d_max = ps.radii.mean_diameter *
                           (1.0 + (dist == "normal" ? 2.0 : 1.0) * (dist == "monodisperse" ? 0.0 : ps.radii.spread));
      ps.lattice.spacing = l->number("spacing", std::nullopt, positive);
      ps.lattice.perturbation = l->number("perturbation", 0.0, non_negative);
      if (ps.lattice.spacing < d_max + 2.0 * ps.lattice.perturbation) {
        std::ostringstream s;
        s.precision(6);
        s << "grains would overlap at the start: spacing must be >= the largest diameter (" << d_max
          << " m) plus twice the perturbation";
        l->fail("spacing", s.str());
      }
      ps.lattice.region_min = l->vec3("region_min", std::nullopt);
      ps.lattice.region_max = l->vec3("region_max", std::nullopt);
      if (c.dimension == 2) ps.lattice.region_min.z = ps.lattice.region_max.z = 0.0;
      // The lattice is walked row by row: a region of more than max_lattice_span spacings along an axis
      // is a typo, not a bed (and would take forever).
      constexpr double max_lattice_span = 1e6;
      const Vec3 span = ps.lattice.region_max - ps.lattice.region_min;
      for (double extent : {span.x, span.y, span.z})
        if (extent / ps.lattice.spacing > max_lattice_span)
          l->fail("region_max", "the region spans more than 1e6 lattice spacings along an axis");
      l->finish();
      p->finish();
    }
  }
  if (c.skin == 0.0) c.skin = 0.1 * c.particles.radii.mean_diameter;

  std::set<std::string> wall_names;
  if (root.has("walls") && !contact)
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
      check_material(w, "material", *ws.material);
    } else {
      w.string("material", "");
    }
    if (w.has("friction")) {
      if (!friction) w.fail("friction", "wall friction belongs to effect 'friction', which the scene does not enable");
      ws.friction = w.number("friction", std::nullopt, non_negative);
    }
    w.finish();
    c.walls.push_back(ws);
  }

  if (auto t = section_for("conduction", conduction, "conduction")) {
    ConductionSpec cs;
    cs.initial_temperature = t->number("initial_temperature", 293.15, positive);
    using I = thermal::IntegratorKind;
    using L = thermal::LinearSolverKind;
    cs.integrator = t->option<I>("integrator", I::cvode,
                                 {{"cvode", I::cvode}, {"dopri5", I::dopri5}, {"rosenbrock4", I::rosenbrock4}, {"euler", I::explicit_euler}});
    cs.linear_solver = t->option<L>("linear_solver", L::automatic,
                                    {{"auto", L::automatic}, {"ldlt", L::ldlt}, {"cholmod", L::cholmod}, {"pcg", L::pcg},
                                     {"klu", L::klu}, {"spgmr", L::spgmr}});
    if (cs.integrator != I::cvode && t->has("linear_solver"))
      t->fail("linear_solver", "only the cvode integrator takes a linear solver");
    cs.rtol = t->number("rtol", 1e-6, Range{1e-14, 1.0, false, true});
    cs.atol = t->number("atol", 1e-6, positive);
    cs.euler_fraction = t->number("euler_fraction", 0.5, Range{0.0, 1.0, true, false});
    if (auto walls = t->table("walls")) {
      for (const std::string& name : walls->keys()) {
        auto w = walls->table(name);
        bool known = false;
        for (const WallSpec& ws : c.walls) known |= ws.name == name;
        if (!known) walls->fail(name, "no wall is named \"" + name + "\"");
        WallTemperature wt;
        wt.wall = name;
        wt.temperature = w->number("temperature", std::nullopt, positive);
        if (w->has("conductivity")) wt.conductivity = w->number("conductivity", std::nullopt, positive);
        else w->number("conductivity", 1.0);
        if (const toml::node* steps = w->raw("steps")) {
          const toml::array* a = steps->as_array();
          double last = -1e300;
          if (!a) w->fail("steps", "expected an array of [time, temperature] pairs, e.g. [[0.0, 400.0]]");
          for (const toml::node& e : *a) {
            const toml::array* pair = e.as_array();
            if (!pair || pair->size() != 2 || !pair->get(0)->is_number() || !pair->get(1)->is_number())
              w->fail("steps", "expected an array of [time, temperature] pairs, e.g. [[0.0, 400.0]]");
            const double time = pair->get(0)->value<double>().value();
            const double temp = pair->get(1)->value<double>().value();
            if (time <= last) w->fail("steps", "step times must increase");
            if (!(temp > 0.0)) w->fail("steps", "temperatures must be > 0 K");
            last = time;
            wt.steps.emplace_back(time, temp);
          }
        }
        w->finish();
        cs.walls.push_back(wt);
      }
    }
    t->finish();
    c.conduction = cs;
  } else if (conduction) {
    c.conduction = ConductionSpec{};
  }

  if (auto t = section_for("coupling", expansion, "expansion")) {
    CouplingSpec cp;
    cp.reference_temperature = t->number("reference_temperature", c.conduction->initial_temperature, positive);
    cp.splitting = t->option<model::Splitting>("splitting", model::Splitting::lie,
                                                {{"lie", model::Splitting::lie}, {"strang", model::Splitting::strang}});
    cp.mechanics = t->option<model::MechanicsMode>(
        "mechanics", model::MechanicsMode::quasi_static,
        {{"quasi_static", model::MechanicsMode::quasi_static}, {"dynamic", model::MechanicsMode::dynamic}});
    cp.macro_step = t->number("macro_step", 1.0, positive);
    cp.adaptive = t->boolean("adaptive", false);
    cp.min_step = t->number("min_step", 1e-3, positive);
    cp.max_step = t->number("max_step", 1e3, positive);
    if (cp.max_step < cp.min_step) t->fail("max_step", "must be >= min_step");
    cp.target_change = t->number("target_change", 0.5, positive);
    using mechanics::RelaxMethod;
    cp.relaxation = t->option<RelaxMethod>(
        "relaxation", RelaxMethod::fire,
        {{"fire", RelaxMethod::fire}, {"newton", RelaxMethod::newton}, {"damped", RelaxMethod::damped}});
    cp.force_tolerance = t->number("force_tolerance", 1e-4, positive);
    using mechanics::ForceCriterion;
    cp.force_criterion = t->option<ForceCriterion>(
        "force_criterion", ForceCriterion::every_grain,
        {{"every_grain", ForceCriterion::every_grain}, {"mean", ForceCriterion::mean}});
    cp.max_substeps = t->integer("max_substeps", 200000, 1, 1000000000);
    // Keys of one relaxation method only are errors with another: a setting that does nothing is a mistake.
    auto only_with = [&](const char* key, std::initializer_list<RelaxMethod> methods) {
      if (!t->has(key)) return;
      std::string allowed;
      for (RelaxMethod m : methods) {
        if (cp.relaxation == m) return;
        allowed += (allowed.empty() ? "relaxation = \"" : "\" or \"") + mechanics::name_of(m);
      }
      t->fail(key, "applies to " + allowed + "\" only (this case has relaxation = \"" + mechanics::name_of(cp.relaxation) + "\")");
    };
    only_with("max_iterations", {RelaxMethod::newton});
    only_with("density_scaling", {RelaxMethod::fire, RelaxMethod::newton});
    only_with("local_damping", {RelaxMethod::damped});
    only_with("relaxation_step_fraction", {RelaxMethod::damped, RelaxMethod::fire});
    cp.max_iterations = t->integer("max_iterations", 4, 0, 1000);
    cp.density_scaling = t->boolean("density_scaling", true);
    if (cp.relaxation == RelaxMethod::fire && cp.density_scaling && t->has("relaxation_step_fraction"))
      t->fail("relaxation_step_fraction", "sets FIRE's first step without density scaling only (set density_scaling = false)");
    cp.local_damping = t->number("local_damping", 0.7, Range{0.0, 1.0, false, true});
    cp.relaxation_step_fraction = t->number("relaxation_step_fraction", 0.0, Range{0.0, 1.0, false, false});
    cp.reinit_after_rebuild = t->choice("cvode_after_rebuild", "carry_on", {"reinit", "carry_on"}) == "reinit";
    t->finish();
    c.coupling = cp;
  } else if (expansion) {
    CouplingSpec cp;
    cp.reference_temperature = c.conduction->initial_temperature;
    c.coupling = cp;
  }

  std::vector<TomlReader> stage_tables = root.tables("stages");
  for (TomlReader& s : stage_tables) {
    StageSpec st;
    st.name = s.string("name", std::nullopt);
    const std::string type = s.choice("type", std::nullopt, {"settle", "run", "heat", "cycle"});
    if (type == "cycle") {
      // count x (hot phase, cold phase), each a heat stage with its wall temperatures, held for `hold`
      // seconds or until steady state (at most max_time).
      if (!conduction) s.fail("type", "a cycle stage needs effect 'conduction'");
      const long count = s.integer("count", std::nullopt, 1, 100000);
      StageSpec phase;
      read_heat_timing(s, phase, "steady", "hold");
      std::vector<std::pair<std::string, double>> temps[2];
      const char* names[2] = {"hot", "cold"};
      for (int k = 0; k < 2; ++k) {
        auto t = s.table(names[k]);
        if (!t) s.fail(names[k], "missing; a table of wall temperatures [K], e.g. hot = { bottom = 400.0 }");
        temps[k] = read_wall_temperatures(*t, *c.conduction);
      }
      const std::string base_name = s.string("name", std::nullopt);
      s.finish();
      for (long n = 1; n <= count; ++n)
        for (int k = 0; k < 2; ++k) {
          StageSpec st = phase;
          st.name = base_name + "." + std::to_string(n) + "." + names[k];
          st.wall_temperatures = temps[k];
          st.cycle = static_cast<int>(n);
          st.ends_cycle = k == 1;
          c.stages.push_back(st);
        }
      continue;
    }
    st.type = type == "settle" ? StageSpec::Type::settle : type == "run" ? StageSpec::Type::run : StageSpec::Type::heat;
    if (st.type == StageSpec::Type::settle) {
      st.duration = s.number("max_time", std::nullopt, positive);
      st.ke_tolerance = s.number("ke_tolerance", std::nullopt, positive);
      st.min_duration = s.number("min_time", 0.0, non_negative);
      if (st.min_duration > st.duration) s.fail("min_time", "is longer than max_time; the stage could never end by its test");
    } else if (st.type == StageSpec::Type::run) {
      st.duration = s.number("duration", std::nullopt, positive);
    } else {
      if (!conduction) s.fail("type", "a heat stage needs effect 'conduction'");
      read_heat_timing(s, st, "duration", "duration");
      if (auto temps = s.table("temperatures")) st.wall_temperatures = read_wall_temperatures(*temps, *c.conduction);
    }
    if (st.type != StageSpec::Type::heat) st.local_damping = s.number("local_damping", 0.0, Range{0.0, 1.0, false, true});
    for (TomlReader& w : s.tables("walls")) {
      WallChange ch;
      ch.wall = w.string("wall", std::nullopt);
      bool is_plane = false;
      for (const WallSpec& ws : c.walls) is_plane |= ws.name == ch.wall && ws.type == WallSpec::Type::plane;
      if (!is_plane) w.fail("wall", "no plane wall is named \"" + ch.wall + "\"");
      ch.motion = read_motion(w, "fixed");
      if (ch.motion == mechanics::WallMotion::velocity) ch.speed = w.number("speed", std::nullopt);
      if (ch.motion == mechanics::WallMotion::load) {
        ch.load = w.number("load", std::nullopt);
        if (w.has("mass")) ch.mass = w.number("mass", std::nullopt, positive);
        else w.number("mass", 1.0);
      }
      ch.touch = w.boolean("touch", false);
      w.finish();
      st.wall_changes.push_back(ch);
    }
    s.finish();
    c.stages.push_back(st);
  }
  InitialPacking packing;
  try {
    packing = initial_packing(c);
  } catch (const CaseError& e) {
    TomlReader(*doc["particles"].as_table(), "particles").fail("count", e.what());
  }
  check_walls_enclose_grains(doc, c, packing);
  check_time_step(doc, c, packing);
  if (c.coupling) check_macro_step(doc, c, packing);
  if (c.stages.empty()) root.fail_here("no [[stages]]: a case needs at least one stage (type \"settle\" or \"run\")");

  if (auto o = root.table("output")) {
    c.output.frame_interval = o->number("frame_interval", 0.0, non_negative);
    c.output.series_interval = o->number("series_interval", 0.0, non_negative);
    if (auto a = o->table("analysis")) {
      AnalysisSpec spec;
      spec.force_distribution_times = a->numbers("force_distribution_times", spec.force_distribution_times, non_negative);
      spec.bins = static_cast<int>(a->integer("bins", spec.bins, 2, 10000));
      a->finish();
      c.output.analysis = spec;
    }
    if (auto pk = o->table("packing")) {
      PackingSpec spec;
      spec.gap = pk->number("gap", spec.gap, non_negative);
      bool cylinder = false, bottom = false;
      for (const WallSpec& w : c.walls) {
        cylinder |= w.type == WallSpec::Type::cylinder;
        bottom |= w.type == WallSpec::Type::plane && w.normal.z > 0.999;
      }
      if (c.dimension != 3 || !cylinder || !bottom)
        pk->fail_here("[output.packing] measures a 3D bed in a vertical cylinder on a bottom plane (normal +z); this case has " +
                      std::string(c.dimension != 3 ? "dimension 2" : !cylinder ? "no cylinder wall" : "no bottom plane"));
      pk->finish();
      c.output.packing = spec;
    }
    o->finish();
  }
  root.finish();
  return c;
}

double WallTemperature::at(double t) const {
  double value = temperature;
  for (const auto& [time, temp] : steps)
    if (t >= time) value = temp;
  return value;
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
