// Rough walls (issue 17): a layer of grains glued to a wall (mechanics/rough_wall.hpp). The layer is a
// random sequential adsorption: every glued grain touches its wall, none overlaps another or a poured
// grain, the bottom's coverage is RSA's (0.40-0.56 of the patch inside the cylinder), the same seed gives
// the same layer. A glued grain is its wall's: the contact forces on it are the wall's force (Newton's
// third law to 1e-12), its contacts are the wall's heat links, H = 2 k a with the pair's a = sqrt(R* d)
// (1e-12), so a grain held by glued grains only heats at dT/dt = sum H (T_w - T) / C. Frictionless
// grains slide off a flat floor tilted by 10 degrees (each moves over 3 d in 0.12 s, a = g sin 10) but a
// rough floor holds most of them (80 % within 1 d): roughness is geometry, not friction. Glued grains
// never move; frames carry them to the next run; a case that does not match its frames is refused. The
// at-rest tally credits the glued contacts' stiffness to their wall (to 1e-12).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "io/frames_reader.hpp"
#include "io/series_reader.hpp"
#include "case_error_support.hpp"
#include "run_support.hpp"
#include "io/case_error.hpp"
#include "io/case_file.hpp"
#include "mechanics/contact_forces.hpp"
#include "mechanics/verlet_stepper.hpp"
#include "test_support.hpp"
#include "thermal/conductance_network.hpp"
#include "thermal/heat_operator.hpp"

namespace tpd::test {
namespace {

using mechanics::Vec3;
const char* pour_case = TPD_SOURCE_DIR "/tests/cases/pour_3d_glass_small.toml";
const std::vector<std::string> rough = {"walls.0.rough=true", "walls.1.rough=true", "walls.1.rough_top=0.02"};
constexpr double cylinder_radius = 0.012;  // [m] the case's

TEST(RoughWalls, GluedLayerIsARandomAdsorptionOnEachWall) {
  const io::Case c = io::load_case(pour_case, rough);
  const io::InitialPacking& p = *c.packing;
  const mechanics::GluedLayer& g = p.glued;
  ASSERT_GT(g.position.size(), 50u);
  double bottom_area = 0.0;  // [m^2] of the glued grains' discs on the bottom
  std::size_t on_bottom = 0, on_side = 0;
  for (std::size_t k = 0; k < g.position.size(); ++k) {
    const Vec3& x = g.position[k];
    const double r = g.radius[k];
    if (g.wall[k] == 0) {  // the plane comes first in the run's numbering
      EXPECT_NEAR(x.z, r, 1e-15);
      EXPECT_LE(std::hypot(x.x, x.y) + r, cylinder_radius * (1 + 1e-12));
      bottom_area += std::numbers::pi * r * r;
      ++on_bottom;
    } else {
      EXPECT_EQ(g.wall[k], 1u);
      EXPECT_NEAR(std::hypot(x.x, x.y) + r, cylinder_radius, 1e-15);
      EXPECT_GE(x.z, r);
      EXPECT_LE(x.z, 0.02);
      ++on_side;
    }
    for (std::size_t q = k + 1; q < g.position.size(); ++q)
      EXPECT_GE(norm(g.position[q] - x), g.radius[q] + r) << "glued grains " << k << " and " << q;
    for (std::size_t i = 0; i < p.positions.size(); ++i)
      EXPECT_GE(norm(p.positions[i] - x), p.radii[i] + r) << "grain " << i << " inside glued grain " << k;
  }
  EXPECT_GT(on_side, on_bottom);
  // RSA's jamming coverage is 0.547; the disc the centres can reach is R - r wide.
  const double coverage = bottom_area / (std::numbers::pi * std::pow(cylinder_radius - 1.5e-3, 2));
  EXPECT_GT(coverage, 0.40);
  EXPECT_LT(coverage, 0.56);
  const io::Case again = io::load_case(pour_case, rough);
  ASSERT_EQ(again.packing->glued.position.size(), g.position.size());
  for (std::size_t k = 0; k < g.position.size(); ++k) EXPECT_EQ(again.packing->glued.position[k].x, g.position[k].x);
}

// One grain resting on three grains glued to a plane (and clear of the plane itself).
struct HeldGrain {
  mechanics::MechanicsSystem s;
  double r = 1.5e-3, overlap = 2e-7;  // [m]
};

HeldGrain held_grain() {
  const mechanics::Material m = glass();
  HeldGrain h{make_system(m, 0.5, 0.0, mechanics::ForceModel{3, false, true}, 1)};
  h.s.laws.at(0, 1) = h.s.laws.at(1, 0) = mechanics::combine(&m, &m, 0.5, 0.0);  // a glass wall's row
  h.s.walls.planes.push_back(plane("bottom", {0, 0, 0}, {0, 0, 1}, 1));
  h.s.gravity = {0, 0, -9.81};
  const double r = h.r, rho = 1.2 * r, lean = 2 * r - h.overlap;
  h.s.particles.add({0, 0, r + std::sqrt(lean * lean - rho * rho)}, r, m.density, 0);
  for (int k = 0; k < 3; ++k) {
    const double phi = 2 * std::numbers::pi * k / 3;
    h.s.particles.add_glued({rho * std::cos(phi), rho * std::sin(phi), r}, r, m.density, 1, 0);
  }
  h.s.dt = 1e-7;
  mechanics::advance(h.s, 0);
  return h;
}

TEST(RoughWalls, GluedGrainsAreTheirWallForForceAndHeat) {
  HeldGrain h = held_grain();
  mechanics::MechanicsSystem& s = h.s;
  ASSERT_EQ(s.particles.mobile, 1u);
  ASSERT_EQ(s.particles.glued(), 3u);
  // The wall's force is what the grain's contacts push on it.
  const Vec3 contact = s.particles.force[0] - s.particles.mass[0] * s.gravity;
  const Vec3 wall = s.walls.force(0);
  EXPECT_GT(contact.z, 0.0);
  EXPECT_LT(norm(wall + contact), 1e-12 * norm(contact));
  // The contact graph lists the three contacts as the wall's, the network as heat links of the wall.
  const mechanics::ContactGraph& g = mechanics::current_contacts(s);
  EXPECT_EQ(g.pairs, 0u);
  ASSERT_EQ(g.wall_contacts(), 3u);
  const double k = glass().conductivity;  // [W/(m K)]
  const thermal::ConductanceNetwork net = thermal::build_network(g, s.particles.material, {k, k}, {{true, k}});
  EXPECT_TRUE(net.edges.empty());
  ASSERT_EQ(net.wall_links.size(), 3u);
  const double H = 2 * k * std::sqrt(0.5 * h.r * h.overlap);  // [W/K] k_ij = k, R* = r / 2
  for (const thermal::WallLink& l : net.wall_links) {
    EXPECT_EQ(l.i, 0u);
    EXPECT_EQ(l.wall, 0u);
    EXPECT_NEAR(l.conductance / H, 1.0, 1e-6);  // the overlap is set to 1e-6 by the geometry's rounding
  }
  Eigen::VectorXd C(4);
  for (int i = 0; i < 4; ++i) C[i] = s.particles.mass[static_cast<std::size_t>(i)] * glass().heat_capacity;
  const thermal::HeatOperator op(net, C, {400.0});
  const Eigen::VectorXd T = Eigen::VectorXd::Constant(4, 300.0);
  Eigen::VectorXd dTdt(4);
  op.rhs(T.data(), dTdt.data());
  double sum_h = 0.0;
  for (const thermal::WallLink& l : net.wall_links) sum_h += l.conductance;
  EXPECT_NEAR(dTdt[0], sum_h * 100.0 / C[0], 1e-12 * dTdt[0]);
  for (int i = 1; i < 4; ++i) EXPECT_EQ(dTdt[i], 0.0);
}

// The at-rest tally credits a glued grain's contacts to its wall, as the plane's own contacts are: the
// wall's stiffness (what density scaling weighs a load-driven lid's mass by, and the lid's step limit) is
// the sum of 3/2 F_n / d over the contacts with its glued grains, and the glued grains carry no load of
// their own (they are the wall's, never balanced).
TEST(RoughWalls, AtRestTallyCreditsGluedContactsToTheirWall) {
  HeldGrain h = held_grain();
  mechanics::MechanicsSystem& s = h.s;
  mechanics::RestForces rest;
  mechanics::compute_rest_forces(s, rest);
  ASSERT_EQ(rest.contacts, 3u);
  ASSERT_EQ(rest.wall_stiffness.size(), 1u);
  EXPECT_GT(rest.contact_stiffness[0], 0.0);
  // Grain 0 touches the three glued grains only (it is clear of the plane): the same three contacts.
  EXPECT_NEAR(rest.wall_stiffness[0], rest.contact_stiffness[0], 1e-12 * rest.contact_stiffness[0]);
  EXPECT_NEAR(rest.normal_force_sum, rest.contact_load[0], 1e-12 * rest.contact_load[0]);
  for (std::size_t g = 1; g < 4; ++g) {
    EXPECT_EQ(rest.contact_load[g], 0.0) << "glued grain " << g;
    EXPECT_EQ(rest.contact_stiffness[g], 0.0) << "glued grain " << g;
  }
  // Three contacts leaning at an angle carry more than the grain's weight.
  EXPECT_GT(rest.contact_load[0], s.particles.mass[0] * 9.81);
}

TEST(RoughWalls, GluedGrainsNeverMove) {
  HeldGrain h = held_grain();
  const std::vector<Vec3> before(h.s.particles.position.begin() + 1, h.s.particles.position.end());
  mechanics::advance(h.s, 2000);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(h.s.particles.position[1 + k].x, before[k].x);
    EXPECT_EQ(h.s.particles.position[1 + k].z, before[k].z);
    EXPECT_EQ(norm(h.s.particles.velocity[1 + k]), 0.0);
  }
  EXPECT_GT(norm(h.s.particles.velocity[0]), 0.0);  // the grain above does move
}

// 20 frictionless grains dropped on a floor tilted by 10 degrees (gravity tilted), for 0.12 s.
std::string tilted_floor_text(bool rough_floor) {
  const double g = 9.81, tilt = 10.0 * std::numbers::pi / 180.0;
  return R"(name = "tilted_floor"
dimension = 3
effects = ["contact", "gravity"]
[gravity]
acceleration = [)" + std::to_string(g * std::sin(tilt)) + ", 0.0, " + std::to_string(-g * std::cos(tilt)) + R"(]
[particles]
material = "glass"
count = 20
diameter = 3.0e-3
distribution = "uniform"
spread = 0.05
seed = 5
[particles.insert]
region_min = [-0.015, -0.015, 0.0]
region_max = [0.015, 0.015, 0.0045]
[[walls]]
name = "floor"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
material = "glass"
rough = )" + std::string(rough_floor ? "true" : "false") + R"(
[[stages]]
name = "slide"
type = "run"
duration = 0.12
)";
}

// How far each grain of tilted_floor_text went along the slope [m].
std::vector<double> slide(bool rough_floor) {
  const io::Case c = io::parse_case(tilted_floor_text(rough_floor), "tilted_floor.toml");
  coupling::Scene scene = coupling::build_scene(c);
  const std::vector<Vec3> start(scene.mechanics.particles.position);
  coupling::run_stages(scene, c, {});
  // The run keeps its grains in spatial order: each grain is found through its id (its slot at the start).
  const auto& p = scene.mechanics.particles;
  std::vector<double> moved(p.mobile);
  for (std::size_t k = 0; k < p.mobile; ++k) moved[p.id[k]] = p.position[k].x - start[p.id[k]].x;
  return moved;
}

TEST(RoughWalls, RoughFloorHoldsFrictionlessGrainsAFlatOneDoesNot) {
  const double d = 3e-3;  // [m]
  const std::vector<double> flat = slide(false);
  ASSERT_EQ(flat.size(), 20u);
  for (double x : flat) EXPECT_GT(x, 3 * d);  // 1/2 g sin(10 deg) t^2 = 12.3 mm: they slide from the start
  const std::vector<double> held = slide(true);
  ASSERT_EQ(held.size(), 20u);
  const auto still = std::count_if(held.begin(), held.end(), [&](double x) { return std::abs(x) < d; });
  EXPECT_GE(still, 16) << "of 20 grains on the rough floor";
}

// A case that starts from the frames of a rough-walled run: the walls, rough as `side_rough` says.
std::string from_frames_case(const std::string& frames, bool side_rough) {
  return R"(name = "from_rough"
dimension = 3
effects = ["contact", "friction", "gravity"]
[particles]
material = "glass"
from_frames = ")" + frames + R"("
[[walls]]
name = "bottom"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
material = "glass"
rough = true
[[walls]]
name = "side"
type = "cylinder"
radius = 0.0105
material = "glass"
rough = )" + std::string(side_rough ? "true" : "false") + R"(
[[stages]]
name = "rest"
type = "run"
duration = 1e-4
)";
}

TEST(RoughWalls, HeatPassesThroughTheGluedGrainsAndFramesCarryThem) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / "tpd_test_rough_walls";
  ASSERT_EQ(run_test_case("cycling_3d_glass_rough_small", out, {"particles.count=60", "stages.0.max_time=0.15", "stages.1.max_time=3000"}), 0);
  const io::SeriesTable series = io::read_series((out / "series.csv").string());
  const std::vector<double>& t_max = series.column("max_temperature");
  EXPECT_GT(*std::max_element(t_max.begin(), t_max.end()), 330.0);  // the bed heated through the rough walls
  const std::vector<double>& residual = series.column("energy_balance_residual");
  const std::vector<double>& bottom = series.column("bottom_heat"), side = series.column("side_heat");
  const double heat = std::abs(bottom.back()) + std::abs(side.back()) + std::abs(bottom[bottom.size() / 2]);
  for (double e : residual) EXPECT_LT(std::abs(e), 1e-6 * heat + 1e-9);
  // Glued grains are where the first frame put them in every frame.
  const io::Frame first = io::read_frame((out / "frames.h5").string(), 0), last = io::read_frame((out / "frames.h5").string(), -1);
  ASSERT_FALSE(first.glued_wall.empty());
  EXPECT_EQ(first.glued_wall, last.glued_wall);
  const std::size_t mobile = first.position.size() - first.glued_wall.size();
  EXPECT_EQ(mobile, 60u);
  for (std::size_t i = mobile; i < first.position.size(); ++i) {
    EXPECT_EQ(first.position[i].x, last.position[i].x);
    EXPECT_EQ(first.position[i].z, last.position[i].z);
  }
  // The next run gets them; a case that calls the side wall flat is refused at that wall's key.
  const std::string frames = (out / "frames.h5").string();
  const io::Case next = io::parse_case(from_frames_case(frames, true), "next.toml");
  EXPECT_EQ(next.packing->glued.position.size(), first.glued_wall.size());
  EXPECT_EQ(next.packing->positions.size(), mobile);
  coupling::Scene scene = coupling::build_scene(next);
  EXPECT_EQ(scene.mechanics.particles.mobile, mobile);
  EXPECT_EQ(scene.mechanics.particles.glued_wall, first.glued_wall);
  expect_case_error([&] { io::parse_case(from_frames_case(frames, false), "flat.toml"); },
                    {"walls.1.rough", "set rough = true"}, "a flat side wall with frames whose grains are glued to it");
}

TEST(RoughWalls, MismatchedCasesAreRefusedByKey) {
  auto refused = [](const char* file, const std::vector<std::string>& overrides, const std::string& key, const std::string& part) {
    expect_case_error([&] { io::load_case(file, overrides); }, {key, part}, overrides.back());
  };
  refused(pour_case, {"walls.1.rough=true"}, "walls.1.rough_top", "missing");
  refused(pour_case, {"walls.0.rough_top=0.02"}, "walls.0.rough_top", "rough = true");
  const char* lattice_case = TPD_SOURCE_DIR "/tests/cases/cycling_3d_glass_small.toml";
  refused(lattice_case, {"walls.0.rough=true"}, "walls.0.rough", "[particles.insert]");
  std::string text = tilted_floor_text(true);
  text.replace(text.find("material = \"glass\"\nrough"), 18, "");
  expect_case_error([&] { io::parse_case(text, "no_material.toml"); }, {"walls.0.rough", "material"},
                    "a rough wall without material");
  const io::Case newton = io::load_case(TPD_SOURCE_DIR "/tests/cases/cycling_3d_glass_rough_small.toml",
                                        {"coupling.relaxation=\"newton\""});
  EXPECT_THROW(coupling::build_scene(newton), io::CaseError);

}

}  // namespace
}  // namespace tpd::test
