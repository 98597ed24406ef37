// checkpoint.h5: a run's whole state as named flat arrays (doubles, 64-bit integers) and texts, written
// atomically (to checkpoint.h5.tmp, then renamed over the old one) so that a kill at any moment leaves
// the previous checkpoint or the new one, never half of one. What the names mean is the writer's
// business (coupling/checkpoint.cpp); this file only stores them.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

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

void write_checkpoint(const std::string& path, const CheckpointData& data);
CheckpointData read_checkpoint(const std::string& path);  // throws CaseError naming the file

}  // namespace tpd::io
