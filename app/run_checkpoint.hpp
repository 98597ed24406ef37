// checkpoint.h5 of a run, written by the recorder (rank 0) and, on several MPI ranks, by every other rank
// at once (parallel HDF5: io/checkpoint_file.hpp). Each rank captures the scene and the stage loop's
// progress itself (the whole bed is on every rank at a checkpoint; a digest of every rank's data checks
// that it is the same everywhere), and what only the recorder knows (the run's identity and the
// recorder's own state) comes from rank 0.
#pragma once
#include <filesystem>
#include <vector>

#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "io/checkpoint_file.hpp"
#include "io/rank_share.hpp"

namespace tpd::app {

// Whether a checkpoint is written at this offer of the stage loop: rank 0's `here`, on every rank.
bool checkpoint_now(bool here, const io::RankShare& share);

// Writes out/checkpoint.h5: the scene, the progress, and `recorder` (rank 0's entries; ignored elsewhere).
// Throws io::WriteError when the file cannot be written, std::logic_error when the ranks' data differ.
void write_run_checkpoint(const std::filesystem::path& out, const coupling::Scene& sc, const coupling::StageCursor& cursor,
                          const std::vector<coupling::StageResult>& done, io::CheckpointData recorder,
                          const io::RankShare& share);

}  // namespace tpd::app
