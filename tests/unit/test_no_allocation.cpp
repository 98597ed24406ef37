// While the contacts join the same grains, one graph update of a macro-step allocates nothing: the
// contact graph into its buffers, the conductance network into its buffers, the heat operator refilled
// in place and the wall temperatures compared in place (global operator new counted over the update,
// after a first update has sized the operator's scratch).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "mechanics/contact_graph.hpp"
#include "mechanics/verlet_stepper.hpp"
#include "test_support.hpp"
#include "thermal/conductance_network.hpp"
#include "thermal/heat_operator.hpp"

namespace {
std::atomic<long> allocations{0};
}  // namespace

// The counting operator new takes its memory from malloc, so the deletes give it back with free (GCC's
// -Wmismatched-new-delete cannot see that they pair).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace tpd::test {
namespace {

using namespace mechanics;

TEST(NoAllocation, AGraphUpdateOnTheSamePatternAllocatesNothing) {
  const Material m = glass();
  MechanicsSystem s = make_system(m, 0.5, 0.3, ForceModel{3, true, false}, 2, 2e-4);
  s.walls.planes.push_back(plane("floor", {0, 0, 0}, {0, 0, 1}, 1));
  const double r = 1e-3;
  for (int i = 0; i < 6; ++i)  // a column of grains pressed into each other and onto the floor
    s.particles.add({0, 0, r - 1e-6 + i * (2 * r - 2e-6)}, r, m.density, 0);
  advance(s, 0);
  ContactGraph graph;
  build_contact_graph(s, graph);
  ASSERT_EQ(graph.pairs, 5u);
  ASSERT_EQ(graph.wall_contacts(), 1u);
  const std::vector<double> conductivity = {m.conductivity};
  const std::vector<thermal::WallConduction> walls = {{true, 0.0}, {true, 0.0}};
  thermal::ConductanceNetwork network;
  thermal::build_network(graph, s.particles.material, conductivity, walls, network);
  thermal::HeatOperator op(network, Eigen::VectorXd::Constant(6, 1e-2), {400.0, 300.0});
  const std::vector<double> wall_temperature = {400.0, 300.0};

  // The grains grow a little (expansion): new overlaps, the same contacts. The first update sizes the
  // operator's scratch (its slot cursors); the second must allocate nothing.
  for (int update = 0; update < 2; ++update) {
    for (std::size_t i = 0; i < s.particles.size(); ++i) s.particles.set_radius(i, s.particles.radius[i] * (1.0 + 1e-5));
    s.forces_valid = false;
    const long before = allocations.load();
    build_contact_graph(s, graph);
    thermal::build_network(graph, s.particles.material, conductivity, walls, network);
    const thermal::Change change = op.set_network(network);
    const thermal::Change walls_change = op.set_wall_temperatures(wall_temperature);
    const long during = allocations.load() - before;
    EXPECT_EQ(change, thermal::Change::values);
    EXPECT_EQ(walls_change, thermal::Change::none);
    if (update == 1) {
      EXPECT_EQ(during, 0) << "allocations in one graph update";
    }
  }
  EXPECT_GT(network.edges.front().conductance, 0.0);
}

}  // namespace
}  // namespace tpd::test
