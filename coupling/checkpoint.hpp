// A scene's whole state in a checkpoint and back: particles (positions, velocities, spins, forces,
// radii, masses), walls, the neighbour list with its contact history, the wall history, the clock,
// temperatures, wall heat, wall-temperature overrides, the split's statistics, and where the protocol
// is (StageCursor) with the results of the finished stages. Restoring into a scene built from the same
// case gives back the state bit for bit.
#pragma once
#include <vector>

#include "coupling/scene.hpp"
#include "coupling/stages.hpp"
#include "io/checkpoint_file.hpp"

namespace tpd::coupling {

void capture_scene(const Scene& scene, io::CheckpointData& out);
// Throws io::CaseError when the checkpoint does not fit the scene (another case, other effects).
void restore_scene(Scene& scene, const io::CheckpointData& in);

void capture_progress(const StageCursor& cursor, const std::vector<StageResult>& done, io::CheckpointData& out);
StageCursor restore_cursor(const io::CheckpointData& in);
std::vector<StageResult> restore_results(const io::CheckpointData& in);

}  // namespace tpd::coupling
