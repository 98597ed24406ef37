// frames.h5: per frame the time, positions, velocities and radii of all N particles and the contact
// list, in chunked, extendible datasets flushed each frame; and frames.xmf beside it (XDMF 3, rewritten
// each frame) that ParaView opens: per frame the grains as points and the contacts as lines.
// Layout (docs/output.md has every dataset with its unit and shape): /time (F), /position (F,N,3) [m],
// /velocity (F,N,3) [m/s], /radius (F,N) [m], /id (N), /wall_point (F,P,3) [m] and /wall_normal (P,3)
// (plane walls), /temperature (F,N) [K] (only with conduction), /glued_wall (G) (rough walls: the last G
// grains are glued to these walls), /mass (N) [kg], attributes gravity (3) [m/s^2] and dimension;
// /contacts/offset (F+1), /contacts/pair (M,2) (j < 0: wall -(1+w)), /contacts/normal_force (M) [N],
// /contacts/tangential_force (M) [N], /contacts/line_point (2M,3) [m], /contacts/line_index (L,2), and with
// conduction /contacts/conductance (M) [W/K] and /contacts/heat_flow (M) [W] (into the pair's first grain).
// Grains are rows in the order of their ids (the order the run made them), whatever order the run keeps
// them in (mechanics/grain_ids.hpp): a grain has the same row in every frame, and contacts name grains by id.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mechanics/mechanics_system.hpp"
#include "mechanics/contact_graph.hpp"
#include "io/rank_share.hpp"

namespace tpd::io {

// The heat side of a frame (runs with conduction), per slot and per contact of the graph written.
struct FrameHeat {
  const double* temperature = nullptr;                   // [K] per grain
  const std::vector<double>* conductance = nullptr;      // [W/K] per contact (thermal::contact_conductances)
  const std::vector<double>* wall_temperature = nullptr; // [K] per wall at the frame's time
};

// A run on several MPI ranks writes frames.h5 collectively (parallel HDF5, MPI-IO): every rank makes the
// same writer and calls write() at the same frames with the same whole bed, and each writes its block of
// the frame's rows (grains by id and contacts in canonical order, split evenly over the ranks); rank 0
// alone fills the small tables (times, offsets, walls) and writes the XDMF index. The file is the one a
// serial run writes, byte for byte in its datasets.

class FramesWriter {
 public:
  FramesWriter(const std::string& h5_path, const std::string& xmf_path, const mechanics::MechanicsSystem& s,
               bool with_temperature, const RankShare& share = {});
  // Goes on with an existing frames.h5 (a resumed run): keeps its first keep_frames frames and drops
  // any written after the checkpoint.
  FramesWriter(const std::string& h5_path, const std::string& xmf_path, const mechanics::MechanicsSystem& s,
               bool with_temperature, std::size_t keep_frames, const RankShare& share = {});
  ~FramesWriter();
  FramesWriter(const FramesWriter&) = delete;
  FramesWriter& operator=(const FramesWriter&) = delete;

  // heat: required exactly when the writer was made with_temperature. contacts: the graph of s's state.
  void write(const mechanics::MechanicsSystem& s, const mechanics::ContactGraph& contacts,
             const FrameHeat* heat = nullptr);
  std::size_t frames() const { return times_.size(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string xmf_path_, h5_name_;
  std::size_t n_;
  bool with_temperature_;
  std::vector<double> times_;
  std::vector<std::uint64_t> contact_offsets_;  // /contacts/offset: frame k's contacts are rows [k], [k+1])
  void write_xmf() const;
  void append_frame(const mechanics::MechanicsSystem& s, const mechanics::ContactGraph& contacts,
                    const FrameHeat* heat);
  void append_lines(const mechanics::MechanicsSystem& s, const mechanics::ContactGraph& contacts, const FrameHeat* heat);
};

}  // namespace tpd::io
