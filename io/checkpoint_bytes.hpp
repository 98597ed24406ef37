// A CheckpointData (io/checkpoint_file.hpp) as one run of bytes and back: what one MPI rank sends the
// others of a checkpoint, and what a digest compares. Per entry its kind, its name and its values, every
// length a std::uint64_t before what it counts; entries in the maps' (name) order.
#pragma once
#include <cstdint>
#include <vector>

#include "io/checkpoint_file.hpp"

namespace tpd::io {

std::vector<char> checkpoint_bytes(const CheckpointData& data);
// Throws std::invalid_argument on bytes that checkpoint_bytes did not make.
CheckpointData checkpoint_from_bytes(const std::vector<char>& bytes);
// FNV-1a of checkpoint_bytes(data), without making them.
std::uint64_t checkpoint_digest(const CheckpointData& data);

}  // namespace tpd::io
