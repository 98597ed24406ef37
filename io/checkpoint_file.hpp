// checkpoint.h5: a run's whole state as named flat arrays (doubles, 64-bit integers) and texts, written
// atomically (to checkpoint.h5.tmp, then renamed over the old one) so that a kill at any moment leaves
// the previous checkpoint or the new one, never half of one. What the names mean is the writer's
// business (coupling/checkpoint.cpp); this file only stores them. On several MPI ranks every rank writes
// its block of each list into the one file (parallel HDF5); the file is the one a serial run writes.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "io/rank_share.hpp"

namespace tpd::io {

struct CheckpointData {
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<std::int64_t>> integers;
  std::map<std::string, std::string> texts;

  // Typed access that names what is missing: a CaseError on a file without the entry.
  const std::vector<double>& real(const std::string& name) const;
  const std::vector<std::int64_t>& integer(const std::string& name) const;
  const std::string& text(const std::string& name) const;
};

// share.ranks > 1: every rank calls it at once with the same data (names, sizes and values); rank 0
// renames the file into place once every rank has written its part.
void write_checkpoint(const std::string& path, const CheckpointData& data, const RankShare& share = {});
CheckpointData read_checkpoint(const std::string& path);  // throws CaseError naming the file

}  // namespace tpd::io
