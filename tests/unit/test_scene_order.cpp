// A run that sorts its grains (coupling/scene_order.hpp) is the run that does not, up to the order of
// its sums. From a restart point in the middle of a heat stage with quasi-static expansion on a
// rough-walled bed (glued grains, friction, conduction), one copy goes on as built and the other with its
// grains shuffled, then sorted at the restart points every 100 DEM steps. At once both heat operators give
// every grain the same dT/dt to round-off; 500 s and 7 macro-steps later both agree grain by grain through
// the ids (positions, radii, temperatures, wall heat, contact forces) to round-off or, where a relaxation
// stopped at another substep, to what the tolerances leave free; their frames.h5 rows are the same grains.
// A shuffled scene's checkpoint restores bit for bit into a scene built afresh from the case, and a
// checkpoint whose ids do not fit is refused; a restored poured bed with flat walls finds its wall
// contacts (not those of the starting packing's wall lists). The frames' contact lines carry each
// contact's forces and heat flow (they balance every grain's C dT/dt) and are the same lines when the
// grains are shuffled.
#include <gtest/gtest.h>
#include "io/h5.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <random>
#include <type_traits>

#include "coupling/checkpoint.hpp"
#include "coupling/frame_heat.hpp"
#include "coupling/scene.hpp"
#include "coupling/scene_order.hpp"
#include "coupling/stages.hpp"
#include "coupling/stop_request.hpp"
#include "io/case_error.hpp"
#include "io/case_file.hpp"
#include "io/frames_reader.hpp"
#include "io/frames_writer.hpp"
#include "mechanics/contact_graph.hpp"
#include "mechanics/grain_ids.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::coupling {
namespace {

namespace fs = std::filesystem;

// The settle and the hot stage of the small rough-walled cycling case (its cold stage dropped).
io::Case rough_case(long sort_interval, double hot_time = 3000.0) {
  io::Case c = io::load_case(TPD_SOURCE_DIR "/tests/cases/cycling_3d_glass_rough_small.toml",
                             {"particles.count=60", "stages.0.max_time=0.15", "stages.1.max_time=" + std::to_string(hot_time),
                              "stages.1.check_interval=500", "contact.sort_interval=" + std::to_string(sort_interval)});
  c.stages.resize(2);
  return c;
}

// The state at the first check of the hot stage (a restart point), with the cursor and results there.
struct Midway {
  io::CheckpointData scene, progress;
};

const Midway& midway() {
  static const Midway made = [] {
    const io::Case c = rough_case(0);
    Scene scene = build_scene(c);
    Midway m;
    StageObserver o;
    o.checkpoint = [&](const Scene& sc, const StageCursor& at, const std::vector<StageResult>& done, bool) {
      if (at.stage != 1 || !at.mid_stage || !m.scene.reals.empty()) return;
      capture_scene(sc, m.scene);
      capture_progress(at, done, m.progress);
      request_stop();
    };
    clear_stop_request();
    run_stages(scene, c, o);
    clear_stop_request();
    return m;
  }();
  return made;
}

// A scene built from case c and put in the midway state; `shuffle`: then its grains in a random order.
Scene from_midway(const io::Case& c, bool shuffle) {
  Scene s = build_scene(c);
  restore_scene(s, midway().scene);
  if (shuffle) {
    const auto& p = s.mechanics.particles;
    std::vector<std::uint32_t> order(p.size());
    std::iota(order.begin(), order.end(), 0u);
    std::mt19937 rng(11);
    std::shuffle(order.begin(), order.begin() + static_cast<long>(p.mobile), rng);
    std::shuffle(order.begin() + static_cast<long>(p.mobile), order.end(), rng);
    apply_order(s, order);
  }
  return s;
}

// Runs the rest of the hot stage, the case's last.
void finish_hot_stage(Scene& s, const io::Case& c) {
  const StageCursor cursor = restore_cursor(midway().progress);
  clear_stop_request();
  run_stages(s, c, StageObserver{}, &cursor, restore_results(midway().progress));
}

std::vector<std::size_t> slot_of_id(const mechanics::Particles& p) {
  std::vector<std::size_t> at(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) at[p.id[k]] = k;
  return at;
}

TEST(SceneOrder, SortedRunEqualsUnsortedRunGrainByGrain) {
  ASSERT_FALSE(midway().scene.reals.empty()) << "the reference run never reached the hot stage's first check";
  // The hot stage now ends 1000 s after it began, 500 s after the midway check: 7 macro-steps, about 7800
  // relaxation substeps and one more restart point (the check at t = 1000 s), where the sort comes due.
  const io::Case plain = rough_case(0, 1000.0), sorting = rough_case(100, 1000.0);
  Scene a = from_midway(plain, false);
  Scene b = from_midway(sorting, true);
  ASSERT_GT(a.mechanics.particles.glued(), 0u);
  ASSERT_TRUE(a.thermal && a.coupling);
  {  // At once: the renumbered heat operator gives each grain the same dT/dt [K/s], to round-off.
    auto& th_a = *a.thermal;
    auto& th_b = *b.thermal;
    th_a.follow(a.mechanics, a.mechanics.time);
    th_b.follow(b.mechanics, b.mechanics.time);
    Eigen::VectorXd ra(th_a.temperature.size()), rb(th_b.temperature.size());
    th_a.op.rhs(th_a.temperature.data(), ra.data());
    th_b.op.rhs(th_b.temperature.data(), rb.data());
    const auto at = slot_of_id(b.mechanics.particles);
    for (std::size_t i = 0; i < a.mechanics.particles.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(at[a.mechanics.particles.id[i]]);
      const auto ii = static_cast<Eigen::Index>(i);
      EXPECT_EQ(th_a.temperature[ii], th_b.temperature[k]) << "grain " << i;
      EXPECT_NEAR(ra[ii], rb[k], 1e-12 * ra.cwiseAbs().maxCoeff()) << "grain " << i;
    }
  }
  const double t0 = a.mechanics.time;  // [s]
  const long macro0 = a.coupling->stats.macro_steps, substeps0 = a.coupling->stats.substeps;
  finish_hot_stage(a, plain);
  finish_hot_stage(b, sorting);
  const mechanics::Particles &pa = a.mechanics.particles, &pb = b.mechanics.particles;
  EXPECT_GT(a.mechanics.time, t0 + 400.0);
  EXPECT_GE(a.coupling->stats.macro_steps, macro0 + 5);
  EXPECT_GT(a.coupling->stats.substeps, substeps0 + 1000);  // the relaxations moved the grains
  EXPECT_GE(b.mechanics.sorts, 1u);  // the shuffled grains were sorted at the first check
  EXPECT_NE(pb.id, pa.id);
  const auto at = slot_of_id(pb);
  double dx = 0.0, dr = 0.0, dT = 0.0;  // [m], [m], [K]
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const std::size_t k = at[pa.id[i]];
    dx = std::max(dx, norm(pa.position[i] - pb.position[k]));
    dr = std::max(dr, std::abs(pa.radius[i] - pb.radius[k]));
    dT = std::max(dT, std::abs(a.thermal->temperature[static_cast<Eigen::Index>(i)] - b.thermal->temperature[static_cast<Eigen::Index>(k)]));
    EXPECT_EQ(pa.material[i], pb.material[k]);
  }
  // The sums run in another order (forces, the heat operator's products, the sparse solver's ordering). On
  // their own the two runs would agree to round-off, and they do where no relaxation stops at another
  // substep: measured in the Release build dx 4.9e-14 m, dr 1.6e-15 m, dT 1.1e-7 K. Once a relaxation's
  // stopping test (an unbalanced force of 1e-2) falls on another substep, they differ by what that
  // tolerance and CVODE's (rtol 1e-6) leave free: in the sanitizer build, whose pour settles into another
  // bed, 3.8e-10 m and 7e-4 K at the same point (over the whole 3000 s hot stage, Release: 4e-11 m, 1e-3 K).
  // The limits sit above both; a grain mixed up with another would be off by a diameter (3 mm) or kelvins.
  EXPECT_LT(dx, 1e-8) << "positions [m]";
  EXPECT_LT(dr, 1e-10) << "radii [m]";
  EXPECT_LT(dT, 1e-2) << "temperatures [K]";
  for (std::size_t w = 0; w < a.thermal->wall_energy.size(); ++w)
    EXPECT_NEAR(a.thermal->wall_energy[w], b.thermal->wall_energy[w], 1e-4 * std::abs(a.thermal->wall_energy[w])) << "wall " << w;

  // Both frames.h5 hold the same grain in the same row, with the same contacts.
  const fs::path dir = fs::temp_directory_path() / "tpd_scene_order";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [scene, name] : {std::pair<const Scene*, std::string>{&a, "a"}, {&b, "b"}}) {
    io::FramesWriter w((dir / (name + ".h5")).string(), (dir / (name + ".xmf")).string(), scene->mechanics, true);
    const mechanics::ContactGraph& g = mechanics::current_contacts(scene->mechanics);
    coupling::FrameHeatBuffers buffers;
    const io::FrameHeat heat = coupling::frame_heat(*scene, g, buffers);
    w.write(scene->mechanics, g, &heat);
  }
  const io::Frame fa = io::read_frame((dir / "a.h5").string(), 0), fb = io::read_frame((dir / "b.h5").string(), 0);
  ASSERT_EQ(fa.position.size(), fb.position.size());
  EXPECT_EQ(fa.glued_wall, fb.glued_wall);
  EXPECT_EQ(fa.mass, fb.mass);
  for (std::size_t i = 0; i < fa.position.size(); ++i) {
    EXPECT_LT(norm(fa.position[i] - fb.position[i]), 1e-8) << "row " << i;
    EXPECT_EQ(fa.position[i].x, pa.position[i].x) << "row " << i << " of the unsorted run is its slot";
  }
  EXPECT_EQ(fa.contact_pair, fb.contact_pair);
  ASSERT_EQ(fa.contact_force.size(), fb.contact_force.size());
  const double f_max = *std::max_element(fa.contact_force.begin(), fa.contact_force.end());  // [N]
  for (std::size_t k = 0; k < fa.contact_force.size(); ++k)
    // F ~ d^(3/2): the light contacts (overlaps of 1e-8 m) feel dx most (Release: 2e-6 of their F).
    EXPECT_NEAR(fa.contact_force[k], fb.contact_force[k], 1e-3 * f_max) << "contact " << k;
  fs::remove_all(dir);
}

TEST(SceneOrder, AShuffledSceneRestoresBitForBit) {
  const io::Case c = rough_case(100);
  Scene shuffled = from_midway(c, true);
  io::CheckpointData saved;
  capture_scene(shuffled, saved);
  Scene back = build_scene(c);  // grains in id order, as the case makes them
  restore_scene(back, saved);
  const mechanics::Particles &p = shuffled.mechanics.particles, &q = back.mechanics.particles;
  EXPECT_EQ(q.id, p.id);
  EXPECT_EQ(q.material, p.material);
  EXPECT_EQ(q.glued_wall, p.glued_wall);
  EXPECT_EQ(q.mass, p.mass);
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_EQ(q.position[k].z, p.position[k].z) << "slot " << k;
  EXPECT_TRUE(back.thermal->capacity == shuffled.thermal->capacity);  // rebuilt from the case, then put in order
  EXPECT_TRUE(back.thermal->temperature == shuffled.thermal->temperature);
  EXPECT_EQ(back.mechanics.neighbors.partner, shuffled.mechanics.neighbors.partner);
  {  // The restored scene's contacts are the state's, not those of the walls' lists of the poured start.
    const mechanics::ContactGraph& gb = mechanics::current_contacts(back.mechanics);
    const mechanics::ContactGraph& gs = mechanics::current_contacts(shuffled.mechanics);
    EXPECT_GT(gs.wall_contacts(), 20u);
    EXPECT_EQ(gb.i, gs.i);
    EXPECT_EQ(gb.j, gs.j);
    EXPECT_EQ(gb.normal_force, gs.normal_force);
  }
  // The two go on alike, bit for bit.
  finish_hot_stage(shuffled, c);
  finish_hot_stage(back, c);
  EXPECT_EQ(back.mechanics.steps, shuffled.mechanics.steps);
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_EQ(q.position[k].x, p.position[k].x) << "slot " << k;
  EXPECT_TRUE(back.thermal->temperature == shuffled.thermal->temperature);
  EXPECT_EQ(back.mechanics.sorts, shuffled.mechanics.sorts);

  // A checkpoint whose ids are not an order of this case's grains is refused.
  io::CheckpointData damaged = saved;
  damaged.integers["particles/id"][0] = damaged.integers["particles/id"][1];
  Scene other = build_scene(c);
  EXPECT_THROW(restore_scene(other, damaged), io::CaseError);
}

// Reads a whole dataset of doubles (or int64s) from an HDF5 file.
template <class T>
std::vector<T> read_set(const fs::path& file, const std::string& name) {
  const io::h5::Handle f = io::h5::open_file(file.string(), false);
  const io::h5::Handle set = io::h5::open_dataset(f.id(), name);
  std::size_t count = 1;
  for (hsize_t n : io::h5::dims_of(set)) count *= n;
  std::vector<T> out(count);
  if (count) io::h5::read_all(set, io::h5::native<T>(), out.data());
  return out;
}

// One frame of scene sc written to dir/name.h5 (and .xmf).
fs::path write_frame(Scene& sc, const fs::path& dir, const std::string& name) {
  io::FramesWriter w((dir / (name + ".h5")).string(), (dir / (name + ".xmf")).string(), sc.mechanics, true);
  const mechanics::ContactGraph& g = mechanics::current_contacts(sc.mechanics);
  coupling::FrameHeatBuffers buffers;
  const io::FrameHeat heat = coupling::frame_heat(sc, g, buffers);
  w.write(sc.mechanics, g, &heat);
  return dir / (name + ".h5");
}

struct LineCounts {
  std::size_t contacts = 0, on_walls = 0, on_glued = 0, sheared = 0;
};

// The contact lines of the frame `file` written from sc (grains in id order): every line joins the centres
// of the pair it names, or ends on the wall's surface, or at the glued grain, it touches; the tangential
// forces keep to the Coulomb cone; the heat flows into each moving grain add up to its C dT/dt of the heat
// operator (conservation at every node).
LineCounts check_lines(Scene& sc, const fs::path& file) {
  const mechanics::MechanicsSystem& m = sc.mechanics;
  const mechanics::Particles& p = m.particles;
  EXPECT_TRUE(mechanics::ids_in_order(p));
  const auto pair = read_set<std::int64_t>(file, "contacts/pair");
  const auto fn = read_set<double>(file, "contacts/normal_force");
  const auto ft = read_set<double>(file, "contacts/tangential_force");
  const auto H = read_set<double>(file, "contacts/conductance");
  const auto Q = read_set<double>(file, "contacts/heat_flow");
  const auto ends = read_set<double>(file, "contacts/line_point");
  LineCounts n;
  n.contacts = fn.size();
  EXPECT_EQ(pair.size(), 2 * n.contacts);
  EXPECT_EQ(ends.size(), 6 * n.contacts);
  EXPECT_EQ(H.size(), n.contacts);
  EXPECT_EQ(Q.size(), n.contacts);
  if (pair.size() != 2 * n.contacts || ends.size() != 6 * n.contacts || Q.size() != n.contacts) return n;
  auto end = [&](std::size_t k, int e) { return mechanics::Vec3{ends[6 * k + 3 * e], ends[6 * k + 3 * e + 1], ends[6 * k + 3 * e + 2]}; };
  double mu = 0.0;  // the largest Coulomb coefficient of the run's laws
  for (std::size_t x = 0; x < m.laws.count(); ++x)
    for (std::size_t y = 0; y < m.laws.count(); ++y) mu = std::max(mu, m.laws(x, y).friction);
  Eigen::VectorXd into(static_cast<Eigen::Index>(p.size()));  // [W] the heat flows summed per grain
  into.setZero();
  for (std::size_t k = 0; k < n.contacts; ++k) {
    const auto i = static_cast<std::size_t>(pair[2 * k]);
    const std::int64_t j = pair[2 * k + 1];
    EXPECT_EQ(norm(end(k, 0) - p.position[i]), 0.0) << "contact " << k << " starts at grain " << i;
    if (j >= 0) {
      EXPECT_EQ(norm(end(k, 1) - p.position[static_cast<std::size_t>(j)]), 0.0) << "contact " << k;
      into[static_cast<Eigen::Index>(j)] -= Q[k];
    } else {
      const std::size_t w = mechanics::wall_of_partner(static_cast<std::int32_t>(j));
      bool glued = false;
      for (std::size_t g = p.mobile; g < p.size(); ++g) glued = glued || norm(end(k, 1) - p.position[g]) == 0.0;
      if (glued) {
        ++n.on_glued;
      } else {  // on the wall's surface [m]
        EXPECT_LT(std::abs(m.walls.overlap(w, end(k, 1), 0.0)), 1e-12) << "contact " << k << " with wall " << w;
        ++n.on_walls;
      }
    }
    into[static_cast<Eigen::Index>(i)] += Q[k];
    EXPECT_GE(ft[k], 0.0);
    EXPECT_LE(ft[k], mu * fn[k] * (1.0 + 1e-12)) << "contact " << k << ": |F_t| at rest is on or inside the Coulomb cone";
    n.sheared += ft[k] > 1e-3 * fn[k];
    EXPECT_GE(H[k], 0.0);
  }
  thermal::ThermalState& th = *sc.thermal;
  th.follow(m, m.time);
  Eigen::VectorXd dTdt(th.temperature.size());
  th.op.rhs(th.temperature.data(), dTdt.data());
  const Eigen::VectorXd power = th.capacity.cwiseProduct(dTdt);  // [W]
  // The limit: 1e-9 of the largest flow, and the round-off of L T (H T eps) for a bed at one temperature.
  const double H_max = H.empty() ? 0.0 : *std::max_element(H.begin(), H.end());  // [W/K]
  const double limit = 1e-9 * power.head(static_cast<Eigen::Index>(p.mobile)).cwiseAbs().maxCoeff() +
                       1e-13 * H_max * th.temperature.cwiseAbs().maxCoeff();  // [W]
  for (std::size_t i = 0; i < p.mobile; ++i)
    EXPECT_NEAR(into[static_cast<Eigen::Index>(i)], power[static_cast<Eigen::Index>(i)], limit) << "grain " << i;
  return n;
}

// frames.h5's contact lines (io/frames_writer.hpp) in the middle of the hot stage of the rough-walled bed
// (check_lines), written from a scene in id order and from the same scene shuffled, which holds the same
// lines with the same values.
TEST(SceneOrder, FramesDrawEachContactWithTheForceAndHeatItCarries) {
  const io::Case c = rough_case(0);
  Scene a = from_midway(c, false), b = from_midway(c, true);
  const fs::path dir = fs::temp_directory_path() / "tpd_frame_contacts";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path fa = write_frame(a, dir, "a"), fb = write_frame(b, dir, "b");
  {  // the bed is not at one temperature: heat flows
    const auto Q = read_set<double>(fa, "contacts/heat_flow");
    EXPECT_GT(*std::max_element(Q.begin(), Q.end()), 1e-6);
  }
  const LineCounts n = check_lines(a, fa);
  EXPECT_GT(n.contacts, 50u);
  EXPECT_GT(n.on_glued, 10u);
  EXPECT_GT(n.sheared, n.contacts / 4) << "the settled bed's springs carry tangential force";
  // The shuffled scene's file: the same lines and values, row by row (the sums in another order).
  for (const char* set : {"contacts/line_point", "contacts/tangential_force", "contacts/conductance", "contacts/heat_flow"}) {
    const auto x = read_set<double>(fa, set), y = read_set<double>(fb, set);
    ASSERT_EQ(x.size(), y.size()) << set;
    double big = 0.0;
    for (double v : x) big = std::max(big, std::abs(v));
    for (std::size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(x[k], y[k], 1e-9 * big) << set << " row " << k;
  }
  EXPECT_EQ(read_set<std::int64_t>(fb, "contacts/pair"), read_set<std::int64_t>(fa, "contacts/pair"));
  fs::remove_all(dir);
}

// A checkpoint restored into a scene built from the case: its first contact graph is the restored state's,
// not one read through the walls' candidate lists of the starting packing. A poured bed with flat walls
// and conduction (the rough-walled one above has no flat-wall contacts; a scene with conduction makes its
// contacts, and the walls' lists, when it is built): the grains start high in the column, so the walls'
// lists of the start name none of the grains that lie on the floor after they fell. Its frame's contact
// lines end on the flat walls.
TEST(SceneOrder, ARestoredSceneFindsItsWallContacts) {
  const io::Case c = io::load_case(TPD_SOURCE_DIR "/cases/paper2007/settle_3d_glass_poured.toml",
                                   {"particles.count=100", "particles.insert.region_min=[-0.018,-0.018,0.02]",
                                    R"(effects=["contact", "friction", "gravity", "conduction"])"});
  Scene fallen = build_scene(c);
  while (fallen.mechanics.time < 0.3) mechanics::advance(fallen.mechanics, 1000, mechanics::StepOptions{0.3});
  const mechanics::ContactGraph& before = mechanics::current_contacts(fallen.mechanics);
  ASSERT_GT(before.wall_contacts(), 10u);
  io::CheckpointData saved;
  capture_scene(fallen, saved);
  Scene back = build_scene(c);
  restore_scene(back, saved);
  const mechanics::ContactGraph& after = mechanics::current_contacts(back.mechanics);
  EXPECT_EQ(after.wall_contacts(), before.wall_contacts());
  EXPECT_EQ(after.i, before.i);
  EXPECT_EQ(after.j, before.j);
  // Its frame draws the flat walls' contacts as lines that end on the walls (check_lines).
  const fs::path dir = fs::temp_directory_path() / "tpd_frame_walls";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const LineCounts n = check_lines(back, write_frame(back, dir, "poured"));
  EXPECT_EQ(n.on_walls, before.wall_contacts());
  EXPECT_GT(n.sheared, 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tpd::coupling
