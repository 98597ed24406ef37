// The loop of a heat stage: frozen packing (one integration between events), or the operator split's
// macro-steps when the grains expand. Events (samples, frames, steady-state tests, wall
// temperature steps, the stage end) cut a macro-step short; a wall-temperature step restarts the
// integrator (a discontinuity of the right-hand side).
#include "coupling/operator_split.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coupling/expansion.hpp"
#include "coupling/scene_order.hpp"
#include "coupling/stop_request.hpp"
#include "mechanics/domain_relaxation.hpp"
#include "mechanics/relaxation.hpp"
#include "mechanics/stage_decomposition.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::coupling {
namespace {

double next_multiple(double t, double interval) {
  if (interval <= 0.0) return std::numeric_limits<double>::infinity();
  return (std::floor(t / interval + 1e-9) + 1.0) * interval;
}

bool on_grid(double t, double interval) {
  return interval > 0.0 && std::abs(t - std::round(t / interval) * interval) <= 1e-9 * std::max(1.0, t);
}

// Log-spaced frames of a heat stage started at t0: t0 + first 10^(k / per_decade), k = 0, 1, ...
struct LogFrames {
  double t0 = 0.0, first = 1.0;  // [s]
  int per_decade = 0;            // 0: none
  double index(double t) const { return per_decade * std::log10((t - t0) / first); }  // k at time t
  double at(double k) const { return t0 + first * std::pow(10.0, k / per_decade); }    // [s]
  double next(double t) const {  // [s] the first frame after t
    if (per_decade <= 0) return std::numeric_limits<double>::infinity();
    if (t - t0 < first * (1.0 - 1e-12)) return t0 + first;
    return at(std::floor(index(t) + 1e-9) + 1.0);
  }
  bool on(double t) const {
    if (per_decade <= 0 || t - t0 < first * (1.0 - 1e-9)) return false;
    return std::abs(t - at(std::round(index(t)))) <= 1e-9 * std::max(1.0, t);
  }
};

// The radii of temperatures T. With quasi-static mechanics they are set at once (the relaxation that
// follows finds the new balance). With dynamic mechanics they are only the targets: the grains grow to
// them over the macro-step's substeps (respond), as they do in real time. Set at once, beta dT r of
// growth would press into every contact within one step and the stored elastic energy would throw the
// grains (a 5 K step of a 3 mm glass grain: 7e-8 m, about 8 times a contact's overlap under gravity).
void expand(Scene& scene, const Eigen::VectorXd& T) {
  CouplingState& e = *scene.coupling;
  mechanics::Particles& p = scene.mechanics.particles;
  if (scene.schedule.response == model::MechanicsMode::dynamic) {
    e.growth.from.resize(p.mobile);
    e.growth.to.resize(p.mobile);
    for (std::size_t i = 0; i < p.mobile; ++i) {
      e.growth.from[p.id[i]] = p.radius[i];
      e.growth.to[p.id[i]] = expanded_radius(p, i, T[static_cast<Eigen::Index>(i)], e.beta, e.spec.reference_temperature);
    }
    return;
  }
  apply_expansion(p, T, e.beta, e.spec.reference_temperature);
  scene.mechanics.forces_valid = false;
}

// The mechanics' answer to the new radii over a macro-step of h [s]; returns the substeps. `on_ranks`: the
// heat stage's decomposition over the ranks (Scene::decomposed), kept from macro-step to macro-step; null
// before the stage (its first relaxation is cut from the whole and gathered back).
long respond(Scene& scene, double h, mechanics::StageDecomposition* on_ranks) {
  mechanics::MechanicsSystem& s = scene.mechanics;
  CouplingState& e = *scene.coupling;
  long substeps = 0;
  if (scene.schedule.response == model::MechanicsMode::quasi_static) {
    mechanics::RelaxOptions o;
    o.method = e.spec.relaxation;
    o.max_iterations = static_cast<std::uint64_t>(e.spec.max_iterations);
    o.density_scaling = e.spec.density_scaling && o.method != mechanics::RelaxMethod::damped;  // the reference never scales
    o.force_tolerance = e.spec.force_tolerance;
    o.criterion = e.spec.force_criterion;
    o.max_substeps = static_cast<std::uint64_t>(e.spec.max_substeps);
    o.local_damping = e.spec.local_damping;
    o.contact_step_fraction = e.spec.relaxation_step_fraction;
    o.stop = &stop_requested;
    // On several ranks the relaxation is shared out over them (the stage's decomposition; before the stage
    // a decomposition of its own, gathered back whole), and every rank gets the relaxed grains back.
    const mechanics::RelaxResult r = !scene.decomposed ? mechanics::relax(s, o)
                                     : on_ranks        ? on_ranks->relax(s, o)
                                                       : mechanics::relax_on_ranks(s, o);
    substeps = static_cast<long>(r.substeps);
    ++e.stats.relaxations;
    e.stats.iterations += static_cast<long>(r.iterations);
    e.stats.linear_solves += static_cast<long>(r.linear_solves);
    e.stats.fire_finishes += r.finished_by_fire ? 1 : 0;
    e.stats.unconverged += r.converged || r.stopped ? 0 : 1;
    e.stats.max_unbalanced = std::max(e.stats.max_unbalanced, r.unbalanced);
  } else {
    const double time = s.time;
    // Exactly h of real time: n steps of h / n <= dt (rounding n instead would let the grains' clock drift
    // from the stage's by up to dt / 2 per macro-step, so runs with other macro-steps would compare states
    // at other times).
    const auto n = static_cast<std::uint64_t>(std::max(1.0, std::ceil(h / s.dt * (1.0 - 1e-12))));
    const double dt = s.dt;
    s.dt = h / static_cast<double>(n);
    // The macro-step's expansion ramped over its steps (mechanics/radius_ramp.hpp); on several ranks the
    // steps are shared out over them (the stage's decomposition), and every rank gets the grains' motion back.
    const mechanics::RadiusRamp* growth = e.growth.empty() ? nullptr : &e.growth;
    if (scene.decomposed && on_ranks) on_ranks->advance(s, n, growth);
    else if (growth) mechanics::advance_ramped(s, *growth, n);
    else mechanics::advance(s, n);
    e.growth.from.clear();
    e.growth.to.clear();
    s.dt = dt;
    s.time = time;  // the stage loop owns the clock
    substeps = static_cast<long>(n);
  }
  e.stats.substeps += substeps;
  e.stats.max_substeps = std::max(e.stats.max_substeps, substeps);
  return substeps;
}

// One macro-step [t, t + h]: the schedule's operators in its order.
void macro_step(Scene& scene, double t, double h, Eigen::VectorXd& predicted, std::vector<double>& scratch,
                mechanics::StageDecomposition& on_ranks) {
  thermal::ThermalState& th = *scene.thermal;
  const Eigen::VectorXd* expand_to = &th.temperature;  // the temperatures the radii follow
  double graph_time = t + h;                           // [s] wall temperatures of the updated graph
  for (MacroOp op : scene.schedule.macro_step) {
    switch (op) {
      case MacroOp::thermal_step:
        th.integrator->advance(th.op, t, t + h, th.temperature, th.wall_energy);
        break;
      case MacroOp::thermal_half_step:
        predicted = th.temperature;
        scratch.assign(th.wall_energy.size(), 0.0);
        th.integrator->advance(th.op, t, t + 0.5 * h, predicted, scratch);
        expand_to = &predicted;
        graph_time = t;  // the full step starts again from t
        break;
      case MacroOp::expansion: expand(scene, *expand_to); break;
      case MacroOp::mechanics_response: respond(scene, h, &on_ranks); break;
      case MacroOp::graph_update: th.follow(scene.mechanics, graph_time); break;
      case MacroOp::thermal_step_from_start:
        th.integrator->changed(thermal::Change::state);  // the state goes back to the start of the step
        th.integrator->advance(th.op, t, t + h, th.temperature, th.wall_energy);
        break;
    }
  }
}

// How often a heat stage tests for the steady state; a stage that runs for a set time needs no tests.
double check_interval(const io::StageSpec& stage, const io::Case& c) {
  return stage.check_interval > 0.0 ? stage.check_interval
         : !stage.until_steady        ? 0.0
         : c.output.series_interval > 0.0 ? c.output.series_interval
                                          : stage.duration / 1000.0;
}

// [s] the next time after t where something happens: the stage's end, a sample, a frame (on the grid or
// log-spaced), a check, or a step of a wall's temperature program (step_time: the next of these, infinite
// when none).
double next_event(const thermal::ThermalState& th, const io::Case& c, const LogFrames& log, double t, double end,
                  double check, double& step_time) {
  const double event = std::min({end, next_multiple(t, c.output.series_interval), next_multiple(t, c.output.frame_interval),
                                 log.next(t), next_multiple(t, check)});
  step_time = std::numeric_limits<double>::infinity();
  for (const auto& p : th.program)
    if (p)
      for (const auto& st : p->steps)
        if (st.first > t) step_time = std::min(step_time, st.first);
  return std::min(event, step_time);
}

void count_macro_step(CouplingStats& st, double h) {
  ++st.macro_steps;
  st.min_step = st.macro_steps == 1 ? h : std::min(st.min_step, h);
  st.max_step = std::max(st.max_step, h);
}

// The adaptive controller: the next macro-step from the largest temperature change of this one [K].
// Only a step that ran its full length says how long the next may be.
void adapt_macro_step(const io::CouplingSpec& cp, double change, double h, double& dt_macro) {
  const double factor = change > 0.0 ? std::clamp(0.9 * cp.target_change / change, 0.5, 2.0) : 2.0;
  if (h >= dt_macro * (1.0 - 1e-12) || factor < 1.0) dt_macro = std::clamp(h * factor, cp.min_step, cp.max_step);
}

// The steady-state test: heat in and out balance within the tolerance of the largest flow seen (peak).
bool reached_steady(const thermal::ThermalState& th, std::vector<double>& q, double& peak, double tolerance) {
  th.op.wall_heat(th.temperature.data(), q.data());
  double in = 0.0, out = 0.0;
  for (double v : q) (v > 0.0 ? in : out) += std::abs(v);
  peak = std::max({peak, in, out});
  return is_steady(in, out, peak, tolerance);
}

}  // namespace

bool relax_before_heat_stage(Scene& scene) {
  if (scene.schedule.heat != HeatMode::split || scene.schedule.response != model::MechanicsMode::quasi_static) return false;
  expand(scene, scene.thermal->temperature);
  return respond(scene, 0.0, nullptr) > 0;
}

void run_heat_stage(Scene& scene, const io::Case& c, const io::StageSpec& stage, const StageObserver& observer,
                    StageResult& r, StageCursor& cursor, const std::vector<StageResult>& done) {
  mechanics::MechanicsSystem& s = scene.mechanics;
  thermal::ThermalState& th = *scene.thermal;
  const bool split = scene.schedule.heat == HeatMode::split;
  const io::CouplingSpec cp = split ? scene.coupling->spec : io::CouplingSpec{};
  th.follow(s, s.time);
  th.integrator->changed(thermal::Change::state);
  const double end = r.start_time + stage.duration;
  const double check = check_interval(stage, c);
  const LogFrames log_frames{r.start_time, c.output.first_frame, c.output.frames_per_decade};
  r.ended_by = stage.until_steady ? StageEnd::time_limit : StageEnd::duration;
  // Without expansion the packing is frozen: one integration from event to event, no macro-steps.
  if (!cursor.mid_stage) {
    cursor.peak = 0.0;
    cursor.dt_macro = split ? std::min(cp.macro_step, cp.adaptive ? cp.max_step : cp.macro_step)
                            : std::numeric_limits<double>::infinity();
    cursor.done = 0;  // a heat stage counts its integrator steps here
    cursor.mid_stage = true;
  }
  double& peak = cursor.peak;          // [W] largest wall heat flow seen in this stage
  double& dt_macro = cursor.dt_macro;  // [s]
  // The integrator steps of this stage, counted into the cursor (and the split's statistics) before every
  // checkpoint, so a resumed stage goes on counting from there.
  long counted = th.integrator->stats().steps;
  auto account = [&] {
    const long now = th.integrator->stats().steps;
    cursor.done += static_cast<std::uint64_t>(now - counted);
    if (split) scene.coupling->stats.thermal_steps += now - counted;
    counted = now;
  };
  std::vector<double> q(th.op.walls());
  Eigen::VectorXd before, predicted;
  std::vector<double> scratch;
  // The stage's mechanics on several ranks (dynamic responses or relaxations): one decomposition, whose forces
  // and springs the whole gets only where the outputs, the checks and the stage's end read them.
  mechanics::StageDecomposition on_ranks;
  auto complete = [&] {
    // A heat network built (graph_update, after every response) from the whole's motion at this same
    // geometry is the completed whole's too, so a later follow() need not rebuild it (a rebuild would tell
    // the integrator that the network changed where the serial run's does not).
    const bool followed = th.network_revision == on_ranks.motion_revision();
    if (on_ranks.complete(s) && followed) th.op_revision = s.state_revision;
  };
  while (s.time < end * (1.0 - 1e-15)) {
    const double t = s.time;
    double step_time = 0.0;
    const double event = next_event(th, c, log_frames, t, end, check, step_time);
    const double h = std::min(dt_macro, event - t);
    before = th.temperature;
    macro_step(scene, t, h, predicted, scratch, on_ranks);
    s.time = t + h;
    if (split && stop_requested()) {
      // Stopped, perhaps inside the relaxation: the packing may be out of balance, so no checkpoint of it;
      // a resumed run goes on from the last check.
      r.ended_by = StageEnd::interrupted;
      break;
    }
    if (split) count_macro_step(scene.coupling->stats, h);
    if (s.time == step_time) th.follow(s, s.time);
    if (split && cp.adaptive) adapt_macro_step(cp, (th.temperature - before).cwiseAbs().maxCoeff(), h, dt_macro);
    if (on_grid(s.time, c.output.series_interval) && observer.sample) complete(), observer.sample(scene);
    if ((on_grid(s.time, c.output.frame_interval) || log_frames.on(s.time)) && observer.frame) complete(), observer.frame(scene);
    if (on_grid(s.time, check) || s.time >= end) {
      complete();
      if (observer.progress) observer.progress(scene, stage, r.start_time);
      if (stage.until_steady && s.time - r.start_time >= stage.min_duration &&
          reached_steady(th, q, peak, stage.steady_tolerance)) {
        r.ended_by = StageEnd::steady_state;
        th.steady_time = s.time;
        break;
      }
      if (s.time >= end * (1.0 - 1e-15)) break;
      // A restart point: the integrator starts afresh from the state here in every run, so that a run
      // resumed from this checkpoint goes on exactly as the original did (CVODE's history cannot be saved).
      // The grains are put back in spatial order here too, when due. On ranks the whole is complete here and
      // a new order makes the stage's decomposition cut again at the next macro-step: once at the first
      // sort, then only when the order changed (grains move little in a heat stage); it keeps the heat
      // solve's row blocks slabs of the bed (thermal/cvode_ranks_integrator.cpp).
      sort_if_due(scene);
      th.integrator->changed(thermal::Change::state);
      account();
      const bool stop = stop_requested();  // one check (collective on several ranks)
      if (observer.checkpoint) observer.checkpoint(scene, cursor, done, stop);
      if (stop) {
        r.ended_by = StageEnd::interrupted;
        break;
      }
    }
  }
  complete();
  account();
  r.steps = cursor.done;
}

}  // namespace tpd::coupling
