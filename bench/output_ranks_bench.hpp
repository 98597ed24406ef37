// `tpd bench output` (under `mpirun -np R`, or alone): what writing a run's files costs. The settled glass
// bed (bench/settled_bed.hpp) of each size: `frames` frames of frames.h5 (grains, contacts and their lines)
// and one checkpoint.h5 of its mechanics, written by one rank or by R ranks at once (parallel HDF5:
// io/frames_writer.hpp, io/checkpoint_file.hpp), into a scratch folder that is removed after. Per size the
// seconds per frame and per checkpoint, their megabytes and the rate.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace tpd::bench {

int run_output_bench(const std::vector<std::size_t>& sizes, std::size_t frames, const std::string& folder);

}  // namespace tpd::bench
