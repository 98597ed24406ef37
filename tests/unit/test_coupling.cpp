// Coupling: thermal expansion and the operator split. A column of equal spheres between fixed walls
// heated uniformly by dT carries the Hertz force of the grown radii; under a load-driven wall the force
// stays and the wall rises by 2 N dr (each with every relaxation method); a free grain keeps its mass; Lie splitting converges with order
// about 1 and (midpoint) Strang with order about 2; a contact-only scene has no thermal data or stage;
// the relaxation's contact-based substep is the closed-form stability limit and reaches the same state;
// without effect contact grains fall freely through each other, with no neighbour list at all.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "coupling/expansion.hpp"
#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "io/case_error.hpp"
#include "mechanics/contact_graph.hpp"
#include "mechanics/observables.hpp"
#include "mechanics/relaxation.hpp"
#include "mechanics/verlet_stepper.hpp"
#include "test_support.hpp"

namespace tpd::test {
namespace {

using namespace mechanics;

constexpr int column_grains = 8;
constexpr double r0 = 1e-3;  // [m]

// A vertical column of equal glass spheres between a bottom wall and a top wall at `gap`; no gravity.
MechanicsSystem column(double gap, WallMotion top_motion, double load) {
  const Material m = glass();
  MechanicsSystem s = make_system(m, 0.3, m.friction, ForceModel{3, true, false}, 2);
  s.walls.planes.push_back(plane("bottom", {0, 0, 0}, {0, 0, 1}, 1));
  PlaneWall top = plane("top", {0, 0, gap}, {0, 0, -1}, 2);
  top.motion = top_motion;
  top.load = load;
  top.mass = 1e-3;
  s.walls.planes.push_back(top);
  const double pitch = gap / column_grains;
  for (int i = 0; i < column_grains; ++i) s.particles.add({0, 0, 0.5 * pitch + i * pitch}, r0, m.density, 0);
  s.dt = 0.1 * rayleigh_time(r0, m.density, m.shear_modulus(), m.poisson_ratio);
  return s;
}

// Force F that makes the column's overlaps add up to `total` [m]: 2 wall contacts (R* = r, E* of a
// rigid wall) and N-1 pair contacts (R* = r/2), d(F) = (3 F / (4 E* sqrt(R*)))^(2/3).
double analytic_column_force(double r, double total) {
  const Material m = glass();
  const double e_wall = m.youngs_modulus / (1 - m.poisson_ratio * m.poisson_ratio), e_pair = 0.5 * e_wall;
  auto overlap = [](double F, double e, double R) { return std::pow(3 * F / (4 * e * std::sqrt(R)), 2.0 / 3.0); };
  auto sum = [&](double F) { return 2 * overlap(F, e_wall, r) + (column_grains - 1) * overlap(F, e_pair, r / 2); };
  double lo = 0, hi = 1e6;
  for (int k = 0; k < 200; ++k) ((sum(0.5 * (lo + hi)) < total) ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

RelaxOptions tight_relaxation(RelaxMethod method = RelaxMethod::newton) {
  RelaxOptions o;
  o.method = method;
  o.force_tolerance = 1e-7;
  o.max_substeps = 2000000;
  o.local_damping = 0.5;
  return o;
}

constexpr RelaxMethod every_method[] = {RelaxMethod::newton, RelaxMethod::fire, RelaxMethod::damped};

TEST(Coupling, HeatedColumnBetweenFixedWallsCarriesTheHertzForceOfTheGrownRadii) {
  for (RelaxMethod method : every_method) {
    SCOPED_TRACE(name_of(method));
    const double gap = 2 * r0 * column_grains - 20e-6;  // 20 um of total overlap at T_ref
    MechanicsSystem s = column(gap, WallMotion::fixed, 0.0);
    const RelaxResult before = relax(s, tight_relaxation(method));
    ASSERT_TRUE(before.converged);
    EXPECT_NEAR(-dot(s.walls.planes[1].force, s.walls.planes[1].normal) / analytic_column_force(r0, 20e-6), 1.0, 0.01);
    const double beta = glass().thermal_expansion, dT = 100.0;
    const Eigen::VectorXd T = Eigen::VectorXd::Constant(column_grains, 293.15 + dT);
    coupling::apply_expansion(s.particles, T, {beta}, 293.15);
    s.forces_valid = false;
    ASSERT_TRUE(relax(s, tight_relaxation(method)).converged);
    const double r = r0 * (1 + beta * dT);
    const double expected = analytic_column_force(r, 2 * r * column_grains - gap);
    EXPECT_NEAR(-dot(s.walls.planes[1].force, s.walls.planes[1].normal) / expected, 1.0, 0.01);
    EXPECT_NEAR(-dot(s.walls.planes[0].force, s.walls.planes[0].normal) / expected, 1.0, 0.01);
    EXPECT_GT(expected, 1.5 * analytic_column_force(r0, 20e-6));  // the heating really loads the column
  }
}

TEST(Coupling, HeatedColumnUnderALoadKeepsItsForceAndLiftsTheWallByTwoNdr) {
  for (RelaxMethod method : every_method) {
    SCOPED_TRACE(name_of(method));
    const double load = 5.0;  // [N]
    MechanicsSystem s = column(2 * r0 * column_grains, WallMotion::load, load);
    ASSERT_TRUE(relax(s, tight_relaxation(method)).converged);
    const double z0 = s.walls.planes[1].point.z;
    const double beta = glass().thermal_expansion, dT = 100.0;
    coupling::apply_expansion(s.particles, Eigen::VectorXd::Constant(column_grains, 293.15 + dT), {beta}, 293.15);
    s.forces_valid = false;
    ASSERT_TRUE(relax(s, tight_relaxation(method)).converged);
    EXPECT_NEAR(-dot(s.walls.planes[1].force, s.walls.planes[1].normal) / load, 1.0, 0.01);
    EXPECT_NEAR(-dot(s.walls.planes[0].force, s.walls.planes[0].normal) / load, 1.0, 0.01);
    const double dr = r0 * beta * dT;
    EXPECT_NEAR((s.walls.planes[1].point.z - z0) / (2 * column_grains * dr), 1.0, 0.01);
  }
}

// The relaxation substep from the contacts' stiffness: min over grains of sqrt(m / 3.5 / (2 sum k_n)),
// k_n = 3/2 F / d; here every contact carries the same force, so the end grains (one pair, one wall
// contact) and the inner grains (two pair contacts) are known in closed form.
TEST(Coupling, RelaxationStepFromTheContactStiffness) {
  const double gap = 2 * r0 * column_grains - 20e-6;
  MechanicsSystem s = column(gap, WallMotion::fixed, 0.0);
  ASSERT_TRUE(relax(s, tight_relaxation(RelaxMethod::damped)).converged);
  const ContactGraph contacts = build_contact_graph(s);
  double k_pair = 0.0, k_wall = 0.0;
  for (std::size_t k = 0; k < contacts.size(); ++k)
    (contacts.j[k] >= 0 ? k_pair : k_wall) = 1.5 * contacts.normal_force[k] / contacts.overlap[k];
  const double m = s.particles.mass[0];
  const double expected = std::min(std::sqrt(m / 3.5 / (2 * 2 * k_pair)), std::sqrt(m / 3.5 / (2 * (k_pair + k_wall))));
  EXPECT_NEAR(relaxation_time_step(s) / expected, 1.0, 1e-3);  // forces equal to the relaxation tolerance
}

// Under a light load the contacts are soft and the contact-based substep is larger than the Rayleigh
// step: the same equilibrium (the wall rises by 2 N dr) in fewer substeps. dT = 0.1 K grows the column by
// 14 nm against overlaps of 45 nm (a larger step would throw the weightless grains apart).
TEST(Coupling, ContactBasedSubstepReachesTheSameEquilibriumSooner) {
  const double load = 0.01;  // [N]
  const double beta = glass().thermal_expansion, dT = 0.1;
  std::uint64_t substeps[2];
  for (int k = 0; k < 2; ++k) {
    MechanicsSystem s = column(2 * r0 * column_grains, WallMotion::load, load);
    RelaxOptions o = tight_relaxation(RelaxMethod::damped);  // the damped reference's own substep rule
    o.contact_step_fraction = k == 0 ? 0.0 : 0.5;
    ASSERT_TRUE(relax(s, o).converged);
    const double z0 = s.walls.planes[1].point.z, dt = s.dt;
    coupling::apply_expansion(s.particles, Eigen::VectorXd::Constant(column_grains, 293.15 + dT), {beta}, 293.15);
    s.forces_valid = false;
    const RelaxResult r = relax(s, o);
    ASSERT_TRUE(r.converged);
    substeps[k] = r.substeps;
    EXPECT_EQ(s.dt, dt);  // the mechanics step is given back
    EXPECT_NEAR((s.walls.planes[1].point.z - z0) / (2 * column_grains * r0 * beta * dT), 1.0, 0.01);
    EXPECT_NEAR(-dot(s.walls.planes[0].force, s.walls.planes[0].normal) / load, 1.0, 0.01);
  }
  EXPECT_LT(substeps[1], substeps[0] / 2);
}

TEST(Coupling, FreeGrainGrowsKeepsItsMassAndUpdatesItsInertia) {
  Particles p;
  p.add({0, 0, 0}, r0, glass().density, 0);
  const double m = p.mass[0];
  coupling::apply_expansion(p, Eigen::VectorXd::Constant(1, 393.15), {9e-6}, 293.15);
  EXPECT_DOUBLE_EQ(p.radius[0], r0 * (1 + 9e-6 * 100));
  EXPECT_EQ(p.mass[0], m);
  EXPECT_DOUBLE_EQ(1.0 / p.inv_inertia[0], 0.4 * m * p.radius[0] * p.radius[0]);
  EXPECT_EQ(p.reference_radius[0], r0);
}

// Dynamic mechanics: a grain heated on the floor grows during each macro-step, not at its start, so it
// rises with its radius and stays on the floor. Its overlap stays the one its weight makes (a jump of a
// macro-step's growth, 2-3e-8 m early on, would be 15 times that overlap and throw it), its kinetic
// energy stays near (1/2) m (dr/dt)^2 (about 5e-15 J), and at the end its centre is at r(T) - overlap.
TEST(Coupling, GrowingGrainStaysOnTheFloorWithDynamicMechanics) {
  const io::Case c = io::load_case(TPD_SOURCE_DIR "/tests/cases/grain_heated_dynamic.toml");
  coupling::Scene scene = coupling::build_scene(c);
  const Particles& p = scene.mechanics.particles;
  double rest_overlap = -1.0;  // [m] r - z at the end of the settle
  double worst_overlap_change = 0.0, max_kinetic = 0.0, max_temperature = 0.0;
  coupling::StageObserver o;
  o.stage_end = [&](const coupling::Scene&, const io::StageSpec& stage) {
    if (stage.name == "rest") rest_overlap = p.radius[0] - p.position[0].z;
  };
  o.sample = [&](const coupling::Scene& sc) {
    if (rest_overlap < 0.0) return;
    worst_overlap_change = std::max(worst_overlap_change, std::abs(p.radius[0] - p.position[0].z - rest_overlap));
    max_kinetic = std::max(max_kinetic, mechanics::kinetic_energy(sc.mechanics));
    max_temperature = std::max(max_temperature, sc.thermal->temperature[0]);
  };
  coupling::run_stages(scene, c, o);
  const double m = p.mass[0], g = 9.81, r = 1e-3;
  const double e_star = glass().youngs_modulus / (2.0 * (1.0 - glass().poisson_ratio * glass().poisson_ratio));
  const double weight_overlap = std::pow(3.0 * m * g / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  std::printf("rest overlap %.4e m (Hertz under its weight %.4e m), worst change %.3e m, max E_k %.3e J, T %.2f K\n",
              rest_overlap, weight_overlap, worst_overlap_change, max_kinetic, max_temperature);
  EXPECT_NEAR(rest_overlap / weight_overlap, 1.0, 0.02);
  EXPECT_GT(max_temperature, 390.0);  // it really grew: by beta (T - 300 K) r > 0.8 um
  EXPECT_LT(worst_overlap_change, 0.2 * weight_overlap);
  EXPECT_LT(max_kinetic, 1e-13);
  const double grown = p.reference_radius[0] * (1.0 + 9e-6 * (scene.thermal->temperature[0] - 300.0));
  EXPECT_NEAR(p.radius[0], grown, 1e-15);
  EXPECT_NEAR(p.position[0].z, grown - rest_overlap, 0.2 * weight_overlap);
}

// The coupled column case of tests/cases with macro-step Dt and splitting; returns the temperatures.
Eigen::VectorXd coupled_column(const std::string& splitting, double dt) {
  const io::Case c = io::load_case(TPD_SOURCE_DIR "/tests/cases/column_expansion.toml",
                                   {"coupling.splitting=" + splitting, "coupling.macro_step=" + std::to_string(dt)});
  coupling::Scene scene = coupling::build_scene(c);
  coupling::run_stages(scene, c, {});
  return scene.thermal->temperature;
}

double order_of(const std::string& splitting) {
  const double D = 8.0;  // [s]: 5, 10 and 20 macro-steps over the 40 s of heating
  const Eigen::VectorXd reference = coupled_column(splitting, D / 64);
  std::vector<double> errors;
  for (double dt : {D, D / 2, D / 4}) errors.push_back((coupled_column(splitting, dt) - reference).cwiseAbs().maxCoeff());
  const double order = std::log2(errors[1] / errors[2]);
  std::printf("%s: errors %.3e %.3e %.3e, order %.2f\n", splitting.c_str(), errors[0], errors[1], errors[2], order);
  EXPECT_GT(errors[0], errors[1]);
  return order;
}

TEST(Coupling, LieSplittingIsFirstOrder) { EXPECT_NEAR(order_of("lie"), 1.0, 0.3); }
TEST(Coupling, StrangSplittingIsSecondOrder) { EXPECT_NEAR(order_of("strang"), 2.0, 0.4); }

TEST(Coupling, ContactOnlySceneHasNoThermalDataAndNoThermalStage) {
  const io::Case c = io::load_case(TPD_SOURCE_DIR "/tests/cases/contact_only.toml");
  coupling::Scene scene = coupling::build_scene(c);
  EXPECT_FALSE(scene.thermal.has_value());
  EXPECT_FALSE(scene.coupling.has_value());
  EXPECT_FALSE(scene.mechanics.model.friction);
  EXPECT_FALSE(scene.mechanics.model.gravity);
  coupling::run_stages(scene, c, {});
  EXPECT_TRUE(scene.mechanics.neighbors.history.empty());  // no friction history either
  EXPECT_TRUE(scene.mechanics.wall_history.empty());
  const coupling::Schedule& schedule = scene.schedule;
  EXPECT_EQ(schedule.heat, coupling::HeatMode::none);
  EXPECT_TRUE(schedule.macro_step.empty());
  for (coupling::MechanicsOp op : schedule.mechanics_step) {
    EXPECT_NE(op, coupling::MechanicsOp::gravity);
    EXPECT_EQ(coupling::name_of(op, schedule.force_model).find("Mindlin"), std::string::npos);
  }
}


// Effect contact off: no neighbour list, no contacts, no contact forces; grains that overlap pass through
// each other and fall as free bodies, x(t) = x0 + g t^2 / 2 (velocity Verlet is exact for a constant force).
TEST(Coupling, WithoutContactGrainsFallThroughEachOther) {
  std::ifstream in(TPD_SOURCE_DIR "/tests/cases/contact_only.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("effects = [\"contact\"]"), 21, "effects = [\"gravity\"]");
  text.erase(text.find("[contact]"), text.find("[particles]") - text.find("[contact]"));
  const std::string with_walls = text;
  text.erase(text.find("[[walls]]"), text.find("[[stages]]") - text.find("[[walls]]"));
  const io::Case c = io::parse_case(text, "no_contact.toml");
  coupling::Scene scene = coupling::build_scene(c);
  EXPECT_FALSE(scene.mechanics.model.contact);
  mechanics::Particles& p = scene.mechanics.particles;
  const std::vector<mechanics::Vec3> start = p.position;
  // Every grain runs at 1 m/s towards a neighbour: in the stage's 1 ms they would have met many times.
  for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = {i % 2 ? 1.0 : -1.0, 0.0, 0.0};
  coupling::run_stages(scene, c, {});
  const mechanics::MechanicsSystem& s = scene.mechanics;
  EXPECT_TRUE(s.neighbors.offset.empty());  // never built
  EXPECT_EQ(mechanics::current_contacts(s).size(), 0u);
  const double t = s.time;
  ASSERT_GT(t, 0.0);
  std::size_t overlapping = 0;  // pairs that now overlap: they went through each other
  for (std::size_t i = 0; i < start.size(); ++i) {
    EXPECT_NEAR(p.position[i].y, start[i].y - 0.5 * 9.81 * t * t, 1e-12) << i;
    EXPECT_NEAR(p.position[i].x, start[i].x + p.velocity[i].x * t, 1e-12) << i;
    for (std::size_t j = i + 1; j < start.size(); ++j)
      overlapping += mechanics::norm(p.position[j] - p.position[i]) < p.radius[i] + p.radius[j] ? 1 : 0;
  }
  EXPECT_GT(overlapping, 10u);
  for (coupling::MechanicsOp op : scene.schedule.mechanics_step)
    EXPECT_TRUE(op == coupling::MechanicsOp::gravity || op == coupling::MechanicsOp::verlet) << coupling::name_of(op, {});
  // Walls act through contacts: a scene with walls and without contact is refused, naming the key.
  try {
    io::parse_case(with_walls, "no_contact.toml");
    ADD_FAILURE() << "walls without effect contact were accepted";
  } catch (const io::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("effect 'contact'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tpd::test
