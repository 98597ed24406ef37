// Assembly of K = sum_c (k_n G^T G + B^T T B) over the touching contacts (mechanics/contact_stiffness.hpp),
// T the tangential stiffness of the contact (sticking, or sliding since the last move),
// and the move of the packing with its springs.
#include "mechanics/contact_stiffness.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "mechanics/contact_law.hpp"

namespace tpd::mechanics {
namespace {

using Mat3 = Eigen::Matrix3d;
using V3 = Eigen::Vector3d;

V3 e(const Vec3& v) { return {v.x, v.y, v.z}; }

Mat3 skew(const V3& n) {
  Mat3 m;
  m << 0.0, -n.z(), n.y(), n.z(), 0.0, -n.x(), -n.y(), n.x(), 0.0;
  return m;
}

// The tangential stiffness of one contact acting on its tangential displacement [N/m]: k_t P when sticking;
// when the last move met the Coulomb cap (rho > 1), k_t across the sliding direction t and a tenth of it
// along t. The tangent of sliding has none along t, only mu dF_n, a coupling that is not symmetric; a tenth
// keeps a grain whose contacts all slide from becoming a mechanism and still lets Newton move it most of the
// way (measured on the 150-grain 2D bed: 0.3 converged at about 0.9 per iteration, 0.1 at 0.55).
Mat3 tangential_stiffness(double k_t, const V3& n, const Vec3& spring, double rho) {
  const Mat3 P = Mat3::Identity() - n * n.transpose();
  const double h2 = dot(spring, spring);
  if (rho > 1.0 && h2 > 0.0) {
    const V3 t = e(spring) / std::sqrt(h2);
    return k_t * (P - 0.9 * (t * t.transpose()));
  }
  return k_t * P;
}

// Adds the lower triangle of the local matrix L (local indices mapped to coordinates by map, -1: none).
template <int Size>
void scatter(const Eigen::Matrix<double, Size, Size>& L, const int* map, std::vector<Eigen::Triplet<double>>& out) {
  for (int a = 0; a < Size; ++a) {
    if (map[a] < 0) continue;
    for (int b = 0; b < Size; ++b) {
      if (map[b] < 0 || map[b] > map[a]) continue;
      const double v = L(a, b);
      if (v != 0.0) out.emplace_back(map[a], map[b], v);
    }
  }
}

// Local index k (0..5: u_x, u_y, u_z, theta_x, theta_y, theta_z) of grain i -> coordinate, or -1.
void grain_map(const StaticDofs& dofs, std::size_t i, int* map) {
  for (int k = 0; k < 6; ++k) map[k] = -1;
  const auto& comps = dofs.components();
  for (std::size_t c = 0; c < comps.size(); ++c) map[comps[c]] = static_cast<int>(dofs.grain_offset(i) + c);
}

double hertz_force(const PairLaw& law, double r_star, double overlap) {
  return (4.0 / 3.0) * law.e_star * std::sqrt(r_star * overlap) * overlap;
}

// The spring after the move: into the new tangent plane, plus the tangential part of delta, capped.
// Returns rho = |k_t xi_trial| / (mu F_n) when the cap stopped it, else 0.
double carry_spring(Vec3& h, const Vec3& n, const Vec3& delta, const PairLaw& law, double r_star, double overlap) {
  h = into_tangent_plane(h, n);
  h += delta - dot(delta, n) * n;
  const double k_t = 8.0 * law.g_star * std::sqrt(r_star * overlap);  // [N/m]
  const double cap = law.friction * hertz_force(law, r_star, overlap);  // [N]
  const double f = k_t * norm(h);
  if (f > cap) {
    h *= f > 0.0 ? cap / f : 0.0;
    return cap > 0.0 ? f / cap : 0.0;
  }
  return 0.0;
}

}  // namespace

StaticDofs::StaticDofs(const MechanicsSystem& s) {
  components_ = s.model.dimension == 2 ? std::vector<int>{0, 1, 5} : std::vector<int>{0, 1, 2, 3, 4, 5};
  per_grain_ = static_cast<int>(components_.size());
  size_ = static_cast<std::size_t>(per_grain_) * s.particles.size();
  for (const PlaneWall& w : s.walls.planes) wall_dof_.push_back(w.motion == WallMotion::load ? static_cast<int>(size_++) : -1);
}

double SlipRecord::lookup(std::uint64_t key) const {
  const auto it = std::lower_bound(ratio.begin(), ratio.end(), key, [](const auto& a, std::uint64_t k) { return a.first < k; });
  return it != ratio.end() && it->first == key ? it->second : 1.0;
}

void assemble_stiffness(const MechanicsSystem& s, const StaticDofs& dofs, const SlipRecord& slips,
                        std::vector<Eigen::Triplet<double>>& out, Eigen::SparseMatrix<double>& K) {
  const Particles& p = s.particles;
  const NeighborList& nl = s.neighbors;
  const std::size_t n = p.size();
  const bool friction = s.model.friction;
  out.clear();
  for (std::size_t k = 0; k < dofs.size(); ++k) out.emplace_back(static_cast<int>(k), static_cast<int>(k), 0.0);
  int map[12];
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      const Vec3 d = p.position[j] - p.position[i];
      const double sum = p.radius[i] + p.radius[j];
      const double dist = norm(d);
      if (dist >= sum) continue;
      const double overlap = sum - dist;
      const V3 nv = e((1.0 / dist) * d);
      const PairLaw& law = s.laws(p.material[i], p.material[j]);
      const double r_star = p.radius[i] * p.radius[j] / sum;
      const double k_n = 1.5 * hertz_force(law, r_star, overlap) / overlap;  // [N/m]
      Eigen::Matrix<double, 1, 12> G = Eigen::Matrix<double, 1, 12>::Zero();
      G.segment<3>(0) = -nv.transpose();
      G.segment<3>(6) = nv.transpose();
      Eigen::Matrix<double, 12, 12> L = k_n * (G.transpose() * G);
      if (friction) {
        const double k_t = 8.0 * law.g_star * std::sqrt(r_star * overlap);
        const Mat3 T = tangential_stiffness(k_t, nv, nl.history[k], slips.lookup(pair_key(i, j)));
        const Mat3 P = Mat3::Identity() - nv * nv.transpose(), N = skew(nv);
        Eigen::Matrix<double, 3, 12> B;
        B << -P, (p.radius[i] - 0.5 * overlap) * N, P, (p.radius[j] - 0.5 * overlap) * N;
        L += B.transpose() * T * B;
      }
      grain_map(dofs, i, map);
      grain_map(dofs, j, map + 6);
      scatter<12>(L, map, out);
    }
  }
  const WallNeighbors& near = s.wall_neighbors;
  for (std::size_t w = 0; w < s.walls.count(); ++w) {
    for (std::uint32_t c = near.offset[w]; c < near.offset[w + 1]; ++c) {
      const std::size_t i = near.candidate[c];
      const auto [overlap, nrm] = s.walls.touch(w, p.position[i], p.radius[i]);  // [m], particle -> wall
      if (overlap <= 0.0) continue;
      const V3 nv = e(nrm);
      const PairLaw& law = s.laws(p.material[i], s.walls.law_index(w));
      const double r_star = p.radius[i];
      const double k_n = 1.5 * hertz_force(law, r_star, overlap) / overlap;
      Eigen::Matrix<double, 1, 7> G = Eigen::Matrix<double, 1, 7>::Zero();
      G.segment<3>(0) = -nv.transpose();
      G(6) = -1.0;  // the wall moving by s along n_w = -n closes the gap by s
      Eigen::Matrix<double, 7, 7> L = k_n * (G.transpose() * G);
      if (friction) {
        const double k_t = 8.0 * law.g_star * std::sqrt(r_star * overlap);
        const Mat3 T = tangential_stiffness(k_t, nv, s.wall_history[w * p.size() + i], slips.lookup(wall_key(i, w)));
        const Mat3 P = Mat3::Identity() - nv * nv.transpose(), N = skew(nv);
        Eigen::Matrix<double, 3, 7> B = Eigen::Matrix<double, 3, 7>::Zero();
        B.block<3, 3>(0, 0) = -P;
        B.block<3, 3>(0, 3) = (p.radius[i] - 0.5 * overlap) * N;
        L += B.transpose() * T * B;
      }
      grain_map(dofs, i, map);
      map[6] = s.walls.is_plane(w) ? dofs.wall(w) : -1;
      scatter<7>(L, map, out);
    }
  }
  K.resize(static_cast<Eigen::Index>(dofs.size()), static_cast<Eigen::Index>(dofs.size()));
  K.setFromTriplets(out.begin(), out.end());
}

void generalised_forces(const MechanicsSystem& s, const StaticDofs& dofs, const RestForces& rest, Eigen::VectorXd& R) {
  R.resize(static_cast<Eigen::Index>(dofs.size()));
  const auto& comps = dofs.components();
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const double g[6] = {rest.force[i].x, rest.force[i].y, rest.force[i].z, rest.torque[i].x, rest.torque[i].y, rest.torque[i].z};
    for (std::size_t c = 0; c < comps.size(); ++c) R[static_cast<Eigen::Index>(dofs.grain_offset(i) + c)] = g[comps[c]];
  }
  for (std::size_t w = 0; w < s.walls.planes.size(); ++w)
    if (dofs.wall(w) >= 0) R[dofs.wall(w)] = s.walls.planes[w].load + dot(rest.wall_force[w], s.walls.planes[w].normal);
}

void generalised_mass(const MechanicsSystem& s, const StaticDofs& dofs, Eigen::VectorXd& D) {
  D.resize(static_cast<Eigen::Index>(dofs.size()));
  const auto& comps = dofs.components();
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    for (std::size_t c = 0; c < comps.size(); ++c)
      D[static_cast<Eigen::Index>(dofs.grain_offset(i) + c)] = comps[c] < 3 ? s.particles.mass[i] : 1.0 / s.particles.inv_inertia[i];
  for (std::size_t w = 0; w < s.walls.planes.size(); ++w)
    if (dofs.wall(w) >= 0) D[dofs.wall(w)] = s.walls.planes[w].mass;
}

void apply_displacement(MechanicsSystem& s, const StaticDofs& dofs, const Eigen::VectorXd& q, SlipRecord& slips) {
  Particles& p = s.particles;
  const std::size_t n = p.size();
  const auto& comps = dofs.components();
  std::vector<Vec3> u(n), theta(n);
  for (std::size_t i = 0; i < n; ++i) {
    double g[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t c = 0; c < comps.size(); ++c) g[comps[c]] = q[static_cast<Eigen::Index>(dofs.grain_offset(i) + c)];
    u[i] = {g[0], g[1], g[2]};
    theta[i] = {g[3], g[4], g[5]};
    p.position[i] += u[i];
  }
  std::vector<Vec3> wall_move(s.walls.planes.size());
  for (std::size_t w = 0; w < s.walls.planes.size(); ++w) {
    if (dofs.wall(w) < 0) continue;
    wall_move[w] = q[dofs.wall(w)] * s.walls.planes[w].normal;
    s.walls.planes[w].point += wall_move[w];
  }
  s.forces_valid = false;
  slips.ratio.clear();
  if (!s.model.friction) return;
  NeighborList& nl = s.neighbors;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      const Vec3 d = p.position[j] - p.position[i];
      const double sum = p.radius[i] + p.radius[j];
      const double dist = norm(d);
      if (dist >= sum) {
        nl.history[k] = Vec3{};
        continue;
      }
      const Vec3 nrm = (1.0 / dist) * d;
      const double overlap = sum - dist;
      const double ri_c = p.radius[i] - 0.5 * overlap, rj_c = p.radius[j] - 0.5 * overlap;
      const Vec3 delta = u[j] - u[i] + cross(theta[j], -rj_c * nrm) - cross(theta[i], ri_c * nrm);
      const double rho = carry_spring(nl.history[k], nrm, delta, s.laws(p.material[i], p.material[j]),
                                      p.radius[i] * p.radius[j] / sum, overlap);
      if (rho > 0.0) slips.ratio.emplace_back(pair_key(i, j), rho);
    }
  }
  const WallNeighbors& near = s.wall_neighbors;
  for (std::size_t w = 0; w < s.walls.count(); ++w) {
    const Vec3 wall_u = s.walls.is_plane(w) ? wall_move[w] : Vec3{};  // [m] the wall's own move
    for (std::uint32_t c = near.offset[w]; c < near.offset[w + 1]; ++c) {
      const std::size_t i = near.candidate[c];
      Vec3& h = s.wall_history[w * n + i];
      const auto [overlap, nrm] = s.walls.touch(w, p.position[i], p.radius[i]);
      if (overlap <= 0.0) {
        h = Vec3{};
        continue;
      }
      const double r_c = p.radius[i] - 0.5 * overlap;
      const Vec3 delta = wall_u - u[i] - cross(theta[i], r_c * nrm);
      const double rho = carry_spring(h, nrm, delta, s.laws(p.material[i], s.walls.law_index(w)), p.radius[i], overlap);
      if (rho > 0.0) slips.ratio.emplace_back(wall_key(i, w), rho);
    }
  }
  std::sort(slips.ratio.begin(), slips.ratio.end());
}

}  // namespace tpd::mechanics
