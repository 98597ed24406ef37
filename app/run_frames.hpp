// A run's frames.h5 and frames.xmf, opened and written alike by the recorder (rank 0) and, on several MPI
// ranks, by every other rank: the writes are collective there (io/frames_writer.hpp), so each rank opens
// the file at the same point of the run and writes the same frames.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>

#include "coupling/frame_heat.hpp"
#include "coupling/scene.hpp"
#include "io/frames_writer.hpp"

namespace tpd::app {

class RunFrames {
 public:
  // Opens frames.h5 in `out`: new, or (keep_frames given: resuming) the file there with its first
  // keep_frames frames kept. Throws io::h5::Error or std::runtime_error when it cannot.
  void open(const std::filesystem::path& out, const coupling::Scene& scene, std::optional<std::int64_t> keep_frames,
            const io::RankShare& share);
  bool is_open() const { return writer_.has_value(); }
  // The scene's frame: grains, contacts and (with conduction) the heat side.
  void write(const coupling::Scene& sc);
  std::size_t frames() const { return writer_ ? writer_->frames() : 0; }

 private:
  std::optional<io::FramesWriter> writer_;
  coupling::FrameHeatBuffers heat_;  // a frame's heat side (runs with conduction)
};

}  // namespace tpd::app
