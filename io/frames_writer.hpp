// frames.h5: per frame the time, positions, velocities and radii of all N particles and the contact
// list (pairs and elastic normal forces), in chunked, extendible datasets flushed each frame; and
// frames.xmf beside it (XDMF 3, rewritten each frame) that ParaView opens as points with a radius.
// Layout: /time (F), /position (F,N,3) [m], /velocity (F,N,3) [m/s], /radius (F,N) [m],
// /wall_point (F,P,3) [m] and /wall_normal (P,3) (plane walls), /temperature (F,N) [K] (only with conduction),
// /glued_wall (G) (rough walls: the last G grains are glued to these walls), /mass (N) [kg], attribute
// gravity (3) [m/s^2],
// /contacts/offset (F+1), /contacts/pair (M,2) (j < 0: wall -(1+w)), /contacts/normal_force (M) [N].
// Grains are rows in the order of their ids (the order the run made them), whatever order the run keeps
// them in (mechanics/grain_ids.hpp): a grain has the same row in every frame, and contacts name grains by id.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "mechanics/mechanics_system.hpp"
#include "mechanics/contact_graph.hpp"

namespace tpd::io {

class FramesWriter {
 public:
  FramesWriter(const std::string& h5_path, const std::string& xmf_path, const mechanics::MechanicsSystem& s,
               bool with_temperature);
  // Goes on with an existing frames.h5 (a resumed run): keeps its first keep_frames frames and drops
  // any written after the checkpoint.
  FramesWriter(const std::string& h5_path, const std::string& xmf_path, const mechanics::MechanicsSystem& s,
               bool with_temperature, std::size_t keep_frames);
  ~FramesWriter();
  FramesWriter(const FramesWriter&) = delete;
  FramesWriter& operator=(const FramesWriter&) = delete;

  // temperature: [K] per particle, required exactly when the writer was made with_temperature.
  void write(const mechanics::MechanicsSystem& s, const mechanics::ContactGraph& contacts,
             const double* temperature = nullptr);
  std::size_t frames() const { return times_.size(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string xmf_path_, h5_name_;
  std::size_t n_;
  bool with_temperature_;
  std::vector<double> times_;
  void write_xmf() const;
  void append_frame(const mechanics::MechanicsSystem& s, const mechanics::ContactGraph& contacts,
                    const double* temperature);
};

}  // namespace tpd::io
