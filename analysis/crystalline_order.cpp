// The ten Wolde bond-order test and the contact fabric (analysis/crystalline_order.hpp). Y_6^m from the
// standard library's std::sph_legendre (Y_l^m(theta, 0) for m >= 0), Y_l^-m = (-1)^m conj(Y_l^m).
#include "analysis/crystalline_order.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace tpd::analysis {

using mechanics::Vec3;

namespace {

constexpr int l6 = 6;
using Q6 = std::array<std::complex<double>, 2 * l6 + 1>;  // m = -6..6 at index m + 6

// Adds Y_6^m(d / |d|) for every m.
void add_harmonics(const Vec3& d, Q6& q) {
  const double r = norm(d);
  const double theta = std::acos(std::clamp(d.z / r, -1.0, 1.0));
  const double phi = std::atan2(d.y, d.x);
  for (int m = 0; m <= l6; ++m) {
    const double p = std::sph_legendre(l6, m, theta);
    const std::complex<double> y = p * std::polar(1.0, m * phi);
    q[static_cast<std::size_t>(l6 + m)] += y;
    if (m > 0) q[static_cast<std::size_t>(l6 - m)] += (m % 2 ? -1.0 : 1.0) * std::conj(y);
  }
}

// Pairs (i < j) within factor (r_i + r_j), through a cell list of edge factor * 2 r_max.
std::vector<std::pair<std::uint32_t, std::uint32_t>> near_pairs(const std::vector<Vec3>& x, const std::vector<double>& r,
                                                                double factor) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  const std::size_t n = x.size();
  if (n < 2) return out;
  Vec3 lo = x.front(), hi = x.front();
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    lo = {std::min(lo.x, x[i].x), std::min(lo.y, x[i].y), std::min(lo.z, x[i].z)};
    hi = {std::max(hi.x, x[i].x), std::max(hi.y, x[i].y), std::max(hi.z, x[i].z)};
    r_max = std::max(r_max, r[i]);
  }
  double h = std::max(2.0 * factor * r_max, 1e-300);  // [m] cell edge, grown until at most 8 N + 64 cells
  auto cells = [&](double extent) { return std::max<long>(1, static_cast<long>(std::min(extent / h, 1e6)) + 1); };
  long nx = cells(hi.x - lo.x), ny = cells(hi.y - lo.y), nz = cells(hi.z - lo.z);
  while (static_cast<double>(nx) * ny * nz > 8.0 * static_cast<double>(n) + 64.0) {
    h *= 1.5;
    nx = cells(hi.x - lo.x), ny = cells(hi.y - lo.y), nz = cells(hi.z - lo.z);
  }
  auto index = [&](double v, double l, long count) {
    return static_cast<long>(std::clamp((v - l) / h, 0.0, static_cast<double>(count - 1)));
  };
  std::vector<std::vector<std::uint32_t>> bins(static_cast<std::size_t>(nx * ny * nz));
  std::vector<long> cx(n), cy(n), cz(n);
  for (std::size_t i = 0; i < n; ++i) {
    cx[i] = index(x[i].x, lo.x, nx), cy[i] = index(x[i].y, lo.y, ny), cz[i] = index(x[i].z, lo.z, nz);
    bins[static_cast<std::size_t>((cz[i] * ny + cy[i]) * nx + cx[i])].push_back(static_cast<std::uint32_t>(i));
  }
  for (std::size_t i = 0; i < n; ++i)
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          const long a = cx[i] + dx, b = cy[i] + dy, c = cz[i] + dz;
          if (a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz) continue;
          for (std::uint32_t j : bins[static_cast<std::size_t>((c * ny + b) * nx + a)]) {
            if (j <= i) continue;
            const double reach = factor * (r[i] + r[j]);
            const Vec3 d = x[j] - x[i];
            if (dot(d, d) < reach * reach) out.emplace_back(static_cast<std::uint32_t>(i), j);
          }
        }
  return out;
}

}  // namespace

double CrystallineOrder::fraction(const std::vector<std::uint8_t>& among) const {
  std::size_t n = 0, k = 0;
  for (std::size_t i = 0; i < crystalline.size() && i < among.size(); ++i)
    if (among[i]) ++n, k += crystalline[i];
  return n ? static_cast<double>(k) / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

CrystallineOrder crystalline_order(const std::vector<Vec3>& position, const std::vector<double>& radius,
                                   double neighbour_factor, double bond_threshold, int min_bonds) {
  const std::size_t n = position.size();
  const auto pairs = near_pairs(position, radius, neighbour_factor);
  std::vector<Q6> q(n);
  for (Q6& v : q) v.fill({0.0, 0.0});
  std::vector<int> bonds(n, 0);
  for (const auto& [i, j] : pairs) {
    add_harmonics(position[j] - position[i], q[i]);
    add_harmonics(position[i] - position[j], q[j]);
    ++bonds[i], ++bonds[j];
  }
  CrystallineOrder out;
  out.q6.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {  // q6 from q6m / N_b, then the unit vector (where N_b cancels)
    double s = 0.0;
    for (const auto& c : q[i]) s += std::norm(c);
    if (s <= 0.0) continue;
    out.q6[i] = std::sqrt(4.0 * M_PI / 13.0 * s) / bonds[i];
    for (auto& c : q[i]) c /= std::sqrt(s);
  }
  out.solid_bonds.assign(n, 0);
  out.crystalline.assign(n, 0);
  for (const auto& [i, j] : pairs) {
    double dot6 = 0.0;
    for (std::size_t m = 0; m < q[i].size(); ++m) dot6 += (q[i][m] * std::conj(q[j][m])).real();
    if (dot6 > bond_threshold) ++out.solid_bonds[i], ++out.solid_bonds[j];
  }
  for (std::size_t i = 0; i < n; ++i)
    if (out.solid_bonds[i] >= min_bonds) out.crystalline[i] = 1, ++out.count;
  return out;
}

Fabric contact_fabric(const std::vector<Vec3>& position, const std::vector<std::pair<std::int64_t, std::int64_t>>& pairs) {
  Fabric f;
  Eigen::Matrix3d F = Eigen::Matrix3d::Zero();
  for (const auto& [i, j] : pairs) {
    if (i < 0 || j < 0) continue;  // a wall contact
    Vec3 d = position[static_cast<std::size_t>(j)] - position[static_cast<std::size_t>(i)];
    const double len = norm(d);
    if (len == 0.0) continue;
    const Eigen::Vector3d nv(d.x / len, d.y / len, d.z / len);
    F += nv * nv.transpose();
    ++f.contacts;
  }
  if (f.contacts) F /= static_cast<double>(f.contacts);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) f.tensor[a][b] = F(a, b);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(F);
  for (int a = 0; a < 3; ++a) f.eigenvalues[a] = es.eigenvalues()[a];
  return f;
}

}  // namespace tpd::analysis
