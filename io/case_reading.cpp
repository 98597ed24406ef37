// The small readers the case file's sections share (io/case_reading.hpp).
#include <algorithm>
#include <cctype>

#include <unistd.h>

#include "io/case_reading.hpp"

namespace tpd::io::detail {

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

mechanics::Vec3 unit_normal(TomlReader& t) {
  mechanics::Vec3 n = t.vec3("normal", std::nullopt);
  const double len = mechanics::norm(n);
  if (!(len > 0.0)) t.fail("normal", "must be a non-zero vector");
  return (1.0 / len) * n;
}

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

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

std::string checked_name(TomlReader& t, const std::string& key, const std::string& name) {
  const bool allowed_chars = std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
  });
  if (name.empty() || name.size() > 64 || name[0] == '.' || !allowed_chars)
    t.fail(key, "\"" + name + "\" is not a valid name: use 1 to 64 letters, digits, '_', '-' or '.', not starting with '.'");
  return name;
}

void check_material(const Case& c, TomlReader& t, const std::string& key, const std::string& name) {
  if (c.materials.count(name)) return;
  std::string known;
  for (const auto& [n, m] : c.materials) known += (known.empty() ? "" : ", ") + n;
  t.fail(key, "unknown material \"" + name + "\"; known: " + known);
}

}  // namespace tpd::io::detail
