// The spatial decomposition of the mechanics (mechanics/domain_mechanics.hpp). A rank's particles: owned
// moving grains [0, owned), ghosts [owned, mobile) grouped by owner, then every glued grain. Per step: one
// message of ghost state (x, v, w, r: 80 B per ghost) to and from each rank within reach, an MPI_Allreduce
// of the rebuild test (3 doubles), an MPI_Allgather of the walls' forces (24 B per wall); at a rebuild, four
// MPI_Alltoallv (migrants, their grain and wall springs, ghosts) and a few small collectives. The gathers
// back into the whole bed are mechanics/domain_gather.cpp.
#include "mechanics/domain_mechanics.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>

#include "mechanics/contact_forces.hpp"
#include "mechanics/domain_springs.hpp"
#include "mechanics/grain_ids.hpp"
#include "numerics/fnv_digest.hpp"
#include "numerics/mpi_session.hpp"
#include "numerics/rank_collectives.hpp"

#ifdef TPD_HAVE_MPI
#include <mpi.h>
#endif

namespace tpd::mechanics {
namespace {

using Grain = DomainMechanics::Grain;
using Spring = DomainMechanics::Spring;
using numerics::all_gather;
using numerics::all_gather_equal;
using numerics::all_to_all;
using numerics::max_over_ranks_in_place;
using numerics::PerRank;


void push(Particles& p, const Grain& g) {
  p.position.push_back(g.position);
  p.velocity.push_back(g.velocity);
  p.angular_velocity.push_back(g.angular_velocity);
  p.force.push_back(Vec3{});
  p.torque.push_back(Vec3{});
  p.radius.push_back(g.radius);
  p.reference_radius.push_back(g.reference_radius);
  p.mass.push_back(g.mass);
  p.inv_mass.push_back(g.inv_mass);
  p.inv_inertia.push_back(g.inv_inertia);
  p.material.push_back(g.material);
  p.id.push_back(g.id);
}

// The whole system without its grains, lists, springs and caches: what a rank's part starts from (a copy of
// the whole bed's arrays, replaced at once by the rank's own, cost a fifth of the decomposition at 1e5).
MechanicsSystem without_grains(const MechanicsSystem& whole) {
  MechanicsSystem s(whole.model, whole.neighbors.skin());
  s.walls = whole.walls;
  s.laws = whole.laws;
  s.gravity = whole.gravity;
  s.dt = whole.dt;
  s.time = whole.time;
  s.steps = whole.steps;
  s.sort_interval = whole.sort_interval;
  s.sorted_at = whole.sorted_at;
  s.sorts = whole.sorts;
  s.threads = whole.threads;
  return s;
}

// A digest of the bits of every grain's position and radius, and the grain count.
std::uint64_t state_digest(const Particles& p) {
  numerics::Fnv1a h;
  const std::size_t n = p.size();
  h.mix(&n, sizeof n);
  h.mix(p.position.data(), n * sizeof(Vec3));
  h.mix(p.radius.data(), n * sizeof(double));
  return h.value();
}

}  // namespace

DomainMechanics::Grain DomainMechanics::Grain::of(const Particles& p, std::size_t i) {
  return Grain{p.position[i],    p.velocity[i],  p.angular_velocity[i], p.radius[i], p.reference_radius[i],
               p.mass[i],        p.inv_mass[i],  p.inv_inertia[i],      p.id[i],     p.material[i]};
}

DomainMechanics::DomainMechanics(const MechanicsSystem& whole, DomainOptions options)
    : options_(options), local_(without_grains(whole)) {
  if (!whole.model.contact) throw std::logic_error("DomainMechanics: a bed without effect contact has nothing to decompose");
  if (numerics::launched_by_mpirun() || numerics::world_size() > 1) numerics::ensure_mpi();
  rank_ = numerics::world_rank();
  ranks_ = numerics::world_size();
  const Particles& p = whole.particles;
  // Every rank cuts its part from its own copy of the whole bed: copies that differ in a bit would cut
  // different boxes and lose or duplicate grains, so they are refused here, on every rank.
  const std::vector<std::uint64_t> digests = all_gather_equal(std::vector<std::uint64_t>{state_digest(p)}, ranks_);
  if (std::any_of(digests.begin(), digests.end(), [&](std::uint64_t d) { return d != digests[0]; }))
    throw std::logic_error("DomainMechanics: the ranks' copies of the whole bed differ (positions or radii); "
                           "every rank must hold the same bed to cut it");
  // The glued grains: the same on every rank, after the moving ones.
  for (std::size_t i = p.mobile; i < p.size(); ++i) push(glued_, Grain::of(p, i));
  glued_.glued_wall = p.glued_wall;
  // The first cuts, from every moving grain (every rank holds the same whole bed).
  std::vector<Vec3> x(p.position.begin(), p.position.begin() + static_cast<long>(p.mobile));
  bisection_ = Bisection(x, ranks_, whole.model.dimension);
  std::vector<Grain> mine;
  std::vector<char> mine_flag(p.size(), 0);  // slot -> owned here
  for (std::size_t i = 0; i < p.mobile; ++i)
    if (bisection_.owner(p.position[i]) == rank_) mine.push_back(Grain::of(p, i)), mine_flag[i] = 1;
  // The whole's springs of the grains this rank owns (it has them all: no migration this time).
  std::vector<Spring> springs, wall_springs;
  collect_springs(whole, p.mobile, [&](std::size_t i) { return mine_flag[i] != 0; }, springs, wall_springs);
  local_.sort_interval = 0;  // a rank's grains keep the order they arrive in
  redistribute(std::move(mine), std::move(springs), std::move(wall_springs), true);
  // The whole's forces, when it has them (the last evaluation's, as its stepper left them: damped or not),
  // so that the first half-kick is the one the whole bed would make.
  local_.forces_valid = whole.forces_valid;
  if (whole.forces_valid) {
    slots_by_id(p, slot_of_);
    Particles& lp = local_.particles;
    for (std::size_t i = 0; i < local_.owned; ++i) {
      lp.force[i] = p.force[slot_of_.at(lp.id[i])];
      lp.torque[i] = p.torque[slot_of_.at(lp.id[i])];
    }
    // A glued grain's force is the sum of the ranks' shares: rank 0 holds it all until the next evaluation.
    if (rank_ == 0)
      for (std::size_t i = lp.mobile; i < lp.size(); ++i) {
        lp.force[i] = p.force[slot_of_.at(lp.id[i])];
        lp.torque[i] = p.torque[slot_of_.at(lp.id[i])];
      }
  }
}

std::vector<Grain> DomainMechanics::owned_grains() const {
  std::vector<Grain> mine;
  mine.reserve(local_.owned);
  for (std::size_t i = 0; i < local_.owned; ++i) mine.push_back(Grain::of(local_.particles, i));
  return mine;
}

void DomainMechanics::owned_springs(std::vector<Spring>& pairs, std::vector<Spring>& walls) const {
  collect_springs(local_, local_.owned, [](std::size_t) { return true; }, pairs, walls);
}

void DomainMechanics::redistribute(std::vector<Grain> mine, std::vector<Spring> springs, std::vector<Spring> wall_springs,
                                   bool first) {
  const std::size_t R = static_cast<std::size_t>(ranks_);
  ++stats_.rebuilds;
  // New cuts when the load has drifted too far from even (the first cuts are new).
  if (!first) {
    if (imbalance(all_gather_equal(std::vector<std::size_t>{mine.size()}, ranks_)) > options_.rebalance_threshold) {
      std::vector<Vec3> x;
      for (const Grain& g : mine) x.push_back(g.position);
      bisection_ = Bisection(all_gather(x, ranks_), ranks_, local_.model.dimension);
      ++stats_.rebalances;
    }
  }
  // Migration: each grain to the rank whose box it is in, with every spring it has a share in.
  PerRank<Grain> out(R);
  PerRank<Spring> out_springs(R), out_walls(R);
  std::vector<Grain> stay;
  std::unordered_map<std::uint32_t, int> leaving;  // id -> new rank
  for (const Grain& g : mine) {
    const int q = bisection_.owner(g.position);
    if (q == rank_) {
      stay.push_back(g);
    } else {
      out[static_cast<std::size_t>(q)].push_back(g);
      leaving.emplace(g.id, q);
    }
  }
  stats_.migrated += leaving.size();
  if (!leaving.empty()) {
    for (const Spring& s : springs) {
      const auto a = leaving.find(static_cast<std::uint32_t>(s.key >> 32));
      const auto b = leaving.find(static_cast<std::uint32_t>(s.key & 0xffffffffu));
      if (a != leaving.end()) out_springs[static_cast<std::size_t>(a->second)].push_back(s);
      if (b != leaving.end() && (a == leaving.end() || a->second != b->second))
        out_springs[static_cast<std::size_t>(b->second)].push_back(s);
    }
    for (const Spring& s : wall_springs) {
      const auto a = leaving.find(static_cast<std::uint32_t>(s.key & 0xffffffffu));
      if (a != leaving.end()) out_walls[static_cast<std::size_t>(a->second)].push_back(s);
    }
  }
  if (!first) {  // the first distribution has nobody to move
    for (auto& part : all_to_all(out)) stay.insert(stay.end(), part.begin(), part.end());
    for (auto& part : all_to_all(out_springs)) springs.insert(springs.end(), part.begin(), part.end());
    for (auto& part : all_to_all(out_walls)) wall_springs.insert(wall_springs.end(), part.begin(), part.end());
  }
  // Ghosts: the grains within reach of another rank's box go to it, now in full, then per step their state.
  double r_max = 0.0;
  for (const Grain& g : stay) r_max = std::max(r_max, g.radius);
  std::vector<double> largest{r_max};
  max_over_ranks_in_place(largest, ranks_);
  reach_ = 2.0 * largest[0] + local_.neighbors.skin();
  send_.assign(R, {});
  PerRank<Grain> ghosts_out(R);
  for (std::size_t q = 0; q < R; ++q) {
    if (static_cast<int>(q) == rank_) continue;
    const Box& box = bisection_.box(static_cast<int>(q));
    for (std::uint32_t i = 0; i < stay.size(); ++i)
      if (box.distance2(stay[i].position) < reach_ * reach_) {
        send_[q].push_back(i);
        ghosts_out[q].push_back(stay[i]);
      }
  }
  const PerRank<Grain> ghosts_in = all_to_all(ghosts_out);
  // The rank's particles: owned, ghosts by owner, glued.
  Particles p;
  for (const Grain& g : stay) push(p, g);
  ghost_begin_.assign(R, 0);
  ghost_count_.assign(R, 0);
  for (std::size_t q = 0; q < R; ++q) {
    ghost_begin_[q] = p.size();
    ghost_count_[q] = ghosts_in[q].size();
    for (const Grain& g : ghosts_in[q]) push(p, g);
  }
  p.mobile = p.size();
  for (std::size_t i = 0; i < glued_.size(); ++i) push(p, Grain::of(glued_, i));
  p.glued_wall = glued_.glued_wall;
  local_.particles = std::move(p);
  local_.owned = stay.size();
  install_springs(local_, local_.owned, springs, wall_springs, slot_of_);
  local_.forces_started = false;
  ++local_.state_revision;
  // The figures of this decomposition.
  stats_.owned = local_.owned;
  stats_.ghosts = local_.particles.mobile - local_.owned;
  stats_.halo_messages = 0;
  stats_.halo_bytes = 0;
  for (std::size_t q = 0; q < R; ++q)
    if (!send_[q].empty()) ++stats_.halo_messages, stats_.halo_bytes += send_[q].size() * sizeof(GhostState);
  ghost_out_.resize(R);
  ghost_in_.resize(R);
  for (std::size_t q = 0; q < R; ++q) {
    ghost_out_[q].resize(send_[q].size());
    ghost_in_[q].resize(ghost_count_[q]);
  }
  stats_.imbalance = imbalance(all_gather_equal(std::vector<std::size_t>{local_.owned}, ranks_));
}

void DomainMechanics::exchange_ghost_state() {
  if (ranks_ == 1) return;
#ifdef TPD_HAVE_MPI
  const std::size_t R = static_cast<std::size_t>(ranks_);
  Particles& p = local_.particles;
  std::vector<MPI_Request> requests;  // a few per neighbour: a small block, not the state's pages
  requests.reserve(2 * R);
  for (std::size_t q = 0; q < R; ++q) {
    if (ghost_in_[q].empty()) continue;
    requests.emplace_back();
    MPI_Irecv(ghost_in_[q].data(), static_cast<int>(ghost_in_[q].size() * sizeof(GhostState)), MPI_BYTE, static_cast<int>(q),
              7, MPI_COMM_WORLD, &requests.back());
  }
  for (std::size_t q = 0; q < R; ++q) {
    if (send_[q].empty()) continue;
    GhostState* out = ghost_out_[q].data();
    for (std::size_t k = 0; k < send_[q].size(); ++k) {
      const std::uint32_t i = send_[q][k];
      out[k] = {p.position[i], p.velocity[i], p.angular_velocity[i], p.radius[i]};
    }
    requests.emplace_back();
    MPI_Isend(out, static_cast<int>(send_[q].size() * sizeof(GhostState)), MPI_BYTE, static_cast<int>(q), 7, MPI_COMM_WORLD,
              &requests.back());
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  for (std::size_t q = 0; q < R; ++q)
    for (std::size_t k = 0; k < ghost_in_[q].size(); ++k) {
      const std::size_t i = ghost_begin_[q] + k;
      const GhostState& g = ghost_in_[q][k];
      p.position[i] = g.position;
      p.velocity[i] = g.velocity;
      p.angular_velocity[i] = g.angular_velocity;
      p.radius[i] = g.radius;
    }
#endif
}

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

void DomainMechanics::before_forces(MechanicsSystem& s) {
  const auto t0 = std::chrono::steady_clock::now();
  // The serial run's rebuild test: the largest displacement and growth over the ranks' own grains are the
  // whole bed's, so the lists are rebuilt at the steps a serial run rebuilds them. The walls' test is the
  // same on every rank but for a list built for other particles.
  const NeighborList::Drift d = s.neighbors.drift(s.particles, s.owned);
  const bool walls_hold = s.wall_neighbors.valid(s.particles, s.walls, s.neighbors.skin(), s.neighbors.stamp());
  std::vector<double> test{d.dx2, d.dr, walls_hold ? 0.0 : 1.0};
  max_over_ranks_in_place(test, ranks_);
  if (s.neighbors.holds({test[0], test[1]}) && test[2] == 0.0) {
    exchange_ghost_state();
    stats_.exchange_seconds += seconds_since(t0);
    return;
  }
  std::vector<Spring> springs, wall_springs;
  owned_springs(springs, wall_springs);
  redistribute(owned_grains(), std::move(springs), std::move(wall_springs), false);
  stats_.rebuild_seconds += seconds_since(t0);
}

void DomainMechanics::after_forces(MechanicsSystem& s) {
  const std::size_t W = s.walls.count();
  if (ranks_ == 1 || W == 0) return;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Vec3> mine(W);
  for (std::size_t w = 0; w < W; ++w) mine[w] = s.walls.force(w);
  const std::vector<Vec3> all = all_gather_equal(mine, ranks_);  // rank q's wall w at q W + w
  for (std::size_t w = 0; w < W; ++w) {
    Vec3 sum{};
    for (std::size_t q = 0; q < static_cast<std::size_t>(ranks_); ++q) sum += all[q * W + w];  // rank order: the same sum everywhere
    s.walls.force(w) = sum;
  }
  stats_.exchange_seconds += seconds_since(t0);
}

void DomainMechanics::advance(std::uint64_t count, const StepOptions& options) {
  mechanics::advance(local_, count, options, this);
}

void DomainMechanics::take_radii(const MechanicsSystem& whole) {
  slots_by_id(whole.particles, slot_of_);
  Particles& lp = local_.particles;
  for (std::size_t i = 0; i < lp.mobile; ++i) {
    const double r = whole.particles.radius[slot_of_.at(lp.id[i])];  // [m]
    if (lp.radius[i] != r) lp.set_radius(i, r);
  }
  local_.forces_valid = false;
}

void DomainMechanics::advance_ramped(const RadiusRamp& ramp, std::uint64_t n) { mechanics::advance_ramped(local_, ramp, n, this); }

RelaxResult DomainMechanics::relax(const RelaxOptions& options) {
  if (options.method == RelaxMethod::newton)
    throw std::logic_error("DomainMechanics::relax: Newton's global steps need the whole bed (mechanics/domain_relaxation.hpp)");
  RelaxOptions on_ranks = options;
  on_ranks.halo = this;
  return mechanics::relax(local_, on_ranks);
}

void DomainMechanics::sum_over_ranks(std::span<double> values) { numerics::sum_over_ranks_in_place(values, ranks_); }

void DomainMechanics::max_over_ranks(std::span<double> values) { numerics::max_over_ranks_in_place(values, ranks_); }

DomainStats DomainMechanics::stats() const { return stats_; }

}  // namespace tpd::mechanics
