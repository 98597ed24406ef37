// The ten Wolde crystalline test and the contact fabric (analysis/crystalline_order.hpp): Steinhardt's q6
// of the perfect lattices against their known values (fcc 0.57452, hcp 0.48476, simple cubic 0.35355, to
// 1e-4); every grain of a perfect fcc and hcp block away from its surface is crystalline; a random packing
// (random sequential insertion at phi 0.3) has under 5 % crystalline grains; the fabric of fcc contacts is
// isotropic (1/3 each, to 1e-12) and that of a vertical chain is (0, 0, 1).
#include <gtest/gtest.h>

#include <random>

#include "analysis/crystalline_order.hpp"
#include "mechanics/packing.hpp"

namespace tpd::test {
namespace {

using mechanics::Vec3;

std::vector<Vec3> fcc(int cells, double a) {
  std::vector<Vec3> x;
  const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k)
        for (const Vec3& b : basis) x.push_back(a * Vec3{i + b.x, j + b.y, k + b.z});
  return x;
}

// Grains at least `margin` inside the block's bounding box.
std::vector<std::uint8_t> interior(const std::vector<Vec3>& x, double margin) {
  Vec3 lo = x.front(), hi = x.front();
  for (const Vec3& p : x) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  std::vector<std::uint8_t> in(x.size(), 0);
  for (std::size_t i = 0; i < x.size(); ++i)
    in[i] = x[i].x > lo.x + margin && x[i].y > lo.y + margin && x[i].z > lo.z + margin && x[i].x < hi.x - margin &&
            x[i].y < hi.y - margin && x[i].z < hi.z - margin;
  return in;
}

TEST(CrystallineOrder, PerfectFccIsCrystallineWithItsKnownQ6) {
  const double d = 1e-3, a = d * std::sqrt(2.0);  // touching spheres: nearest distance a / sqrt 2 = d
  const std::vector<Vec3> x = fcc(6, a);
  const std::vector<double> r(x.size(), 0.5 * d);
  const analysis::CrystallineOrder o = analysis::crystalline_order(x, r);
  const auto in = interior(x, 1.1 * d);
  ASSERT_GT(std::count(in.begin(), in.end(), 1), 100);
  EXPECT_DOUBLE_EQ(o.fraction(in), 1.0);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (in[i]) {
      ASSERT_NEAR(o.q6[i], 0.57452, 1e-4) << i;
    }
}

TEST(CrystallineOrder, PerfectHcpAndSimpleCubic) {
  const double d = 1e-3;
  mechanics::LatticeSpec hcp;
  hcp.kind = mechanics::LatticeKind::hcp;
  hcp.spacing = d;
  hcp.region_min = {0, 0, 0};
  hcp.region_max = {10 * d, 10 * d, 10 * d};
  const std::vector<Vec3> x = mechanics::lattice_sites(hcp, 100000, 1, [](const Vec3&) { return true; });
  const std::vector<double> r(x.size(), 0.5 * d);
  const analysis::CrystallineOrder o = analysis::crystalline_order(x, r);
  const auto in = interior(x, 1.5 * d);
  ASSERT_GT(std::count(in.begin(), in.end(), 1), 100);
  EXPECT_DOUBLE_EQ(o.fraction(in), 1.0);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (in[i]) {
      ASSERT_NEAR(o.q6[i], 0.48476, 1e-4) << i;
    }
  // Simple cubic: 6 neighbours per grain, q6 = 0.35355; fewer than 7 bonds, so never crystalline.
  std::vector<Vec3> sc;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) sc.push_back(d * Vec3{double(i), double(j), double(k)});
  const analysis::CrystallineOrder c = analysis::crystalline_order(sc, std::vector<double>(sc.size(), 0.5 * d));
  const auto sc_in = interior(sc, 0.5 * d);
  for (std::size_t i = 0; i < sc.size(); ++i)
    if (sc_in[i]) {
      ASSERT_NEAR(c.q6[i], 0.35355, 1e-4) << i;
    }
  EXPECT_EQ(c.count, 0u);
}

TEST(CrystallineOrder, ARandomPackingIsNotCrystalline) {
  // Random sequential insertion of equal spheres in a box up to phi = 0.3.
  const double d = 1e-3, L = 12 * d;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.5 * d, L - 0.5 * d);
  std::vector<Vec3> x;
  const std::size_t target = static_cast<std::size_t>(0.3 * L * L * L / (M_PI / 6 * d * d * d));
  for (long attempt = 0; attempt < 5000000 && x.size() < target; ++attempt) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    bool free = true;
    for (const Vec3& q : x)
      if (dot(p - q, p - q) < d * d) {
        free = false;
        break;
      }
    if (free) x.push_back(p);
  }
  ASSERT_EQ(x.size(), target);
  const analysis::CrystallineOrder o = analysis::crystalline_order(x, std::vector<double>(x.size(), 0.5 * d));
  EXPECT_LT(o.fraction(std::vector<std::uint8_t>(x.size(), 1)), 0.05);
}

TEST(ContactFabric, IsotropicForFccAndUniaxialForAChain) {
  const double d = 1e-3, a = d * std::sqrt(2.0);
  const std::vector<Vec3> x = fcc(4, a);
  std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      if (std::abs(norm(x[j] - x[i]) - d) < 1e-9 * d) pairs.emplace_back(i, j);
  const analysis::Fabric f = analysis::contact_fabric(x, pairs);
  ASSERT_GT(f.contacts, 100u);
  for (double e : f.eigenvalues) EXPECT_NEAR(e, 1.0 / 3.0, 1e-12);
  const std::vector<Vec3> chain = {{0, 0, 0}, {0, 0, d}, {0, 0, 2 * d}};
  const analysis::Fabric c = analysis::contact_fabric(chain, {{0, 1}, {1, 2}, {0, -1}});
  EXPECT_EQ(c.contacts, 2u);
  EXPECT_NEAR(c.eigenvalues[0], 0.0, 1e-15);
  EXPECT_NEAR(c.eigenvalues[2], 1.0, 1e-15);
  EXPECT_NEAR(c.tensor[2][2], 1.0, 1e-15);
}

}  // namespace
}  // namespace tpd::test
