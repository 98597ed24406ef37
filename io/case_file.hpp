// A case: everything one run needs, read from a TOML file (plus --set overrides) and fully checked
// before anything is written. cases/README.md documents every key.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mechanics/equilibrium.hpp"
#include "mechanics/relaxation.hpp"
#include "model/coupling_choices.hpp"
#include "model/effects.hpp"
#include "thermal/temperature_program.hpp"
#include "thermal/thermal_integrator.hpp"
#include "mechanics/material.hpp"
#include "mechanics/packing.hpp"
#include "mechanics/random_insertion.hpp"
#include "mechanics/rough_wall.hpp"
#include "mechanics/walls.hpp"

namespace tpd::io {

struct WallSpec {
  enum class Type { plane, cylinder } type = Type::plane;
  std::string name;
  mechanics::Vec3 point, normal;  // [m], [-] plane
  double axis_x = 0.0, axis_y = 0.0, radius = 0.0;  // [m] cylinder (axis along z)
  mechanics::WallMotion motion = mechanics::WallMotion::fixed;
  double speed = 0.0;  // [m/s]
  double load = 0.0;   // [N]
  double mass = 1.0;   // [kg]
  std::optional<std::string> material;  // none: rigid
  std::optional<double> friction;       // [-] none: the particle material's
  // A rough wall (mechanics/rough_wall.hpp): one random layer of grains of the case's size distribution and
  // of the wall's material glued to it, made with a poured packing ([particles.insert]) or read with
  // particles.from_frames. Fixed walls of 3D cases only.
  bool rough = false;
  double rough_top = 0.0;  // [m] cylinder: the layer's centres reach from particles.insert.region_min z to this z
};

// A change a stage makes to a wall when it starts.
struct WallChange {
  std::string wall;
  mechanics::WallMotion motion = mechanics::WallMotion::fixed;
  double speed = 0.0, load = 0.0;  // [m/s], [N]
  std::optional<double> mass;      // [kg]
  bool touch = false;  // move the wall along its normal until it just touches the nearest grain
};

struct StageSpec {
  // settle, run: mechanics only. heat: the network heat equation on the frozen packing.
  enum class Type { settle, run, heat } type = Type::settle;
  std::string name;
  double duration = 0.0;      // [s] run: the time to advance; settle: the time limit
  double ke_tolerance = 0.0;  // [J] settle: stop when the kinetic energy falls below this
  double min_duration = 0.0;  // [s] settle: never stop before this
  double local_damping = 0.0; // [-] Cundall alpha
  bool until_steady = false;     // heat: stop when |Q_in - Q_out| <= steady_tolerance Q_in (after min_time)
  double steady_tolerance = 1e-3;  // [-]
  double check_interval = 0.0;   // [s] heat: how often the steady state is tested (0: every series sample)
  std::vector<std::pair<std::string, double>> wall_temperatures;  // heat: walls set to [K] when the stage starts
  std::vector<WallChange> wall_changes;
  int cycle = 0;            // a cycle's phase: the cycle's number from 1; 0 outside cycles
  bool ends_cycle = false;  // the cold phase, which completes its cycle
};

struct ParticleSpec {
  // The grains' materials: one, or a mixture whose number fractions sum to 1. A grain's material index in
  // the run is its position in this list.
  std::vector<std::string> materials;
  std::vector<double> fractions;  // [-] one per material
  // Which grain gets which material: a seeded random draw of exactly round(fraction N) grains each, or by
  // size (the first material takes the largest grains, the last the smallest: fines).
  enum class Assign { random, by_size } assign = Assign::random;
  std::string from_frames;  // frames.h5 of an earlier run to take positions and radii from ("" : lattice)
  long frame = -1;          // which frame of it (negative: from the end)
  std::string frame_digest; // io::frame_digest of that frame as read (a resumed run compares it)
  std::size_t count = 0;
  // Where a generated packing's grains start: the sites of [particles.lattice], or random sequential
  // insertion in the region of [particles.insert] (a loose random packing to settle).
  enum class Arrangement { lattice, insertion } arrangement = Arrangement::lattice;
  mechanics::LatticeSpec lattice;
  mechanics::InsertionSpec insertion;
  mechanics::RadiusSpec radii;
  std::uint64_t seed = 1;
};

// [[conduction.walls]]: the named wall's temperature program (thermal/temperature_program.hpp: temperature
// [K], then steps ([s], [K])) and the conductivity of its contacts.
struct WallTemperature : thermal::TemperatureProgram {
  std::string wall;
  std::optional<double> conductivity;                // [W/(m K)]; default: the wall material's, else none
};

struct ConductionSpec {
  double initial_temperature = 293.15;  // [K]
  thermal::IntegratorKind integrator = thermal::IntegratorKind::cvode;  // cvode | dopri5 | rosenbrock4 | euler
  thermal::LinearSolverKind linear_solver = thermal::LinearSolverKind::automatic;  // auto | ldlt | cholmod | pcg | hypre | klu | spgmr
  double rtol = 1e-6;                   // [-]
  double atol = 1e-6;                   // [K]
  double euler_fraction = 0.5;          // [-]
  std::vector<WallTemperature> walls;   // isothermal walls; the others are insulated
  // Not a key of the case file: set by `tpd run` under mpirun with several ranks, which share the cvode
  // heat solve between them (app/run_ranks.hpp).
  bool on_ranks = false;
};

// The operator split of a heat stage when the grains expand (effect expansion), physics.md section 5.
struct CouplingSpec {
  double reference_temperature = 293.15;  // [K] where r = r0
  model::Splitting splitting = model::Splitting::lie;  // lie | strang (its symmetric midpoint form, coupling/operator_split.hpp)
  model::MechanicsMode mechanics = model::MechanicsMode::quasi_static;  // quasi_static | dynamic
  double macro_step = 1.0;                // [s] fixed Dt, or the first one when adaptive
  bool adaptive = false;
  double min_step = 1e-3, max_step = 1e3; // [s] adaptive bounds
  double target_change = 0.5;             // [K] adaptive: wanted max_i |dT_i| per macro-step
  // quasi-static: how the packing is brought to equilibrium (mechanics/relaxation.hpp): "fire" (FIRE 2.0 with
  // density scaling), "newton" (global steps on the tangent stiffness, then FIRE) or "damped" (Cundall-damped
  // Verlet, the reference). docs/accuracy.md measures the three: fire is the fastest at the same error.
  mechanics::RelaxMethod relaxation = mechanics::RelaxMethod::fire;
  double force_tolerance = 1e-4;          // [-] quasi-static: unbalanced-force ratio
  // quasi-static: which ratio (mechanics/relaxation.hpp): "every_grain" (each grain against its own weight
  // and contact forces, so that no rattler is left floating) or "mean" (Yade's, over the bed). Measured on
  // the paper's 2D bed (docs/accuracy.md): the mean leaves grains floating off the hot wall, 73 K max and
  // 8 K RMS error in T, 31 % in the time to steady state, at 1/35 of the cost.
  mechanics::ForceCriterion force_criterion = mechanics::ForceCriterion::every_grain;
  long max_substeps = 200000;             // quasi-static: cap on DEM steps per macro-step (fire, damped, newton's FIRE finish)
  long max_iterations = 4;                // quasi-static newton: cap on global steps before FIRE finishes
  // quasi-static fire (and newton's FIRE): density scaling, each grain's inertia raised to its own contacts'
  // stiffness (mechanics/density_scaling.hpp); the damped reference never scales.
  bool density_scaling = true;
  double local_damping = 0.7;             // [-] quasi-static relaxation
  // > 0: relaxation substeps of this fraction of the contacts' own stability limit (at most 20 mechanics
  // steps; mechanics/relaxation.hpp); 0: the mechanics step. Gravity-loaded beds have soft contacts.
  double relaxation_step_fraction = 0.0;
  // CVODE after the graph changes: re-initialise, or carry on with its history (the default). Measured on
  // cases/heat_expand_2d_steel.toml at rtol 1e-6 against an rtol 1e-9 run: carry-on took 3813 CVODE steps
  // and 1776 factorisations against 7176 and 5123 with re-initialisation, and its mean temperature was
  // no less accurate (max error 0.032 K against 0.040 K); the graph moves by nanometres per macro-step,
  // so the BDF history stays a good predictor.
  bool reinit_after_rebuild = false;
};

// [output.analysis]: the bed measures of analysis/bed_study.hpp in every series row, and the heating
// study (P(f) at chosen times, <F> against <r^(3/2)>, KS distance first to last frame) in summary.json.
// Times count from the start of the first heat stage.
struct AnalysisSpec {
  std::vector<double> force_distribution_times = {0.0, 30.0, 120.0, 240.0};  // [s]
  int bins = 20;
};

// [output.packing]: a bed in a vertical cylinder (analysis/cylinder_packing.hpp): bed height, phi_bed and
// phi_core in every series row, and cycles.csv with one row per completed thermal cycle.
struct PackingSpec {
  double gap = 3.0;  // [d_p] distance of the measuring cylinder from the side wall, the bottom and the surface
};

struct OutputSpec {
  double frame_interval = 0.0;   // [s] 0: first and last frame only
  // Heat stages: log-spaced frames instead, at t0 + first_frame 10^(k / frames_per_decade) (t0: the
  // stage's start), so that late macro-steps are not capped by a frame grid. 0: off.
  int frames_per_decade = 0;
  double first_frame = 1.0;      // [s]
  double series_interval = 0.0;  // [s]
  std::optional<AnalysisSpec> analysis;  // absent: no analysis columns, no cost
  std::optional<PackingSpec> packing;    // absent: no packing columns, no cycles.csv
};

struct InitialPacking;
struct Frame;  // io/frames_reader.hpp

struct Case {
  std::string file;  // path of the case file
  std::string name;
  int dimension = 3;
  model::EffectSet effects;
  mechanics::Vec3 gravity;                          // [m/s^2]
  std::map<std::string, mechanics::Material> materials;  // the ones the case uses or defines
  ParticleSpec particles;
  std::vector<WallSpec> walls;
  double restitution = 0.5;         // [-]
  double time_step_fraction = 0.15; // [-] of the Rayleigh time
  std::optional<double> time_step;  // [s] set directly instead (at most half the smallest Rayleigh time)
  double skin = 0.0;                // [m] neighbour-list skin
  // [steps] the grains are put back in spatial order (mechanics/spatial_sort.hpp) this often, at the run's
  // next restart point; 0: never. Sorting changes no physics, only the order sums are taken in.
  long sort_interval = 1000;
  // [-] the health check's limit (coupling/health_check.hpp): a contact overlapping more than this
  // fraction of the smaller radius, or a grain this far into a wall, stops the run as diverged (exit 3).
  double max_overlap = 0.2;
  std::vector<StageSpec> stages;
  std::optional<ConductionSpec> conduction;  // present exactly when the effect is on
  std::optional<CouplingSpec> coupling;      // present exactly when effect expansion is on
  OutputSpec output;
  std::vector<std::string> overrides;  // the --set assignments applied
  // The initial packing parse_case made for its checks (and the scene is built from): made, or its frame
  // read, once. Null for a Case put together by hand; build_scene then makes it. Code that changes
  // `particles` after parsing resets it.
  std::shared_ptr<const InitialPacking> packing;
};

// The initial packing the case describes: the chosen frame of an earlier run's frames.h5, or lattice sites inside the region and inside every wall
// (with room for the largest grain), lowest first, and the seeded radii. Fewer sites than
// particles.count is a CaseError.
struct InitialPacking {
  std::vector<mechanics::Vec3> positions;  // [m]
  std::vector<double> radii;               // [m]
  std::vector<mechanics::Vec3> plane_points;  // [m] from frames: where each plane wall was (empty: the case's)
  std::vector<std::uint16_t> material;        // index into particles.materials, per grain
  // The rough walls' glued grains (besides the grains above), their walls in the run's numbering (planes
  // first, then cylinders).
  mechanics::GluedLayer glued;
};
// Wall k of the case in the run's wall numbering: planes first, then cylinders, each in the case's order.
std::uint32_t run_wall_index(const Case& c, std::size_t k);
// frame: the frame of particles.from_frames when the caller has read it already (otherwise it is read).
InitialPacking initial_packing(const Case& c, const Frame* frame = nullptr);

// Which material each grain gets (ParticleSpec::assign); the same for the same seed, count and radii, so a
// case that takes its packing from an earlier run's frames gets the materials that run had.
std::vector<std::uint16_t> assign_materials(const ParticleSpec& ps, const std::vector<double>& radii);

// [s] the mechanics time step: contact.time_step if set, else contact.time_step_fraction of the smallest
// Rayleigh time over the grains (each with its own material's density and shear modulus).
double mechanics_time_step(const Case& c, const InitialPacking& packing);
// [s] the smallest Rayleigh time over the grains.
double smallest_rayleigh_time(const Case& c, const InitialPacking& packing);

// Reads and checks the case; throws CaseError with file:line, key and what is allowed.
std::string read_case_text(const std::string& file);  // throws CaseError if it cannot be read
Case load_case(const std::string& file, const std::vector<std::string>& overrides = {});
Case parse_case(const std::string& text, const std::string& file, const std::vector<std::string>& overrides = {});

}  // namespace tpd::io
