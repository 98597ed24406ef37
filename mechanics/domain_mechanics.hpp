// One MPI rank's part of a bed decomposed in space (mechanics/bisection.hpp): its own moving grains, ghosts
// (the other ranks' grains within 2 r_max + skin of its box), every glued grain and the walls, advanced by
// velocity Verlet (mechanics/verlet_stepper.hpp). At each neighbour-list rebuild (the serial test, decided
// together) grains migrate to the box they are in with their springs, ghosts are chosen again, and the bed
// is cut again when the most loaded rank holds more than `rebalance_threshold` times the mean.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mechanics/bisection.hpp"
#include "mechanics/domain_springs.hpp"
#include "mechanics/mechanics_system.hpp"
#include "mechanics/radius_ramp.hpp"
#include "mechanics/relaxation.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::mechanics {

struct DomainOptions {
  double rebalance_threshold = 1.1;  // [-] max / mean owned grains above which a rebuild cuts again
};

// What one rank did and holds: the figures the benchmark and docs/scaling.md's model use.
struct DomainStats {
  std::size_t owned = 0, ghosts = 0;  // this rank's grains now
  std::size_t rebuilds = 0;           // decomposition rebuilds (one per neighbour-list rebuild)
  std::size_t migrated = 0;           // grains this rank handed to another
  std::size_t rebalances = 0;         // new cuts after the first
  std::size_t halo_messages = 0;      // ghost-state messages this rank sends per step
  std::size_t halo_bytes = 0;         // [B] ghost state this rank sends per step
  double imbalance = 1.0;             // [-] max / mean owned grains over the ranks, at the last rebuild
  double exchange_seconds = 0.0;      // [s] in the ghost exchange and the walls' sum (waits included)
  double rebuild_seconds = 0.0;       // [s] in the rebuilds: migration, new ghosts, lists, springs
};

// Each contact force is evaluated by the owner of its grain (a pair across a cut by both owners, each
// keeping its own grain's side); the walls' forces are summed over the ranks in rank order, so every rank
// moves a load-driven wall by the same bits.
class DomainMechanics final : public StepHalo {
 public:
  // Collective over MPI_COMM_WORLD (one rank without MPI): every rank passes the same whole system (they
  // all read the same case) and keeps its own part of it.
  explicit DomainMechanics(const MechanicsSystem& whole, DomainOptions options = {});

  // The clock [s] and the time step [s] (a heat stage's macro-step sets both for its DEM steps); no
  // communication (every rank sets the same).
  void set_clock(double time, double dt) { local_.time = time, local_.dt = dt; }
  // The radii of the whole's grains (a quasi-static expansion sets them there) on the rank's owned grains and
  // ghosts, by id; its forces are then stale. No communication (every rank holds the same whole).
  void take_radii(const MechanicsSystem& whole);
  // `count` steps of the rank's part; collective.
  void advance(std::uint64_t count, const StepOptions& options = {});
  // n steps with the radii of a dynamic expansion response (mechanics/radius_ramp.hpp) ramped on the rank's
  // owned grains and ghosts alike, by id, so that every rank sets the owner's value. Collective.
  void advance_ramped(const RadiusRamp& ramp, std::uint64_t n);
  // A quasi-static relaxation (mechanics/relaxation.hpp: fire or damped) of the rank's part, its tests over
  // every rank's grains: the same result on every rank. Collective. Newton's global steps need the whole bed:
  // mechanics/domain_relaxation.hpp makes them before it hands the rest to this.
  RelaxResult relax(const RelaxOptions& options);
  // Writes the state of every rank's grains, their springs, the walls and the clock into `whole` (the
  // system this one was made from, or a copy of it) on every rank; collective. The whole's lists are
  // rebuilt, its forces are the ranks' (valid).
  void gather(MechanicsSystem& whole) const;
  // Only the grains' positions, velocities, spins and radii, the walls and the clock (what the kinetic
  // energy, a progress line and the heat side's contact graph read), at about a fifth of gather's cost; the
  // whole's forces, springs and lists are then stale (forces_valid = false) until the next gather. Collective.
  void gather_motion(MechanicsSystem& whole) const;
  // The clock and the walls alone (the same on every rank: no communication); the whole's grains, forces
  // and lists are then stale (forces_valid = false) until the next gather.
  void gather_clock(MechanicsSystem& whole) const;
  // [J] the kinetic energy of every rank's grains (mechanics/observables.hpp's sum over each rank's, then
  // over the ranks in rank order: the same value on every rank). Collective.
  double kinetic_energy() const;

  const MechanicsSystem& local() const { return local_; }
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  const Bisection& cuts() const { return bisection_; }
  DomainStats stats() const;

  void before_forces(MechanicsSystem& s) override;
  void after_forces(MechanicsSystem& s) override;
  void sum_over_ranks(std::span<double> values) override;
  void max_over_ranks(std::span<double> values) override;

  // A grain as it travels between ranks.
  struct Grain {
    Vec3 position;          // [m]
    Vec3 velocity;          // [m/s]
    Vec3 angular_velocity;  // [rad/s]
    double radius, reference_radius;  // [m]
    double mass, inv_mass, inv_inertia;  // [kg], [1/kg], [1/(kg m^2)]
    std::uint32_t id;
    std::uint16_t material;

    static Grain of(const Particles& p, std::size_t i);  // grain i of p
  };
  using Spring = KeyedSpring;  // mechanics/domain_springs.hpp

 private:
  void redistribute(std::vector<Grain> mine, std::vector<Spring> springs, std::vector<Spring> wall_springs,
                    bool first);
  void exchange_ghost_state();
  std::vector<Grain> owned_grains() const;
  void owned_springs(std::vector<Spring>& pairs, std::vector<Spring>& walls) const;

  DomainOptions options_;
  int rank_ = 0, ranks_ = 1;
  MechanicsSystem local_;
  Particles glued_;  // every glued grain (they never move), copied after the owned and ghost grains
  Bisection bisection_;
  double reach_ = 0.0;  // [m] 2 r_max + skin: who is a ghost
  std::vector<std::vector<std::uint32_t>> send_;  // per rank: the owned grains whose state it receives
  std::vector<std::size_t> ghost_begin_, ghost_count_;  // per rank: the slots of its grains among the ghosts
  // The per-step ghost state (x, v, w, r) sent to and received from each rank: kept between steps, so that
  // a step allocates nothing (a fresh 250 kB buffer per step cost 10 % of the step in page faults).
  struct GhostState {
    Vec3 position, velocity, angular_velocity;  // [m], [m/s], [rad/s]
    double radius;                              // [m]
  };
  std::vector<std::vector<GhostState>> ghost_out_, ghost_in_;
  mutable std::vector<std::uint32_t> slot_of_;  // scratch of the springs' installation: grain id -> slot
  DomainStats stats_;
};

}  // namespace tpd::mechanics
