// The Verlet list from the cell list finds every overlapping pair a brute-force O(N^2) search finds,
// through many rebuilds of a moving, growing system, and carries the tangential history over.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "mechanics/neighbor_list.hpp"
#include "mechanics/observables.hpp"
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
    for (const ContactRecord& c : collect_contacts(s))
      if (c.j >= 0) found.insert({c.i, static_cast<std::uint32_t>(c.j)});
    ASSERT_EQ(found, expected) << "block " << block;
    // Grow every grain a little (thermal expansion later does this): the list must notice.
    for (std::size_t i = 0; i < s.particles.size(); ++i) s.particles.set_radius(i, s.particles.radius[i] * 1.0005);
  }
  EXPECT_GT(s.neighbors.rebuilds(), 5u);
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
