// frames.xmf: the XDMF 3 index through which ParaView reads frames.h5 (io/frames_writer.hpp), as two
// temporal collections: `grains`, per frame the grains as points with radius, velocity, temperature and id;
// `contacts`, per frame the contacts as lines (pairs of /contacts/line_point rows joined by
// /contacts/line_index) with their forces, conductance and heat flow as cell data.
#pragma once
#include <cstdint>
#include <span>
#include <string>

namespace tpd::io {

struct FramesIndex {
  std::string h5_name;                          // frames.h5's file name; the index lies beside it
  std::uint64_t grains = 0;                     // N
  bool with_temperature = false;                // /temperature, /contacts/conductance and heat_flow exist
  bool lines = false;                           // the contact lines and /id exist (files before them: none)
  std::span<const double> times;                // [s] per frame
  std::span<const std::uint64_t> contact_offsets;  // /contacts/offset: F + 1 entries
  std::uint64_t line_index_rows = 0;            // rows of /contacts/line_index
};

// Writes the index atomically (to xmf_path.tmp, then renamed); a WriteError when it cannot.
void write_frames_index(const std::string& xmf_path, const FramesIndex& index);

}  // namespace tpd::io
