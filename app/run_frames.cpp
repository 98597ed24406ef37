// frames.h5 of a run (app/run_frames.hpp): where it lives and what one frame holds.
#include "app/run_frames.hpp"

#include "mechanics/contact_graph.hpp"

namespace tpd::app {

void RunFrames::open(const std::filesystem::path& out, const coupling::Scene& scene,
                     std::optional<std::int64_t> keep_frames, const io::RankShare& share) {
  writer_.reset();
  const std::string h5 = (out / "frames.h5").string(), xmf = (out / "frames.xmf").string();
  if (keep_frames)
    writer_.emplace(h5, xmf, scene.mechanics, scene.thermal.has_value(), static_cast<std::size_t>(*keep_frames), share);
  else
    writer_.emplace(h5, xmf, scene.mechanics, scene.thermal.has_value(), share);
}

void RunFrames::write(const coupling::Scene& sc) {
  const mechanics::ContactGraph& contacts = mechanics::current_contacts(sc.mechanics);
  if (sc.thermal) {
    const io::FrameHeat heat = coupling::frame_heat(sc, contacts, heat_);
    writer_->write(sc.mechanics, contacts, &heat);
  } else {
    writer_->write(sc.mechanics, contacts);
  }
}

}  // namespace tpd::app
