// The output files' cost on one or R ranks (bench/output_ranks_bench.hpp). Every rank builds the same bed;
// times are taken between barriers (the slowest rank's).
#include "bench/output_ranks_bench.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "bench/settled_bed.hpp"
#include "io/checkpoint_archive.hpp"
#include "io/checkpoint_file.hpp"
#include "io/frames_writer.hpp"
#include "mechanics/contact_graph.hpp"
#include "numerics/mpi_session.hpp"
#include "numerics/rank_collectives.hpp"

namespace tpd::bench {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double megabytes(const std::filesystem::path& p) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(p, ec);
  return ec ? 0.0 : static_cast<double>(size) / 1e6;
}

}  // namespace

int run_output_bench(const std::vector<std::size_t>& sizes, std::size_t frames, const std::string& folder) {
  numerics::ensure_mpi();
  const int rank = numerics::world_rank(), ranks = numerics::world_size();
  const io::RankShare share{rank, ranks};
  const std::filesystem::path dir = std::filesystem::path(folder) / ("tpd_bench_output_" + std::to_string(ranks));
  if (rank == 0) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::printf("# output on %d rank%s (%s HDF5): settled hcp glass bed, %zu frames and one checkpoint per size, in %s\n",
                ranks, ranks == 1 ? "" : "s", ranks == 1 ? "serial writes of the" : "collective writes, parallel",
                frames, dir.string().c_str());
    std::printf("| ranks | N | contacts | frame [s] | frame [MB] | frames MB/s | checkpoint [s] | checkpoint [MB] | checkpoint MB/s |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
  }
  numerics::barrier(ranks);
  for (std::size_t n : sizes) {
    const mechanics::MechanicsSystem bed = settled_glass_bed(n);
    const mechanics::ContactGraph& contacts = mechanics::current_contacts(bed);
    const std::filesystem::path h5 = dir / "frames.h5";
    double frame_seconds = 0.0, checkpoint_seconds = 0.0;
    {
      io::FramesWriter w(h5.string(), (dir / "frames.xmf").string(), bed, false, share);
      numerics::barrier(ranks);
      const auto t0 = std::chrono::steady_clock::now();
      for (std::size_t f = 0; f < frames; ++f) w.write(bed, contacts);
      numerics::barrier(ranks);
      frame_seconds = seconds_since(t0) / static_cast<double>(frames);
    }
    io::CheckpointData d;
    io::SaveArchive archive(d);
    mechanics::checkpoint_fields(archive, bed);
    numerics::barrier(ranks);
    const auto t0 = std::chrono::steady_clock::now();
    io::write_checkpoint((dir / "checkpoint.h5").string(), d, share);
    numerics::barrier(ranks);
    checkpoint_seconds = seconds_since(t0);
    if (rank == 0) {
      const double frame_mb = megabytes(h5) / static_cast<double>(frames), checkpoint_mb = megabytes(dir / "checkpoint.h5");
      std::printf("| %d | %zu | %zu | %.4f | %.2f | %.0f | %.4f | %.2f | %.0f |\n", ranks, n, contacts.size(), frame_seconds,
                  frame_mb, frame_mb / frame_seconds, checkpoint_seconds, checkpoint_mb, checkpoint_mb / checkpoint_seconds);
      std::fflush(stdout);
    }
    numerics::barrier(ranks);
  }
  if (rank == 0) std::filesystem::remove_all(dir);
  return 0;
}

}  // namespace tpd::bench
