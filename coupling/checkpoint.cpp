// Scene state <-> named arrays of a checkpoint; see checkpoint.hpp. Vectors are stored flat (x, y, z).
#include "coupling/checkpoint.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "io/case_error.hpp"
#include "io/checkpoint_archive.hpp"
#include "coupling/scene_order.hpp"
#include "mechanics/spatial_sort.hpp"

namespace tpd::coupling {

// Each state struct names its own fields once (checkpoint_fields beside it); here they are put together.
void capture_scene(const Scene& scene, io::CheckpointData& out) {
  io::SaveArchive a(out);
  checkpoint_fields(a, scene.mechanics);
  if (scene.thermal) checkpoint_fields(a, *scene.thermal);
  if (scene.coupling) checkpoint_fields(a, scene.coupling->stats);
}

namespace {

// A list that does not fit the particles would send the force loop out of bounds: refuse it.
void check_lists(const mechanics::MechanicsSystem& s) {
  const std::size_t N = s.particles.size();
  const auto& nb = s.neighbors;
  // With friction every listed pair carries its spring; without it the list has none.
  const std::size_t springs = s.model.friction ? nb.partner.size() : 0;
  bool lists_ok = nb.offset.size() == N + 1 && nb.offset.front() == 0 && nb.offset.back() == nb.partner.size() &&
                  nb.history.size() == springs && nb.particles_at_build() == N;
  for (std::size_t i = 0; lists_ok && i < N; ++i) lists_ok = nb.offset[i] <= nb.offset[i + 1];
  for (std::size_t k = 0; lists_ok && k < nb.partner.size(); ++k) lists_ok = nb.partner[k] < N;
  for (const auto& w : s.walls.planes) {
    const auto m = static_cast<int>(w.motion);
    lists_ok = lists_ok && m >= 0 && m <= 2;
  }
  if (!lists_ok)
    throw io::CaseError("the checkpoint's neighbour lists or wall motions do not fit its " + std::to_string(N) +
                        " particles (the file is damaged; start the run again)");
}

// A run sorts its grains (coupling/scene_order.hpp), so the checkpoint's slot k holds grain ids[k]; the
// scene built again from the case holds its grains in id order. Put them in the checkpoint's order first,
// with everything the case gave each grain (material, mass, capacity), so the fields restored next land
// on the grains they belong to.
void take_checkpoint_order(Scene& scene, const io::CheckpointData& in) {
  const auto found = in.integers.find("particles/id");
  if (found == in.integers.end()) return;  // a file from before sorting: id order
  const std::vector<std::int64_t>& ids = found->second;
  const mechanics::Particles& p = scene.mechanics.particles;
  const std::size_t n = p.size();
  std::vector<std::uint32_t> slot_of(n, ~std::uint32_t{0});  // the scene's slot of each id
  for (std::size_t k = 0; k < n; ++k)
    if (p.id[k] < n) slot_of[p.id[k]] = static_cast<std::uint32_t>(k);
  std::vector<std::uint32_t> order(n);
  std::vector<bool> taken(n, false);
  bool ok = ids.size() == n;
  for (std::size_t k = 0; ok && k < n; ++k) {
    ok = ids[k] >= 0 && static_cast<std::size_t>(ids[k]) < n && slot_of[static_cast<std::size_t>(ids[k])] < n;
    if (!ok) break;
    order[k] = slot_of[static_cast<std::size_t>(ids[k])];
    ok = !taken[order[k]] && (k < p.mobile) == (order[k] < p.mobile);  // each grain once, moving before glued
    taken[order[k]] = true;
  }
  if (!ok)
    throw io::CaseError("checkpoint: particles/id is not an order of this case's " + std::to_string(n) +
                        " grains (the file is damaged, or it belongs to another case)");
  if (!mechanics::is_identity(order)) apply_order(scene, order);
}

}  // namespace

void restore_scene(Scene& scene, const io::CheckpointData& in) {
  take_checkpoint_order(scene, in);
  io::LoadArchive a(in);
  checkpoint_fields(a, scene.mechanics);
  check_lists(scene.mechanics);
  if (scene.thermal) checkpoint_fields(a, *scene.thermal);
  if (scene.coupling) checkpoint_fields(a, scene.coupling->stats);
}

void capture_progress(const StageCursor& cursor, const std::vector<StageResult>& done, io::CheckpointData& out) {
  io::SaveArchive a(out);
  checkpoint_fields(a, cursor);
  std::vector<double> times;
  std::vector<std::int64_t> steps;
  std::string names;  // per stage: name \t type \t ended_by \n
  for (const StageResult& r : done) {
    times.insert(times.end(), {r.start_time, r.end_time, r.kinetic_energy});
    steps.push_back(static_cast<std::int64_t>(r.steps));
    names += r.name + "\t" + name_of(r.type) + "\t" + name_of(r.ended_by) + "\n";
  }
  out.reals["results"] = times;
  out.integers["results"] = steps;
  out.texts["results"] = names;
}

StageCursor restore_cursor(const io::CheckpointData& in) {
  io::LoadArchive a(in);
  StageCursor c;
  checkpoint_fields(a, c);
  return c;
}

std::vector<StageResult> restore_results(const io::CheckpointData& in) {
  const auto& times = in.real("results");
  const auto& steps = in.integer("results");
  std::vector<StageResult> out;
  std::size_t k = 0, at = 0;
  const std::string& text = in.text("results");
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end - at);
    at = end == std::string::npos ? text.size() : end + 1;
    StageResult r;
    const std::size_t t1 = line.find('\t'), t2 = line.find('\t', t1 + 1);
    r.name = line.substr(0, t1);
    const auto type = stage_type_named(line.substr(t1 + 1, t2 - t1 - 1));
    const auto ended = stage_end_named(line.substr(t2 + 1));
    if (t1 == std::string::npos || t2 == std::string::npos || !type || !ended)
      throw io::CaseError("the checkpoint's stage results are damaged (\"" + line + "\"); start the run again");
    r.type = *type;
    r.ended_by = *ended;
    r.start_time = times.at(3 * k);
    r.end_time = times.at(3 * k + 1);
    r.kinetic_energy = times.at(3 * k + 2);
    r.steps = static_cast<std::uint64_t>(steps.at(k));
    out.push_back(r);
    ++k;
  }
  return out;
}

}  // namespace tpd::coupling
