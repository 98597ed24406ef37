// The Verlet list from the cell list finds every overlapping pair a brute-force O(N^2) search finds,
// through many rebuilds of a moving, growing system, and carries the tangential history over; the
// contact graph's wall contacts from the walls' candidate lists are those a scan of every grain finds.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "mechanics/neighbor_list.hpp"
#include "mechanics/contact_graph.hpp"
#include "mechanics/verlet_stepper.hpp"
#include "test_support.hpp"

namespace tpd::test {
namespace {

using namespace mechanics;

std::set<std::pair<std::uint32_t, std::uint32_t>> brute_force_contacts(const Particles& p) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j)
      if (norm(p.position[j] - p.position[i]) < p.radius[i] + p.radius[j]) out.insert({i, j});
  return out;
}

TEST(NeighborList, FindsEveryContactThroughRebuilds) {
  const Material m = glass();
  MechanicsSystem s = make_system(m, 0.8, m.friction, ForceModel{3, true, true}, 1, 2e-4);
  s.walls.planes.push_back(plane("floor", {0, 0, 0}, {0, 0, 1}, 1));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 300; ++i)
    s.particles.add({0.02 * u(rng), 0.02 * u(rng), 0.002 + 0.04 * u(rng)}, 0.6e-3 + 0.8e-3 * u(rng), m.density, 0);
  // Let random overlaps blow apart and the grains rain down onto the floor.
  s.dt = 2e-7;
  for (int block = 0; block < 40; ++block) {
    advance(s, 500, StepOptions{0.2});
    const auto expected = brute_force_contacts(s.particles);
    std::set<std::pair<std::uint32_t, std::uint32_t>> found;
    const ContactGraph g = build_contact_graph(s);
    for (std::size_t k = 0; k < g.pairs; ++k) found.insert({g.i[k], static_cast<std::uint32_t>(g.j[k])});
    ASSERT_EQ(found, expected) << "block " << block;
    // Grow every grain a little (thermal expansion later does this): the list must notice.
    for (std::size_t i = 0; i < s.particles.size(); ++i) s.particles.set_radius(i, s.particles.radius[i] * 1.0005);
  }
  EXPECT_GT(s.neighbors.rebuilds(), 5u);
}

// The graph the run reads takes the walls' contacts from their candidate lists: the same contacts, in the
// same order and with the same bits, as a scan of every grain against every wall; built once per state.
TEST(ContactGraph, WallCandidatesFindWhatAScanFinds) {
  const Material m = glass();
  MechanicsSystem s = make_system(m, 0.8, m.friction, ForceModel{3, true, true}, 1, 2e-4);
  s.walls.planes.push_back(plane("floor", {0, 0, 0}, {0, 0, 1}, 1));
  s.walls.planes.push_back(plane("side", {0.02, 0, 0}, {-1, 0, 0}, 1));
  CylinderWall drum;
  drum.name = "drum";
  drum.axis_x = drum.axis_y = 0.01;
  drum.radius = 0.0105;
  drum.law_index = 1;
  s.walls.cylinders.push_back(drum);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 400; ++i)
    s.particles.add({0.02 * u(rng), 0.02 * u(rng), 0.004 * u(rng)}, 0.6e-3 + 0.4e-3 * u(rng), m.density, 0);
  s.dt = 2e-7;
  std::size_t wall_contacts = 0;
  for (int block = 0; block < 10; ++block) {
    advance(s, 200, StepOptions{0.2});
    const ContactGraph& cached = current_contacts(s);
    MechanicsSystem scanned = s;
    scanned.forces_valid = false;  // no trust in the candidate lists: every grain against every wall
    const ContactGraph full = build_contact_graph(scanned);
    ASSERT_EQ(cached.size(), full.size()) << "block " << block;
    ASSERT_EQ(cached.pairs, full.pairs);
    EXPECT_EQ(cached.i, full.i);
    EXPECT_EQ(cached.j, full.j);
    EXPECT_EQ(cached.overlap, full.overlap);
    EXPECT_EQ(cached.normal_force, full.normal_force);
    wall_contacts += cached.wall_contacts();
    EXPECT_EQ(s.contacts_at, s.state_revision);
    EXPECT_EQ(&current_contacts(s), &cached);  // the same state: not built again
  }
  EXPECT_GT(wall_contacts, 30u);   // the walls are touched, so the comparison says something
  EXPECT_LT(s.wall_neighbors.candidate.size(), s.particles.size());  // and the candidates are a few grains
}

TEST(NeighborList, RebuildKeepsTangentialHistoryOfListedPairs) {
  Particles p;
  p.add({0, 0, 0}, 1e-3, 2500, 0);
  p.add({1.9e-3, 0, 0}, 1e-3, 2500, 0);
  p.add({0, 1.9e-3, 0}, 1e-3, 2500, 0);
  NeighborList nl(1e-4, true);
  nl.rebuild(p);
  ASSERT_EQ(nl.partner.size(), 2u);
  nl.history[0] = {1, 2, 3};
  nl.history[1] = {4, 5, 6};
  p.position[2] = {0, 5e-3, 0};  // pair (0, 2) leaves the list
  nl.rebuild(p);
  ASSERT_EQ(nl.partner.size(), 1u);
  EXPECT_EQ(nl.partner[0], 1u);
  EXPECT_EQ(nl.history[0].x, 1);
  EXPECT_EQ(nl.history[0].z, 3);
}

TEST(NeighborList, WithoutFrictionNoHistoryIsAllocated) {
  const Material m = glass();
  MechanicsSystem s = make_system(m, 0.8, 0.0, ForceModel{3, false, false});
  s.particles.add({0, 0, 0}, 1e-3, m.density, 0);
  s.particles.add({1.9e-3, 0, 0}, 1e-3, m.density, 0);
  advance(s, 10);
  EXPECT_EQ(s.neighbors.partner.size(), 1u);
  EXPECT_TRUE(s.neighbors.history.empty());
  EXPECT_TRUE(s.wall_history.empty());
}

}  // namespace
}  // namespace tpd::test
