// Pair and wall contact forces (physics.md section 2). Each contact: overlap d = r_i + r_j - |x_j - x_i|,
// normal n = (x_j - x_i)/|x_j - x_i|, contact-point velocity of j relative to i
// v_rel = v_j - v_i + w_j x (-r_j' n) - w_i x (r_i' n) with r' = r - d/2; torque on i: (r_i' n) x F_t.
// The model variant (friction, gravity, dimension) is resolved once outside the loops. The dynamic pair
// forces run in batches of touching pairs (mechanics/contact_batch.hpp) with the per-pair constants of
// mechanics/pair_constants.hpp, the partner 16 pairs ahead prefetched (on a bed larger than the cache the
// gather and the scatter wait on partners' cache lines, not on bandwidth); the walls
// (mechanics/wall_forces.hpp) use hertz_mindlin. With T threads the
// rows of the half list are cut into T blocks of equal pair counts; block t adds its pair forces into its
// own buffer (block 0 into the particles' arrays) and the buffers are summed in block order, so a run with
// a given T gives the same bits every time. The at-rest pass is mechanics/rest_forces.cpp.
#include "mechanics/contact_forces.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "mechanics/contact_batch.hpp"
#include "mechanics/wall_forces.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tpd::mechanics {

using detail::body_forces;
using detail::wall_forces;

namespace {

// Scatters the evaluated lanes: force and torque on both grains, the springs back to their pairs.
template <bool Friction>
void scatter(const ContactBatch& b, Vec3* force, Vec3* torque, Vec3* history) {
  for (std::size_t l = 0; l < b.size; ++l) {
    const std::uint32_t i = b.i[l], j = b.j[l];
    const Vec3 f{b.fx[l], b.fy[l], b.fz[l]};
    force[i] += f;
    force[j] -= f;
    if constexpr (Friction) {
      const Vec3 c{b.cx[l], b.cy[l], b.cz[l]};  // n x F_t
      torque[i] += b.arm_i[l] * c;
      torque[j] += b.arm_j[l] * c;
      history[b.k[l]] = Vec3{b.hx[l], b.hy[l], b.hz[l]};
    }
  }
}

// The dynamic pair forces of the rows i0 <= i < i1: the touching pairs are gathered into contiguous
// batches (mechanics/contact_batch.hpp), evaluated lane by lane and scattered back in list order, so the
// sums are the same bits for the same rows. A listed pair that does not touch has its spring zeroed.
template <bool Friction, bool OneLaw>
void pair_forces_batched(MechanicsSystem& s, std::size_t i0, std::size_t i1, Vec3* force, Vec3* torque) {
  Particles& p = s.particles;
  NeighborList& nl = s.neighbors;
  const PairConstants& pc = s.pair_constants;
  const Vec3* x = p.position.data();
  const Vec3* v = p.velocity.data();
  const Vec3* w = p.angular_velocity.data();
  const double* r = p.radius.data();
  const std::uint32_t* partner = nl.partner.data();
  const std::uint32_t* offset = nl.offset.data();
  const double* damping = pc.damping.data();
  const std::uint32_t* law = pc.law.data();
  const LawLane* lanes = OneLaw ? &pc.lanes[pc.single_law] : pc.lanes.data();
  Vec3* history = Friction ? nl.history.data() : nullptr;
  ContactBatch b;
  b.size = 0;
  constexpr std::uint32_t prefetch_distance = 16;
  const std::uint32_t end = offset[p.size()];
  for (std::size_t i = i0; i < i1; ++i) {
    const Vec3 xi = x[i], vi = v[i], wi = w[i];
    const double ri = r[i];
    for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      {  // the partner 16 pairs ahead: its grain data for the gather, its force and torque for the scatter
        const std::uint32_t ahead = partner[k + prefetch_distance < end ? k + prefetch_distance : k];
        __builtin_prefetch(x + ahead);
        __builtin_prefetch(r + ahead);
        __builtin_prefetch(v + ahead);
        if constexpr (Friction) __builtin_prefetch(w + ahead);
        __builtin_prefetch(force + ahead, 1);
        if constexpr (Friction) __builtin_prefetch(torque + ahead, 1);
      }
      const Vec3 d = x[j] - xi;
      const double sum = ri + r[j];
      const double dist2 = dot(d, d);
      if (dist2 >= sum * sum) {
        if constexpr (Friction) history[k] = Vec3{};
        continue;
      }
      const std::size_t l = b.size++;
      b.i[l] = static_cast<std::uint32_t>(i), b.j[l] = j, b.k[l] = k;
      b.dx[l] = d.x, b.dy[l] = d.y, b.dz[l] = d.z;
      b.dist2[l] = dist2;
      b.r_i[l] = ri, b.r_j[l] = r[j];
      b.damping[l] = damping[k];
      const LawLane& lane = OneLaw ? lanes[0] : lanes[law[k]];
      b.e_star[l] = lane.e_star;
      const Vec3 dv = v[j] - vi;
      b.dvx[l] = dv.x, b.dvy[l] = dv.y, b.dvz[l] = dv.z;
      if constexpr (Friction) {
        b.g_star[l] = lane.g_star, b.friction[l] = lane.friction, b.tangential_ratio[l] = lane.tangential_ratio;
        b.wix[l] = wi.x, b.wiy[l] = wi.y, b.wiz[l] = wi.z;
        b.wjx[l] = w[j].x, b.wjy[l] = w[j].y, b.wjz[l] = w[j].z;
        b.hx[l] = history[k].x, b.hy[l] = history[k].y, b.hz[l] = history[k].z;
      }
      if (b.size == ContactBatch::capacity) {
        evaluate<Friction>(b, s.dt);
        scatter<Friction>(b, force, torque, history);
        b.size = 0;
      }
    }
  }
  evaluate<Friction>(b, s.dt);
  scatter<Friction>(b, force, torque, history);
}


// The first row of block t of T: blocks of about equal numbers of listed pairs.
std::size_t block_begin(const NeighborList& nl, std::size_t n, std::size_t t, std::size_t blocks) {
  if (t == 0) return 0;
  if (t >= blocks) return n;
  const std::uint64_t target = static_cast<std::uint64_t>(nl.offset[n]) * t / blocks;
  return static_cast<std::size_t>(std::lower_bound(nl.offset.begin(), nl.offset.begin() + static_cast<long>(n), target) -
                                  nl.offset.begin());
}

// Block t's share of the work, between the barriers the caller puts around the phases.
template <bool Friction>
void pair_phase(MechanicsSystem& s, std::size_t t, std::size_t blocks) {
  Particles& p = s.particles;
  const std::size_t n = p.size();
  Vec3* force = t == 0 ? p.force.data() : s.thread_force[t - 1].data();
  Vec3* torque = t == 0 ? p.torque.data() : s.thread_torque[t - 1].data();
  if (t > 0) {
    std::fill(force, force + n, Vec3{});
    std::fill(torque, torque + n, Vec3{});
  }
  const std::size_t rows = s.force_rows();  // a ghost's row holds ghost pairs only: another rank's
  const std::size_t i0 = block_begin(s.neighbors, rows, t, blocks), i1 = block_begin(s.neighbors, rows, t + 1, blocks);
  // One law for every pair (one material, the common case): its lane is read once, not per pair.
  if (s.pair_constants.single_law != PairConstants::kMixed) pair_forces_batched<Friction, true>(s, i0, i1, force, torque);
  else pair_forces_batched<Friction, false>(s, i0, i1, force, torque);
}

template <bool Friction>
void particle_phase(MechanicsSystem& s, std::size_t t, std::size_t blocks, Vec3* on_wall) {
  Particles& p = s.particles;
  const std::size_t n = p.size();
  const std::size_t i0 = n * t / blocks, i1 = n * (t + 1) / blocks;
  for (std::size_t b = 1; b < blocks; ++b) {
    const Vec3* f = s.thread_force[b - 1].data();
    const Vec3* q = s.thread_torque[b - 1].data();
    for (std::size_t i = i0; i < i1; ++i) {
      p.force[i] += f[i];
      p.torque[i] += q[i];
    }
  }
  const std::size_t rows = s.force_rows();  // a ghost's wall contacts are its owner's
  wall_forces<Friction>(s, std::min(i0, rows), std::min(i1, rows), on_wall, p.force.data(), p.torque.data());
  if (s.model.dimension == 2) {
    for (std::size_t i = i0; i < i1; ++i) {
      p.force[i].z = 0.0;
      p.torque[i].x = 0.0;
      p.torque[i].y = 0.0;
    }
  }
}

template <bool Friction>
void all_forces(MechanicsSystem& s) {
  Particles& p = s.particles;
  const std::size_t n = p.size();
  const std::size_t walls = s.walls.count();
  // The forces start from the weights (a glued grain's weight is its wall's business): one pass over the
  // grains fewer than adding m g after the contacts, which on a bed larger than the cache is 48 B per grain
  // less to stream.
  // The stepper's last pass may have done so for the moving grains already (MechanicsSystem::forces_started).
  const std::size_t from = s.forces_started ? p.mobile : 0;
  s.forces_started = false;
  if (s.model.gravity) {
    for (std::size_t i = from; i < p.mobile; ++i) p.force[i] = p.mass[i] * s.gravity;
    std::fill(p.force.begin() + static_cast<long>(std::max(from, p.mobile)), p.force.end(), Vec3{});
  } else {
    std::fill(p.force.begin() + static_cast<long>(from), p.force.end(), Vec3{});
  }
  std::fill(p.torque.begin() + static_cast<long>(from), p.torque.end(), Vec3{});
  const std::size_t blocks = std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(s.threads), n));
  s.wall_partials.assign(blocks * walls, Vec3{});
  if (blocks == 1) {
    pair_phase<Friction>(s, 0, 1);
    particle_phase<Friction>(s, 0, 1, s.wall_partials.data());
  } else {
    s.thread_force.resize(blocks - 1);
    s.thread_torque.resize(blocks - 1);
    for (std::size_t b = 0; b + 1 < blocks; ++b) {
      s.thread_force[b].resize(n);
      s.thread_torque[b].resize(n);
    }
#pragma omp parallel num_threads(static_cast<int>(blocks))
    {
#ifdef _OPENMP
      const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t team = static_cast<std::size_t>(omp_get_num_threads());
#else
      const std::size_t t = 0, team = 1;
#endif
      // Fewer threads than asked (a nested or limited runtime): the blocks are still done, by whom there is.
      for (std::size_t b = t; b < blocks; b += team) pair_phase<Friction>(s, b, blocks);
#pragma omp barrier
      for (std::size_t b = t; b < blocks; b += team) particle_phase<Friction>(s, b, blocks, s.wall_partials.data() + b * walls);
    }
  }
  for (std::size_t w = 0; w < walls; ++w) {
    Vec3 sum{};
    for (std::size_t b = 0; b < blocks; ++b) sum += s.wall_partials[b * walls + w];
    s.walls.force(w) = sum;
  }
  // A glued grain is part of its wall: the contact forces on it are forces on that wall.
  for (std::size_t g = 0; g < p.glued(); ++g) s.walls.force(p.glued_wall[g]) += p.force[p.mobile + g];
}

}  // namespace

void refresh_contact_lists(MechanicsSystem& s) {
  Particles& p = s.particles;
  const std::size_t n = p.size();
  const std::size_t walls = s.walls.count();
  if (s.model.friction && s.wall_history.size() != walls * n) s.wall_history.assign(walls * n, Vec3{});
  // On a rank of a decomposed bed (MechanicsSystem::owned) the halo has made the collective test for both
  // lists and rebuilt them if need be: a rank's own test (its ghosts' displacements paired with each other)
  // could rebuild it alone and leave the ghosts short of the reach.
  const bool decomposed = s.owned != ~std::size_t{0};
  bool rebuilt = !decomposed && s.neighbors.update(p);
  if (!decomposed && !rebuilt && !s.wall_neighbors.valid(p, s.walls, s.neighbors.skin(), s.neighbors.stamp())) {
    // A wall has moved by half the skin, or the neighbour list was restored from a checkpoint, or the wall
    // list is new: both lists start again from here, so that
    // the particles' displacement since the build is again what the neighbour list's test bounds.
    s.neighbors.rebuild(p);
    rebuilt = true;
  }
  if (!s.pair_constants.valid(s.neighbors, s.laws)) s.pair_constants.build(p, s.neighbors, s.laws);
  if (rebuilt) {
    s.wall_neighbors.build(p, s.walls, s.neighbors.skin(), s.neighbors.stamp());
    if (s.model.friction) {
      // The springs of grains left out are zero (they do not touch); make sure of it.
      for (std::size_t w = 0; w < walls; ++w) {
        std::uint32_t c = s.wall_neighbors.offset[w];
        const std::uint32_t end = s.wall_neighbors.offset[w + 1];
        for (std::size_t i = 0; i < n; ++i) {
          if (c < end && s.wall_neighbors.candidate[c] == i) ++c;
          else s.wall_history[w * n + i] = Vec3{};
        }
      }
    }
  }
}

void compute_forces(MechanicsSystem& s) {
  if (!s.model.contact) {
    s.forces_started = false;
    body_forces(s, s.particles.force, s.particles.torque);
    s.forces_valid = true;
    ++s.state_revision;
    return;
  }
  refresh_contact_lists(s);
  if (s.model.friction) {
    all_forces<true>(s);
  } else {
    all_forces<false>(s);
  }
  s.forces_valid = true;
  ++s.state_revision;
}

}  // namespace tpd::mechanics
