// [[stages]] (settle, run, heat, and cycle, which unrolls into hot and cold heat stages) and [output].
#include "io/case_reading.hpp"

namespace tpd::io::detail {

std::vector<StageSpec> read_stages(TomlReader& root, const Case& c) {
  std::vector<StageSpec> stages;
  std::vector<TomlReader> stage_tables = root.tables("stages");
  for (TomlReader& s : stage_tables) {
    StageSpec st;
    st.name = s.string("name", std::nullopt);
    const std::string type = s.choice("type", std::nullopt, {"settle", "run", "heat", "cycle"});
    if (type == "cycle") {
      // count x (hot phase, cold phase), each a heat stage with its wall temperatures, held for `hold`
      // seconds or until steady state (at most max_time).
      if (!model::has(c.effects, model::Effect::conduction)) s.fail("type", "a cycle stage needs effect 'conduction'");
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
          stages.push_back(st);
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
      if (!model::has(c.effects, model::Effect::conduction)) s.fail("type", "a heat stage needs effect 'conduction'");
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
    stages.push_back(st);
  }
  return stages;
}

OutputSpec read_output(TomlReader& root, const Case& c) {
  OutputSpec output;
  auto o = root.table("output");
  if (!o) return output;
  output.frame_interval = o->number("frame_interval", 0.0, non_negative);
  output.frames_per_decade = static_cast<int>(o->integer("frames_per_decade", 0, 0, 1000));
  output.first_frame = o->number("first_frame", 1.0, positive);
  if (output.frames_per_decade > 0 && output.frame_interval > 0.0)
    o->fail("frames_per_decade", "give frame_interval or frames_per_decade, not both");
  if (output.frames_per_decade == 0 && o->has("first_frame")) o->fail("first_frame", "belongs to frames_per_decade: set it or remove first_frame");
  output.series_interval = o->number("series_interval", 0.0, non_negative);
  if (auto a = o->table("analysis")) {
    AnalysisSpec spec;
    spec.force_distribution_times = a->numbers("force_distribution_times", spec.force_distribution_times, non_negative);
    spec.bins = static_cast<int>(a->integer("bins", spec.bins, 2, 10000));
    a->finish();
    output.analysis = spec;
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
    output.packing = spec;
  }
  o->finish();
  return output;
}

}  // namespace tpd::io::detail
