// The state one mechanics run advances: particles, walls, the neighbour list with its contact
// history, the pair laws and the body force. Plain data; the operators and the stepper act on it.
#pragma once
#include <type_traits>
#include <cstdint>
#include <vector>

#include "mechanics/contact_graph.hpp"
#include "mechanics/contact_law.hpp"
#include "mechanics/neighbor_list.hpp"
#include "mechanics/pair_constants.hpp"
#include "mechanics/particles.hpp"
#include "mechanics/wall_neighbors.hpp"
#include "mechanics/walls.hpp"

namespace tpd::mechanics {

// Which contact-force terms exist: chosen once per run by the schedule, never per pair.
struct ForceModel {
  int dimension = 3;     // 3, or 2: centres in the plane z = 0, rotation about z only
  bool friction = true;  // Mindlin tangential spring with Coulomb cap (and its history)
  bool gravity = true;   // uniform body force m g
  bool contact = true;   // grains and walls push on each other; without it: no neighbour list, no contact
                         // forces, no contacts (the grains pass through each other), only the body force
};

struct MechanicsSystem {
  MechanicsSystem(ForceModel model_in, double skin)
      : model(model_in), neighbors(skin, model_in.friction) {}

  ForceModel model;
  Particles particles;
  Walls walls;
  ContactTable laws;    // rows 0..M-1 particle materials, then one row per wall (see Walls::law_index)
  NeighborList neighbors;
  WallNeighbors wall_neighbors;  // rebuilt with `neighbors`
  PairConstants pair_constants;  // rebuilt with `neighbors` (or when the laws change)
  std::vector<Vec3> wall_history;  // [m] tangential history, wall w and particle i at w N + i; friction only
  Vec3 gravity;         // [m/s^2]
  double dt = 1e-7;     // [s] mechanics time step
  double time = 0.0;    // [s] simulated time
  std::uint64_t steps = 0;
  bool forces_valid = false;  // particles.force/torque hold the forces of the current state
  // The moving grains' force and torque already hold the next evaluation's start (m g or 0, and 0): the
  // stepper's closing-kick pass wrote it while it read the old forces (mechanics/verlet_stepper.cpp), so
  // the force computation skips its own pass. Only compute_forces reads and clears it.
  bool forces_started = false;
  // Spatial sorting of the grains (mechanics/spatial_sort.hpp): every sort_interval steps, at the next
  // restart point of the run (coupling/scene_order.hpp); 0: never. sorted_at: the steps at the last sort
  // (the relaxations' substeps included); sorts: how many of them moved grains.
  std::uint64_t sort_interval = 0;  // [steps]
  std::uint64_t sorted_at = 0;      // [steps]
  std::uint64_t sorts = 0;
  std::uint64_t state_revision = 0;  // bumped by every force evaluation and checkpoint restore: what caches of derived data compare
  // The contact graph of the current state (mechanics/contact_graph.hpp: current_contacts), kept between
  // its readers; a cache, so it may be refreshed through a const system.
  mutable ContactGraph contacts;
  mutable std::uint64_t contacts_at = ~std::uint64_t{0};  // state_revision when `contacts` was built
  int threads = 1;            // [-] threads of the force computation; results are the same bits for the same count
  // On a rank of a bed decomposed in space (mechanics/domain_mechanics.hpp): the moving grains 0..owned-1
  // are this rank's, owned..mobile-1 are ghosts (copies of other ranks' grains near its box, refreshed
  // every step). The force computation evaluates only the owned grains' rows and wall contacts, so a ghost's
  // force is incomplete; a pair across a cut is evaluated by both owners, each keeping its own grain's side.
  // ~0: a whole bed, every row.
  std::size_t owned = ~std::size_t{0};
  std::size_t force_rows() const { return owned < particles.size() ? owned : particles.size(); }
  // The moving grains this system judges and sums over: its own on a rank, every moving grain of a whole bed.
  std::size_t own_moving() const { return owned < particles.mobile ? owned : particles.mobile; }

  // Scratch of the force computation with more than one thread: the pair forces and torques of blocks
  // 1..T-1 ([N], [N m]) and every block's force on each wall ([N]); empty with one thread.
  std::vector<std::vector<Vec3>> thread_force, thread_torque;
  std::vector<Vec3> wall_partials;

  std::size_t bytes() const;
};

// The checkpointed state (io/checkpoint_archive.hpp): particles, walls, both tangential histories, the
// neighbour list and the clock. Restoring it is a new state: the caches derived from the old one go stale.
template <class Archive, class Self>
  requires std::is_same_v<std::remove_const_t<Self>, MechanicsSystem>
void checkpoint_fields(Archive& a, Self& s) {
  checkpoint_fields(a, s.particles);
  checkpoint_fields(a, s.walls);
  a.reals_resized("walls/history", s.wall_history);
  NeighborList::checkpoint_fields(a, s.neighbors);
  a.real_pack("clock", s.time, s.dt);
  a.integer_pack("clock", 2, s.steps, s.forces_valid, s.sorted_at, s.sorts);  // files from before sorting: 2
  if constexpr (Archive::loading) ++s.state_revision;
}

}  // namespace tpd::mechanics
