// Newton steps on the tangent stiffness (mechanics/newton_relaxation.hpp): SimplicialLDLT up to 20000
// coordinates, CHOLMOD's supernodal Cholesky beyond, the symbolic analysis kept while K's pattern holds.
#include "mechanics/newton_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mechanics/contact_stiffness.hpp"
#include "mechanics/fire_relaxation.hpp"
#include "numerics/spd_solver.hpp"

namespace tpd::mechanics {
namespace {

constexpr double regularisation = 1e-6;  // [-] lambda D against the softest touching coordinate's K_ii
constexpr double weak_load = 20.0;        // [-] contact load below this many weights: not skeleton

// The overlap [m] at which a Hertz contact carries the force f [N]: d = (3 f / (4 E* sqrt(R*)))^(2/3).
double overlap_for(const PairLaw& law, double r_star, double f) {
  return std::pow(3.0 * f / (4.0 * law.e_star * std::sqrt(r_star)), 2.0 / 3.0);
}

struct PatternCache {
  std::vector<int> outer, inner;
  bool same(const Eigen::SparseMatrix<double>& K) {
    const bool equal = static_cast<Eigen::Index>(outer.size()) == K.outerSize() + 1 &&
                       static_cast<Eigen::Index>(inner.size()) == K.nonZeros() &&
                       std::equal(outer.begin(), outer.end(), K.outerIndexPtr()) &&
                       std::equal(inner.begin(), inner.end(), K.innerIndexPtr());
    if (!equal) {
      outer.assign(K.outerIndexPtr(), K.outerIndexPtr() + K.outerSize() + 1);
      inner.assign(K.innerIndexPtr(), K.innerIndexPtr() + K.nonZeros());
    }
    return equal;
  }
};

// The step's parts that limit_step scales: each grain's move u [m] and driving force |F_i| [N], each load-
// driven plane's move along its normal [m], and the scales (1: the whole step).
struct StepScales {
  std::vector<double> grain, wall;
  std::vector<Vec3> u;
  std::vector<double> drive;
  std::vector<double> wall_move;
  bool changed = false;

  // Scales a pair (grain-grain or grain-wall) whose closing [m] exceeds its limit.
  void hold(double& a, double& b, double closing, double limit) {
    if (closing <= limit * (1.0 + 1e-9)) return;
    const double f = limit / closing;
    a *= f;
    b *= f;
    changed = true;
  }
};

// No grain (and no wall) moves by more than a quarter of the skin.
StepScales move_limits(const MechanicsSystem& s, const StaticDofs& dofs, const Eigen::VectorXd& R, const Eigen::VectorXd& q) {
  const Particles& p = s.particles;
  const std::size_t n = p.size(), planes = s.walls.planes.size();
  const auto& comps = dofs.components();
  const double max_move = 0.25 * s.neighbors.skin();  // [m]
  StepScales sc{std::vector<double>(n, 1.0), std::vector<double>(planes, 1.0), std::vector<Vec3>(n),
                std::vector<double>(n), std::vector<double>(planes, 0.0)};
  for (std::size_t i = 0; i < n; ++i) {
    double g[6] = {0, 0, 0, 0, 0, 0}, f[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t c = 0; c < comps.size(); ++c) {
      g[comps[c]] = q[static_cast<Eigen::Index>(dofs.grain_offset(i) + c)];
      f[comps[c]] = R[static_cast<Eigen::Index>(dofs.grain_offset(i) + c)];
    }
    sc.u[i] = {g[0], g[1], g[2]};
    sc.drive[i] = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    const double move = std::max(norm(sc.u[i]), p.radius[i] * std::sqrt(g[3] * g[3] + g[4] * g[4] + g[5] * g[5]));
    if (move > max_move) sc.grain[i] = max_move / move;
  }
  for (std::size_t w = 0; w < planes; ++w) {
    if (dofs.wall(w) < 0) continue;
    sc.wall_move[w] = q[dofs.wall(w)];
    if (std::abs(sc.wall_move[w]) > max_move) sc.wall[w] = max_move / std::abs(sc.wall_move[w]);
  }
  return sc;
}

// The closing allowed to a pair at distance gap (< 0: overlap) whose driving force would need drive_overlap.
double allowed(double gap, double drive_overlap) {
  return gap > 0.0 ? gap + drive_overlap : std::numeric_limits<double>::infinity();
}

void hold_pairs(const MechanicsSystem& s, StepScales& sc) {
  const Particles& p = s.particles;
  const NeighborList& nl = s.neighbors;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::uint32_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      const Vec3 d = p.position[j] - p.position[i];
      const double dist = norm(d);
      const double closing = -dot(d, sc.grain[j] * sc.u[j] - sc.grain[i] * sc.u[i]) / dist;  // [m]
      if (!(closing > 0.0)) continue;
      const double sum = p.radius[i] + p.radius[j];
      const double r_star = p.radius[i] * p.radius[j] / sum;
      const double limit =
          allowed(dist - sum, overlap_for(s.laws(p.material[i], p.material[j]), r_star, std::max(sc.drive[i], sc.drive[j])));
      sc.hold(sc.grain[i], sc.grain[j], closing, limit);
    }
  }
}

void hold_walls(const MechanicsSystem& s, const StaticDofs& dofs, StepScales& sc) {
  const Particles& p = s.particles;
  const WallNeighbors& near = s.wall_neighbors;
  for (std::size_t w = 0; w < s.walls.count(); ++w) {
    const bool plane = s.walls.is_plane(w);
    const double wall_closing = plane ? sc.wall[w] * sc.wall_move[w] : 0.0;  // [m] a load-driven plane's own move
    for (std::uint32_t c = near.offset[w]; c < near.offset[w + 1]; ++c) {
      const std::size_t i = near.candidate[c];
      const auto [overlap, toward] = s.walls.touch(w, p.position[i], p.radius[i]);
      if (!plane && dot(toward, toward) == 0.0) continue;  // on the cylinder's axis
      const double gap = -overlap;
      const double closing = dot(sc.grain[i] * sc.u[i], toward) + wall_closing;  // [m]
      if (!(closing > 0.0)) continue;
      const double limit = allowed(gap, overlap_for(s.laws(p.material[i], s.walls.law_index(w)), p.radius[i], sc.drive[i]));
      double fixed_wall = 1.0;
      sc.hold(sc.grain[i], plane && dofs.wall(w) >= 0 ? sc.wall[w] : fixed_wall, closing, limit);
    }
  }
}

// Scales q grain by grain (and wall by wall) as the header says. The scales only fall, and a pair's closing
// is judged with the scales already set, so a grain held back by one neighbour also holds back those that
// were to move with it: repeated until no pair closes by more than its limit.
void limit_step(const MechanicsSystem& s, const StaticDofs& dofs, const Eigen::VectorXd& R, Eigen::VectorXd& q) {
  StepScales sc = move_limits(s, dofs, R, q);
  for (int pass = 0; pass < 50; ++pass) {
    sc.changed = false;
    hold_pairs(s, sc);
    hold_walls(s, dofs, sc);
    if (!sc.changed) break;
  }
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (sc.grain[i] < 1.0) q.segment(static_cast<Eigen::Index>(dofs.grain_offset(i)), dofs.per_grain()) *= sc.grain[i];
  for (std::size_t w = 0; w < s.walls.planes.size(); ++w)
    if (dofs.wall(w) >= 0) q[dofs.wall(w)] *= sc.wall[w];
}

// How many bodies (grains and walls) each grain touches now.
std::vector<int> touching_counts(const MechanicsSystem& s) {
  const Particles& p = s.particles;
  std::vector<int> touching(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = s.neighbors.offset[i]; k < s.neighbors.offset[i + 1]; ++k) {
      const std::uint32_t j = s.neighbors.partner[k];
      const double sum = p.radius[i] + p.radius[j];
      const Vec3 d = p.position[j] - p.position[i];
      if (dot(d, d) < sum * sum) {
        ++touching[i];
        ++touching[j];
      }
    }
  for (std::size_t w = 0; w < s.walls.count(); ++w)
    for (std::uint32_t c = s.wall_neighbors.offset[w]; c < s.wall_neighbors.offset[w + 1]; ++c) {
      const std::size_t i = s.wall_neighbors.candidate[c];
      if (s.walls.overlap(w, p.position[i], p.radius[i]) > 0.0) ++touching[i];
    }
  return touching;
}

}  // namespace

bool newton_steps(MechanicsSystem& s, const RelaxOptions& options, RelaxResult& r) {
  Particles& p = s.particles;
  std::fill(p.velocity.begin(), p.velocity.end(), Vec3{});
  std::fill(p.angular_velocity.begin(), p.angular_velocity.end(), Vec3{});
  for (PlaneWall& w : s.walls.planes) w.normal_velocity = 0.0;
  const double tol = options.force_tolerance;
  const StaticDofs dofs(s);
  RestForces rest;
  Eigen::VectorXd D, R, q;
  Eigen::SparseMatrix<double> K;
  std::vector<Eigen::Triplet<double>> triplets;
  SlipRecord slips;
  PatternCache pattern;
  generalised_mass(s, dofs, D);
  auto solver = numerics::make_spd_solver(dofs.size() <= 20000 ? numerics::SpdSolverKind::ldlt : numerics::SpdSolverKind::cholmod, 1e-10);
  const double g = norm(s.gravity);
  std::vector<int> touching;
  // The skeleton: grains touching two bodies or more whose contacts carry more than weak_load weights, and the
  // load-driven walls. Its largest ratio is what the global steps are judged by.
  auto skeleton_ratio = [&]() {
    double u = 0.0;
    for (std::size_t i = 0; i < p.mobile; ++i)  // a glued grain is held by its wall, never balanced
      if (touching[i] >= 2 && rest.contact_load[i] >= weak_load * p.mass[i] * g) u = std::max(u, grain_ratio(s, rest, i));
    for (std::size_t w = 0; w < s.walls.planes.size(); ++w) u = std::max(u, wall_ratio(s, rest, w));
    return u;
  };
  while (true) {
    if (balance_reached_or_stopped(s, options, rest, r)) return true;
    touching = touching_counts(s);
    const double skeleton = skeleton_ratio();
    if (skeleton <= tol || r.iterations >= options.max_iterations) break;
    ++r.iterations;
    assemble_stiffness(s, dofs, slips, triplets, K);
    const Eigen::VectorXd diagonal = K.diagonal();
    double softest = std::numeric_limits<double>::infinity(), stiffest = 0.0;  // [1/s^2] K_ii / D_ii where K_ii > 0
    for (Eigen::Index k = 0; k < diagonal.size(); ++k)
      if (diagonal[k] > 0.0) {
        softest = std::min(softest, diagonal[k] / D[k]);
        stiffest = std::max(stiffest, diagonal[k] / D[k]);
      }
    if (!std::isfinite(softest)) softest = stiffest = 1.0 / (s.dt * s.dt);
    Eigen::VectorXd shift = (regularisation * softest) * D;
    // A grain touching one body or none has a mechanism the linearisation cannot place: held in this step.
    for (std::size_t i = 0; i < p.size(); ++i)
      if (touching[i] < 2)
        shift.segment(static_cast<Eigen::Index>(dofs.grain_offset(i)), dofs.per_grain()) =
            (1e6 * stiffest) * D.segment(static_cast<Eigen::Index>(dofs.grain_offset(i)), dofs.per_grain());
    K.diagonal() += shift;
    generalised_forces(s, dofs, rest, R);
    try {
      solver->factorize(K, pattern.same(K));
    } catch (const std::runtime_error&) {
      break;  // not positive definite to the solver: FIRE finishes from here
    }
    solver->solve(R, q);
    ++r.linear_solves;
    limit_step(s, dofs, R, q);
    apply_displacement(s, dofs, q, slips);
    compute_rest_forces(s, rest);
    touching = touching_counts(s);
    if (skeleton_ratio() > 0.5 * skeleton) break;  // no longer converging fast: sliding and light contacts left
  }
  return false;
}

// What the global steps leave (light and sliding contacts, falls, rolling) is FIRE's, with density scaling.
RelaxOptions newton_finish_options(const RelaxOptions& options) {
  RelaxOptions finish = options;
  finish.method = RelaxMethod::fire;
  finish.density_scaling = true;
  return finish;
}

void add_newton_finish(RelaxResult& r, const RelaxResult& f) {
  r.finished_by_fire = true;
  r.substeps += f.substeps;
  r.unbalanced = f.unbalanced;
  r.unbalanced_count = f.unbalanced_count;
  r.converged = f.converged;
  r.stopped = f.stopped;
}

RelaxResult relax_newton(MechanicsSystem& s, const RelaxOptions& options) {
  RelaxResult r;
  if (newton_steps(s, options, r)) return r;
  add_newton_finish(r, relax_fire(s, newton_finish_options(options), options.max_substeps));
  return r;
}

}  // namespace tpd::mechanics
