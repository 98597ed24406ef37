// Networks built by hand for the thermal tests: a chain between two isothermal walls, two grains,
// and a random polydisperse-like graph with a wide spread of time scales.
#pragma once
#include <random>

#include "thermal/heat_operator.hpp"

namespace tpd::test {

// n grains in a line, each link H [W/K], the first and last linked to walls 0 and 1 with H too.
inline thermal::HeatOperator chain(std::size_t n, double H, double C, double t_left, double t_right) {
  thermal::ConductanceNetwork net;
  net.nodes = n;
  net.walls = 2;
  for (std::uint32_t i = 0; i + 1 < n; ++i) net.edges.push_back({i, i + 1, H});
  net.wall_links.push_back({0, 0, H});
  net.wall_links.push_back({static_cast<std::uint32_t>(n - 1), 1, H});
  return thermal::HeatOperator(net, Eigen::VectorXd::Constant(static_cast<Eigen::Index>(n), C), {t_left, t_right});
}

// A random graph: each node linked to a few near neighbours (by index) with conductances and
// capacities spread over `decades` orders of magnitude; walls 0 (hot) and 1 (cold) touch a few nodes.
inline thermal::HeatOperator random_network(std::size_t n, double decades, std::uint64_t seed, double t_hot = 400.0,
                                            double t_cold = 300.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  thermal::ConductanceNetwork net;
  net.nodes = n;
  net.walls = 2;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t k = 1; k <= 3 && i + k < n; ++k)
      if (k == 1 || u(rng) < 0.5) net.edges.push_back({i, i + k, 1e-3 * std::pow(10.0, 0.5 * u(rng))});
  for (std::uint32_t i = 0; i < std::min<std::size_t>(n, 5); ++i) net.wall_links.push_back({i, 0, 1e-3});
  for (std::uint32_t i = 0; i < std::min<std::size_t>(n, 5); ++i)
    net.wall_links.push_back({static_cast<std::uint32_t>(n - 1 - i), 1, 1e-3});
  Eigen::VectorXd c(static_cast<Eigen::Index>(n));
  for (Eigen::Index i = 0; i < c.size(); ++i) c[i] = 1e-2 * std::pow(10.0, -decades * u(rng));
  return thermal::HeatOperator(net, c, {t_hot, t_cold});
}

}  // namespace tpd::test
