// Scene state <-> named arrays of a checkpoint; see checkpoint.hpp. Vectors are stored flat (x, y, z).
#include "coupling/checkpoint.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "io/case_error.hpp"

namespace tpd::coupling {
namespace {

using mechanics::Vec3;

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x, x.y, x.z});
  return out;
}

std::vector<Vec3> vectors(const std::vector<double>& f, std::size_t expected, const std::string& name) {
  if (f.size() != 3 * expected)
    throw io::CaseError("checkpoint: " + name + " holds " + std::to_string(f.size()) + " values, the scene needs " +
                        std::to_string(3 * expected) + " (3 per item)");
  std::vector<Vec3> out(expected);
  for (std::size_t i = 0; i < expected; ++i) out[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
  return out;
}

std::vector<double> sized(const std::vector<double>& v, std::size_t expected, const std::string& name) {
  if (v.size() != expected)
    throw io::CaseError("checkpoint: " + name + " holds " + std::to_string(v.size()) + " values, the scene needs " +
                        std::to_string(expected));
  return v;
}

template <class T>
std::vector<std::int64_t> widened(const std::vector<T>& v) {
  return std::vector<std::int64_t>(v.begin(), v.end());
}

template <class T>
std::vector<T> narrowed(const std::vector<std::int64_t>& v) {
  return std::vector<T>(v.begin(), v.end());
}

constexpr double none = std::numeric_limits<double>::quiet_NaN();  // an empty optional

}  // namespace

void capture_scene(const Scene& scene, io::CheckpointData& out) {
  const mechanics::MechanicsSystem& s = scene.mechanics;
  const mechanics::Particles& p = s.particles;
  auto& r = out.reals;
  auto& n = out.integers;
  r["particles/position"] = flat(p.position);
  r["particles/velocity"] = flat(p.velocity);
  r["particles/angular_velocity"] = flat(p.angular_velocity);
  r["particles/force"] = flat(p.force);
  r["particles/torque"] = flat(p.torque);
  r["particles/radius"] = p.radius;
  r["particles/reference_radius"] = p.reference_radius;
  r["particles/mass"] = p.mass;
  r["particles/inv_mass"] = p.inv_mass;
  r["particles/inv_inertia"] = p.inv_inertia;
  n["particles/material"] = widened(p.material);
  std::vector<Vec3> point, force;
  std::vector<double> wall_values;  // per plane: normal_velocity, speed, load, mass
  std::vector<std::int64_t> motion;
  for (const auto& w : s.walls.planes) {
    point.push_back(w.point);
    force.push_back(w.force);
    wall_values.insert(wall_values.end(), {w.normal_velocity, w.speed, w.load, w.mass});
    motion.push_back(static_cast<std::int64_t>(w.motion));
  }
  for (const auto& w : s.walls.cylinders) force.push_back(w.force);
  r["walls/point"] = flat(point);
  r["walls/force"] = flat(force);
  r["walls/values"] = wall_values;
  n["walls/motion"] = motion;
  r["walls/history"] = flat(s.wall_history);
  n["neighbors/offset"] = widened(s.neighbors.offset);
  n["neighbors/partner"] = widened(s.neighbors.partner);
  r["neighbors/history"] = flat(s.neighbors.history);
  r["neighbors/position_at_build"] = flat(s.neighbors.positions_at_build());
  r["neighbors/radius_at_build"] = s.neighbors.radii_at_build();
  n["neighbors/rebuilds"] = {static_cast<std::int64_t>(s.neighbors.rebuilds())};
  r["clock"] = {s.time, s.dt};
  n["clock"] = {static_cast<std::int64_t>(s.steps), s.forces_valid ? 1 : 0};
  if (scene.thermal) {
    const ThermalState& th = *scene.thermal;
    r["thermal/temperature"] = std::vector<double>(th.temperature.data(), th.temperature.data() + th.temperature.size());
    r["thermal/wall_energy"] = th.wall_energy;
    r["thermal/initial_energy"] = {th.initial_energy};
    r["thermal/steady_time"] = {th.steady_time ? *th.steady_time : none};
    std::vector<double> overrides;
    for (const auto& o : th.override_temperature) overrides.push_back(o ? *o : none);
    r["thermal/override_temperature"] = overrides;
    const thermal::IntegratorStats st = th.total_stats();
    n["thermal/solver_stats"] = {st.steps,      st.rhs_evaluations,  st.linear_setups, st.linear_iterations,
                                 st.error_test_failures, st.nonlinear_failures, st.restarts, st.failed_carry_ons};
  }
  if (scene.expansion) {
    const SplitStats& st = scene.expansion->stats;
    n["split/counts"] = {st.macro_steps, st.substeps,      st.max_substeps,  st.unconverged, st.thermal_steps,
                         st.relaxations, st.iterations, st.linear_solves, st.fire_finishes};
    r["split/values"] = {st.max_unbalanced, st.min_step, st.max_step};
  }
}

namespace {

// Particles, walls, neighbour lists (checked against the particles) and the clock.
void restore_mechanics(mechanics::MechanicsSystem& s, const io::CheckpointData& in) {
  mechanics::Particles& p = s.particles;
  const std::size_t N = p.size();
  p.position = vectors(in.real("particles/position"), N, "particles/position");
  p.velocity = vectors(in.real("particles/velocity"), N, "particles/velocity");
  p.angular_velocity = vectors(in.real("particles/angular_velocity"), N, "particles/angular_velocity");
  p.force = vectors(in.real("particles/force"), N, "particles/force");
  p.torque = vectors(in.real("particles/torque"), N, "particles/torque");
  p.radius = sized(in.real("particles/radius"), N, "particles/radius");
  p.reference_radius = sized(in.real("particles/reference_radius"), N, "particles/reference_radius");
  p.mass = sized(in.real("particles/mass"), N, "particles/mass");
  p.inv_mass = sized(in.real("particles/inv_mass"), N, "particles/inv_mass");
  p.inv_inertia = sized(in.real("particles/inv_inertia"), N, "particles/inv_inertia");
  // Materials never change in a run: the checkpoint's must be the scene's own.
  if (narrowed<std::uint16_t>(in.integer("particles/material")) != p.material)
    throw io::CaseError("checkpoint: particles/material is not the grains' materials of this case (the file is damaged)");
  const std::size_t planes = s.walls.planes.size(), cylinders = s.walls.cylinders.size();
  const auto point = vectors(in.real("walls/point"), planes, "walls/point");
  const auto force = vectors(in.real("walls/force"), planes + cylinders, "walls/force");
  const auto values = sized(in.real("walls/values"), 4 * planes, "walls/values");
  const auto& motion = in.integer("walls/motion");
  for (std::size_t w = 0; w < planes; ++w) {
    auto& wall = s.walls.planes[w];
    wall.point = point[w];
    wall.force = force[w];
    wall.normal_velocity = values[4 * w];
    wall.speed = values[4 * w + 1];
    wall.load = values[4 * w + 2];
    wall.mass = values[4 * w + 3];
    wall.motion = static_cast<mechanics::WallMotion>(motion.at(w));
  }
  for (std::size_t w = 0; w < cylinders; ++w) s.walls.cylinders[w].force = force[planes + w];
  const auto& wall_history = in.real("walls/history");
  s.wall_history = vectors(wall_history, wall_history.size() / 3, "walls/history");
  s.neighbors.offset = narrowed<std::uint32_t>(in.integer("neighbors/offset"));
  s.neighbors.partner = narrowed<std::uint32_t>(in.integer("neighbors/partner"));
  const auto& history = in.real("neighbors/history");
  s.neighbors.history = vectors(history, history.size() / 3, "neighbors/history");
  s.neighbors.restore_reference(vectors(in.real("neighbors/position_at_build"), N, "neighbors/position_at_build"),
                                sized(in.real("neighbors/radius_at_build"), N, "neighbors/radius_at_build"),
                                static_cast<std::size_t>(in.integer("neighbors/rebuilds").at(0)));
  // A list that does not fit the particles would send the force loop out of bounds: refuse it.
  const auto& nb = s.neighbors;
  bool lists_ok = nb.offset.size() == N + 1 && nb.offset.front() == 0 && nb.offset.back() == nb.partner.size() &&
                  (nb.history.empty() || nb.history.size() == nb.partner.size()) && motion.size() == planes;
  for (std::size_t i = 0; lists_ok && i < N; ++i) lists_ok = nb.offset[i] <= nb.offset[i + 1];
  for (std::size_t k = 0; lists_ok && k < nb.partner.size(); ++k) lists_ok = nb.partner[k] < N;
  for (std::int64_t m : motion) lists_ok = lists_ok && m >= 0 && m <= 2;
  if (!lists_ok)
    throw io::CaseError("the checkpoint's neighbour lists, materials or wall motions do not fit its " + std::to_string(N) +
                        " particles (the file is damaged; start the run again)");
  const auto& clock = in.real("clock");
  s.time = clock.at(0);
  s.dt = clock.at(1);
  s.steps = static_cast<std::uint64_t>(in.integer("clock").at(0));
  s.forces_valid = in.integer("clock").at(1) != 0;
  ++s.state_revision;  // a new state: what was derived from the one before (contacts, heat operator) is stale
}

void restore_thermal(ThermalState& th, const io::CheckpointData& in, std::size_t N) {
  const auto T = sized(in.real("thermal/temperature"), N, "thermal/temperature");
  th.temperature = Eigen::Map<const Eigen::VectorXd>(T.data(), static_cast<Eigen::Index>(N));
  th.wall_energy = sized(in.real("thermal/wall_energy"), th.wall_energy.size(), "thermal/wall_energy");
  th.initial_energy = in.real("thermal/initial_energy").at(0);
  const double steady = in.real("thermal/steady_time").at(0);
  th.steady_time = std::isnan(steady) ? std::nullopt : std::optional<double>(steady);
  const auto overrides =
      sized(in.real("thermal/override_temperature"), th.override_temperature.size(), "thermal/override_temperature");
  for (std::size_t w = 0; w < overrides.size(); ++w)
    th.override_temperature[w] = std::isnan(overrides[w]) ? std::nullopt : std::optional<double>(overrides[w]);
  th.integrator->changed(thermal::Change::state);
  if (in.integers.count("thermal/solver_stats")) {  // written since resumed runs count their whole history
    const auto& v = in.integer("thermal/solver_stats");
    if (v.size() != 8) throw io::CaseError("checkpoint: thermal/solver_stats holds " + std::to_string(v.size()) + " values, not 8");
    th.resumed_stats = {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
  }
}

void restore_split(SplitStats& st, const io::CheckpointData& in) {
  const auto& c = in.integer("split/counts");
  const auto& v = in.real("split/values");
  st.macro_steps = c.at(0);
  st.substeps = c.at(1);
  st.max_substeps = c.at(2);
  st.unconverged = c.at(3);
  st.thermal_steps = c.at(4);
  if (c.size() >= 9) {  // written since the relaxation methods came
    st.relaxations = c[5];
    st.iterations = c[6];
    st.linear_solves = c[7];
    st.fire_finishes = c[8];
  }
  st.max_unbalanced = v.at(0);
  st.min_step = v.at(1);
  st.max_step = v.at(2);
}

}  // namespace

void restore_scene(Scene& scene, const io::CheckpointData& in) {
  restore_mechanics(scene.mechanics, in);
  if (scene.thermal) restore_thermal(*scene.thermal, in, scene.mechanics.particles.size());
  if (scene.expansion) restore_split(scene.expansion->stats, in);
}

void capture_progress(const StageCursor& cursor, const std::vector<StageResult>& done, io::CheckpointData& out) {
  out.integers["cursor"] = {static_cast<std::int64_t>(cursor.stage), cursor.mid_stage ? 1 : 0,
                            static_cast<std::int64_t>(cursor.done), cursor.quiet_checks};
  out.reals["cursor"] = {cursor.start_time, cursor.dt_macro, cursor.peak, cursor.last_sample, cursor.last_frame};
  std::vector<double> times;
  std::vector<std::int64_t> steps;
  std::string names;  // per stage: name \t type \t ended_by \n
  for (const StageResult& r : done) {
    times.insert(times.end(), {r.start_time, r.end_time, r.kinetic_energy});
    steps.push_back(static_cast<std::int64_t>(r.steps));
    names += r.name + "\t" + name_of(r.type) + "\t" + name_of(r.ended_by) + "\n";
  }
  out.reals["results"] = times;
  out.integers["results"] = steps;
  out.texts["results"] = names;
}

StageCursor restore_cursor(const io::CheckpointData& in) {
  const auto& n = in.integer("cursor");
  const auto& r = in.real("cursor");
  StageCursor c;
  c.stage = static_cast<std::size_t>(n.at(0));
  c.mid_stage = n.at(1) != 0;
  c.done = static_cast<std::uint64_t>(n.at(2));
  c.quiet_checks = static_cast<int>(n.at(3));
  c.start_time = r.at(0);
  c.dt_macro = r.at(1);
  c.peak = r.at(2);
  c.last_sample = r.at(3);
  c.last_frame = r.at(4);
  return c;
}

std::vector<StageResult> restore_results(const io::CheckpointData& in) {
  const auto& times = in.real("results");
  const auto& steps = in.integer("results");
  std::vector<StageResult> out;
  std::size_t k = 0, at = 0;
  const std::string& text = in.text("results");
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end - at);
    at = end == std::string::npos ? text.size() : end + 1;
    StageResult r;
    const std::size_t t1 = line.find('\t'), t2 = line.find('\t', t1 + 1);
    r.name = line.substr(0, t1);
    const auto type = stage_type_named(line.substr(t1 + 1, t2 - t1 - 1));
    const auto ended = stage_end_named(line.substr(t2 + 1));
    if (t1 == std::string::npos || t2 == std::string::npos || !type || !ended)
      throw io::CaseError("the checkpoint's stage results are damaged (\"" + line + "\"); start the run again");
    r.type = *type;
    r.ended_by = *ended;
    r.start_time = times.at(3 * k);
    r.end_time = times.at(3 * k + 1);
    r.kinetic_energy = times.at(3 * k + 2);
    r.steps = static_cast<std::uint64_t>(steps.at(k));
    out.push_back(r);
    ++k;
  }
  return out;
}

}  // namespace tpd::coupling
