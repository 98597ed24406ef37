// summary.json, field by field; see run_summary.hpp.
#include "app/run_summary.hpp"

#include <fstream>

#include "io/write_error.hpp"
#include "mechanics/contact_graph.hpp"
#include "mechanics/observables.hpp"

namespace tpd::app {
namespace {
nlohmann::json vec_json(const mechanics::Vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }
}  // namespace

void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& j) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(2) << '\n';
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw io::WriteError("cannot write " + path.string() + " (is the disk full?)");
    }
  }
  std::filesystem::rename(tmp, path);
}

namespace {

// The schedule the run executed (coupling/schedule.hpp), by name.
nlohmann::json schedule_json(const coupling::Schedule& schedule) {
  // The schedule the run executed (coupling/schedule.hpp), by name.
  std::vector<std::string> mechanics_step, heat_stage;
  for (coupling::MechanicsOp op : schedule.mechanics_step) mechanics_step.push_back(coupling::name_of(op, schedule.force_model));
  for (coupling::MacroOp op : schedule.macro_step) heat_stage.push_back(coupling::name_of(op, schedule.response));
  return {{"mechanics_step", mechanics_step}, {"heat", coupling::name_of(schedule.heat)}, {"heat_stage", heat_stage}};
}

nlohmann::json walls_json(const mechanics::MechanicsSystem& s) {
  nlohmann::json walls = nlohmann::json::object();
  for (const auto& w : s.walls.planes)
    walls[w.name] = {{"force", vec_json(w.force)}, {"normal_force", -dot(w.force, w.normal)}, {"point", vec_json(w.point)}};
  for (const auto& w : s.walls.cylinders) walls[w.name] = {{"force", vec_json(w.force)}};
  return walls;
}

nlohmann::json stages_json(const std::vector<coupling::StageResult>& results) {
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& r : results)
    stages.push_back({{"name", r.name}, {"type", coupling::name_of(r.type)}, {"ended_by", coupling::name_of(r.ended_by)}, {"start_time", r.start_time},
                      {"end_time", r.end_time}, {"steps", r.steps}, {"kinetic_energy", r.kinetic_energy}});
  return stages;
}

// The operator split's settings and what it did (effect expansion).
nlohmann::json coupling_json(const coupling::CouplingState& cs) {
  const coupling::CouplingStats& st = cs.stats;
  const io::CouplingSpec& cp = cs.spec;
  return {{"splitting", model::name_of(cp.splitting)},
                   {"mechanics", model::name_of(cp.mechanics)},
                   {"adaptive", cp.adaptive},
                   {"cvode_after_rebuild", cp.reinit_after_rebuild ? "reinit" : "carry_on"},
                   {"force_criterion", mechanics::name_of(cp.force_criterion)},
                   {"relaxation", {{"method", mechanics::name_of(cp.relaxation)},
                                   {"density_scaling", cp.relaxation != mechanics::RelaxMethod::damped && cp.density_scaling},
                                   {"relaxations", st.relaxations},
                                   {"substeps", st.substeps},
                                   {"newton_steps", st.iterations},
                                   {"linear_solves", st.linear_solves},
                                   {"finished_by_fire", st.fire_finishes},
                                   {"max_unbalanced", st.max_unbalanced},
                                   {"unconverged", st.unconverged}}},
                   {"macro_steps", st.macro_steps},
                   {"mechanics_substeps", st.substeps},
                   {"mean_substeps_per_macro_step", st.macro_steps ? double(st.substeps) / st.macro_steps : 0.0},
                   {"max_substeps_per_macro_step", st.max_substeps},
                   {"unconverged_relaxations", st.unconverged},
                   {"max_unbalanced_force_ratio", st.max_unbalanced},
                   {"macro_step_min", st.min_step},
                   {"macro_step_max", st.max_step},
                   {"thermal_steps", st.thermal_steps}};
}

// The heat side at the end (effect conduction): temperatures, walls, the energy balance, the solver.
nlohmann::json thermal_json(thermal::ThermalState& th, const mechanics::MechanicsSystem& s) {
  th.follow(s, s.time);
  const thermal::ThermalSample t = thermal::sample_thermal(th);
  const thermal::IntegratorStats st = th.total_stats();
  nlohmann::json heat = nlohmann::json::object();
  const auto names = s.walls.names();
  for (std::size_t w = 0; w < names.size(); ++w)
    if (th.program[w])
      heat[names[w]] = {{"temperature", th.wall_temperatures(s.time)[w]}, {"heat_rate", t.wall_heat[w]},
                        {"heat", th.wall_energy[w]}};
  return {{"integrator", th.integrator->describe()},
                  {"temperature", {{"mean", t.mean}, {"min", t.min}, {"max", t.max}}},
                  {"walls", heat},
                  {"energy_balance_residual", t.energy_residual},
                  {"steady_state_time", th.steady_time ? nlohmann::json(*th.steady_time) : nlohmann::json(nullptr)},
                  {"solver", {{"steps", st.steps}, {"rhs_evaluations", st.rhs_evaluations},
                              {"linear_setups", st.linear_setups}, {"linear_iterations", st.linear_iterations},
                              {"error_test_failures", st.error_test_failures},
                              {"nonlinear_failures", st.nonlinear_failures}, {"restarts", st.restarts},
                              {"failed_carry_ons", st.failed_carry_ons}}},
                  // The heat operator's updates since the process started (thermal/heat_operator.hpp).
                  {"operator", {{"pattern_rebuilds", th.op.pattern_rebuilds()}, {"value_updates", th.op.value_updates()}}}};
}

}  // namespace

nlohmann::json run_summary(const io::Case& c, coupling::Scene& scene, const std::vector<coupling::StageResult>& results,
                           double wall_seconds, bool interrupted, bool resumed) {
  mechanics::MechanicsSystem& s = scene.mechanics;
  const mechanics::ContactGraph& contacts = mechanics::current_contacts(s);
  nlohmann::json j;
  j["case"] = c.name;
  j["case_file"] = c.file;
  j["overrides"] = c.overrides;
  j["dimension"] = c.dimension;
  std::vector<std::string> effects;
  for (std::size_t k = 0; k < static_cast<std::size_t>(model::Effect::count_); ++k)
    if (c.effects.test(k)) effects.emplace_back(model::effect_name(static_cast<model::Effect>(k)));
  j["effects"] = effects;
  j["counts"] = {{"particles", s.particles.size()}, {"glued", s.particles.glued()}, {"walls", s.walls.count()}, {"stages", c.stages.size()}};
  j["time_step"] = s.dt;
  j["threads"] = s.threads;
  j["simulated_time"] = s.time;
  j["wall_time"] = wall_seconds;
  j["steps"] = s.steps;
  j["particle_steps_per_second"] = wall_seconds > 0 ? static_cast<double>(s.steps) * s.particles.size() / wall_seconds : 0.0;
  j["neighbor_rebuilds"] = s.neighbors.rebuilds();
  j["spatial_sort"] = {{"interval", s.sort_interval}, {"sorts", s.sorts}};  // contact.sort_interval [steps]; sorts that moved grains
  j["final_kinetic_energy"] = mechanics::kinetic_energy(s);
  j["contacts"] = {{"particle_pairs", contacts.pairs}, {"wall_contacts", contacts.wall_contacts()}};
  j["mean_coordination"] = contacts.mean_coordination();
  j["status"] = interrupted ? "interrupted" : "done";
  j["interrupted"] = interrupted;
  j["resumed"] = resumed;
  j["walls"] = walls_json(s);
  j["stages"] = stages_json(results);
  j["schedule"] = schedule_json(scene.schedule);
  if (scene.coupling) j["coupling"] = coupling_json(*scene.coupling);
  if (scene.thermal) j["thermal"] = thermal_json(*scene.thermal, s);
  return j;
}

nlohmann::json diverged_summary(const io::Case& c, const std::string& error, double wall_seconds, bool resumed,
                                std::optional<double> last_good_checkpoint_time) {
  nlohmann::json j;
  j["case"] = c.name;
  j["case_file"] = c.file;
  j["overrides"] = c.overrides;
  j["status"] = "diverged";
  j["error"] = error;
  j["interrupted"] = false;
  j["resumed"] = resumed;
  j["wall_time"] = wall_seconds;
  j["last_good_checkpoint_time"] = last_good_checkpoint_time ? nlohmann::json(*last_good_checkpoint_time) : nlohmann::json(nullptr);
  return j;
}

}  // namespace tpd::app
