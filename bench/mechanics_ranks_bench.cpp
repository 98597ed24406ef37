// The mechanics on MPI ranks (bench/mechanics_ranks_bench.hpp). Every rank builds the same settled bed, then
// each keeps its part; times are taken between barriers, so a rank's time is the slowest rank's.
#include "bench/mechanics_ranks_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "bench/settled_bed.hpp"
#include "mechanics/contact_graph.hpp"
#include "mechanics/stage_decomposition.hpp"
#include "mechanics/domain_mechanics.hpp"
#include "mechanics/domain_relaxation.hpp"
#include "mechanics/verlet_stepper.hpp"
#include "numerics/mpi_session.hpp"
#include "numerics/rank_collectives.hpp"


namespace tpd::bench {
namespace {

void barrier() { numerics::barrier(numerics::world_size()); }

// The largest of the ranks' values.
double most(double mine) {
  double m[1] = {mine};
  numerics::max_over_ranks_in_place(m, numerics::world_size());
  return m[0];
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A relaxation as a heat stage makes one after the grains grew (3e-4 of the radius: a glass bed heated by
// about 33 K), FIRE with density scaling to every grain at 1e-4, at most `substeps` substeps; its wall time
// [s] (the slowest rank's: the decomposition and the gather included on ranks) and the result.
struct RelaxTiming {
  double seconds = 0.0;
  mechanics::RelaxResult result;
};

RelaxTiming time_relaxation(const mechanics::MechanicsSystem& bed, std::size_t substeps, bool on_ranks) {
  mechanics::MechanicsSystem s = bed;
  for (std::size_t i = 0; i < s.particles.mobile; ++i) s.particles.set_radius(i, (1.0 + 3e-4) * s.particles.radius[i]);
  s.forces_valid = false;
  mechanics::RelaxOptions o;
  o.method = mechanics::RelaxMethod::fire;
  o.density_scaling = true;
  o.force_tolerance = 1e-4;
  o.max_substeps = substeps;
  barrier();
  const auto t0 = std::chrono::steady_clock::now();
  RelaxTiming t;
  t.result = on_ranks ? mechanics::relax_on_ranks(s, o) : mechanics::relax(s, o);
  barrier();
  t.seconds = seconds_since(t0);
  return t;
}

// A heat stage's dynamic response as tpd run makes it (coupling/operator_split.cpp): `macro_steps` macro-steps
// of 100 DEM steps, the grains growing by 3e-5 of their radius over each (mechanics/radius_ramp.hpp), and after
// each the contact graph the heat side reads built from the whole bed (on ranks: from the motion gathered by
// mechanics::StageDecomposition, the decomposition kept; at the end the whole completed). Its wall time [s], the
// slowest rank's.
double time_response(const mechanics::MechanicsSystem& bed, std::size_t macro_steps, bool on_ranks) {
  constexpr std::uint64_t steps_per_macro_step = 100;
  mechanics::MechanicsSystem s = bed;
  mechanics::RadiusRamp ramp;
  ramp.from.resize(s.particles.mobile);
  ramp.to.resize(s.particles.mobile);
  mechanics::StageDecomposition dynamics;
  std::size_t contacts = 0;
  barrier();
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t m = 0; m < macro_steps; ++m) {
    const mechanics::Particles& p = s.particles;
    for (std::size_t i = 0; i < p.mobile; ++i) {
      ramp.from[p.id[i]] = p.radius[i];
      ramp.to[p.id[i]] = (1.0 + 3e-5) * p.radius[i];
    }
    if (on_ranks) dynamics.advance(s, steps_per_macro_step, &ramp);
    else mechanics::advance_ramped(s, ramp, steps_per_macro_step);
    contacts += mechanics::current_contacts(s).size();
  }
  dynamics.complete(s);
  barrier();
  if (contacts == 0) std::printf("#   (no contacts: the bed fell apart)\n");
  return seconds_since(t0);
}

}  // namespace

int run_mechanics_ranks_bench(const std::vector<std::size_t>& sizes, std::size_t steps, std::size_t relax_substeps,
                              std::size_t response_macro_steps) {
  if (numerics::launched_by_mpirun()) numerics::ensure_mpi();
  const int rank = numerics::world_rank(), ranks = numerics::world_size();
  if (rank == 0) {
    std::printf("# mechanics on %d rank%s: settled hcp glass bed (contact, friction, gravity), %zu steps of 1e-7 s per timing\n",
                ranks, ranks == 1 ? "" : "s", steps);
    std::printf("| method | ranks | N | wall [s] | particle-steps/s | ghosts (max rank) | halo msgs/step | halo kB/step (max rank) "
                "| exchange [s] | rebuilds | rebuild [s] | migrated | imbalance |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::fflush(stdout);
  }
  for (std::size_t n : sizes) {
    const mechanics::MechanicsSystem bed = settled_glass_bed(n);
    if (ranks == 1) {  // the serial stepper on the same bed: the decomposition's own cost on one rank
      mechanics::MechanicsSystem s = bed;
      const auto t0 = std::chrono::steady_clock::now();
      mechanics::advance(s, steps);
      const double t = seconds_since(t0);
      std::printf("| serial stepper | 1 | %zu | %.3f | %.3e | 0 | 0 | 0 | 0 | %zu | - | 0 | 1 |\n", n, t,
                  static_cast<double>(n) * static_cast<double>(steps) / t, s.neighbors.rebuilds() - bed.neighbors.rebuilds());
      std::fflush(stdout);
    }
    barrier();
    const auto t_build = std::chrono::steady_clock::now();
    mechanics::DomainMechanics domain(bed);
    const double build = most(seconds_since(t_build));
    barrier();
    const auto t0 = std::chrono::steady_clock::now();
    domain.advance(steps);
    barrier();
    const double t = seconds_since(t0);
    const mechanics::DomainStats st = domain.stats();
    const double ghosts = most(static_cast<double>(st.ghosts));
    const double messages = most(static_cast<double>(st.halo_messages));
    const double kb = most(static_cast<double>(st.halo_bytes) / 1e3);
    const double exchange = most(st.exchange_seconds), rebuild = most(st.rebuild_seconds);
    const double migrated = most(static_cast<double>(st.migrated));
    // What `tpd run` pays for a frame, a sample or a checkpoint (the whole bed on every rank), and for a
    // progress line (the motion alone).
    mechanics::MechanicsSystem whole = bed;
    barrier();
    const auto t_gather = std::chrono::steady_clock::now();
    domain.gather(whole);
    barrier();
    const double gather = seconds_since(t_gather);
    const auto t_motion = std::chrono::steady_clock::now();
    domain.gather_motion(whole);
    barrier();
    const double motion = seconds_since(t_motion);
    if (rank == 0) {
      std::printf("| decomposed | %d | %zu | %.3f | %.3e | %.0f | %.0f | %.1f | %.3f | %zu | %.3f | %.0f | %.3f |\n", ranks, n, t,
                  static_cast<double>(n) * static_cast<double>(steps) / t, ghosts, messages, kb, exchange, st.rebuilds - 1,
                  rebuild, migrated, st.imbalance);
      std::printf("#   (decomposing the bed took %.3f s; gathering the whole bed onto every rank, as `tpd run` does for a "
                  "frame, a sample or a checkpoint, %.3f s; its motion alone, as for a progress line, %.3f s)\n",
                  build, gather, motion);
      std::fflush(stdout);
    }
    if (response_macro_steps > 0) {
      auto response_row = [&](const char* method, double t) {
        if (rank == 0)
          std::printf("#   %s: %d rank%s, N %zu: %.3f s for %zu macro-steps of 100 DEM steps, %.3e particle-steps/s\n", method,
                      ranks, ranks == 1 ? "" : "s", n, t, response_macro_steps,
                      static_cast<double>(n) * 100.0 * static_cast<double>(response_macro_steps) / t);
        std::fflush(stdout);
      };
      if (ranks == 1) response_row("serial dynamic response", time_response(bed, response_macro_steps, false));
      response_row("dynamic response on ranks (decomposed once, motion gathered per macro-step)",
                   time_response(bed, response_macro_steps, true));
    }
    if (relax_substeps == 0) continue;
    auto relax_row = [&](const char* method, const RelaxTiming& t) {
      if (rank == 0)
        std::printf("#   %s: %d rank%s, N %zu: %.3f s, %llu substeps, %.3e particle-substeps/s, U %.2e%s\n", method, ranks,
                    ranks == 1 ? "" : "s", n, t.seconds, static_cast<unsigned long long>(t.result.substeps),
                    static_cast<double>(n) * static_cast<double>(t.result.substeps) / t.seconds, t.result.unbalanced,
                    t.result.converged ? " (balanced)" : "");
      std::fflush(stdout);
    };
    if (ranks == 1) relax_row("serial relaxation", time_relaxation(bed, relax_substeps, false));
    relax_row("relaxation on ranks (decomposed, then gathered)", time_relaxation(bed, relax_substeps, true));
  }
  return 0;
}

}  // namespace tpd::bench
