// A run's checkpoint.h5 from one rank or from all at once (app/run_checkpoint.hpp).
#include "app/run_checkpoint.hpp"

#include <stdexcept>

#include "coupling/checkpoint.hpp"
#include "io/checkpoint_bytes.hpp"
#include "numerics/mpi_session.hpp"
#include "numerics/rank_collectives.hpp"

namespace tpd::app {

bool checkpoint_now(bool here, const io::RankShare& share) {
  return share.shared() ? numerics::from_rank_zero(here ? 1 : 0) != 0 : here;
}

void write_run_checkpoint(const std::filesystem::path& out, const coupling::Scene& sc, const coupling::StageCursor& cursor,
                          const std::vector<coupling::StageResult>& done, io::CheckpointData recorder,
                          const io::RankShare& share) {
  io::CheckpointData d;
  coupling::capture_scene(sc, d);
  coupling::capture_progress(cursor, done, d);
  if (share.shared()) {
    // The scene and progress are every rank's own; they must be the same bits everywhere, or the ranks
    // would write a file made of different states.
    const std::vector<std::uint64_t> digests =
        numerics::all_gather_equal(std::vector<std::uint64_t>{io::checkpoint_digest(d)}, share.ranks);
    for (std::uint64_t x : digests)
      if (x != digests.front())
        throw std::logic_error("the ranks' states differ at the checkpoint of t = " + std::to_string(sc.mechanics.time) +
                               " s (a bug of tpd's decomposition: please report it with the case)");
    std::vector<char> from_zero = share.rank == 0 ? io::checkpoint_bytes(recorder) : std::vector<char>{};
    numerics::broadcast_from_zero(from_zero, share.ranks);
    recorder = io::checkpoint_from_bytes(from_zero);
  }
  for (auto& [name, v] : recorder.reals) d.reals[name] = std::move(v);
  for (auto& [name, v] : recorder.integers) d.integers[name] = std::move(v);
  for (auto& [name, s] : recorder.texts) d.texts[name] = std::move(s);
  io::write_checkpoint((out / "checkpoint.h5").string(), d, share);
}

}  // namespace tpd::app
