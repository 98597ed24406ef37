// [particles]: one material or a mixture, and the packing: an earlier run's frame (from_frames) or a seeded
// lattice with a size distribution.
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

#include "io/case_reading.hpp"

namespace tpd::io::detail {

namespace {

// particles.material, or particles.materials with their number fractions and how they are assigned.
void read_particle_materials(TomlReader* p, const Case& c, ParticleSpec& ps) {
  if (p->has("material") == p->has("materials"))
    p->fail_here("give either particles.material (one material) or particles.materials with particles.fractions (a mixture)");
  if (p->has("material")) {
    ps.materials = {p->string("material", std::nullopt)};
    check_material(c, *p, "material", ps.materials.front());
    ps.fractions = {1.0};
    for (const char* key : {"fractions", "assign"})
      if (p->has(key)) p->fail(key, "only with particles.materials (a mixture)");
  } else {
    ps.materials = p->strings("materials");
    if (ps.materials.empty() || ps.materials.size() > 16) p->fail("materials", "expected 1 to 16 material names");
    std::set<std::string> seen;
    for (const std::string& m : ps.materials) {
      check_material(c, *p, "materials", m);
      if (!seen.insert(m).second) p->fail("materials", "material \"" + m + "\" is listed twice");
    }
    ps.fractions = p->numbers("fractions", {}, Range{0.0, 1.0, false, true});
    if (ps.fractions.size() != ps.materials.size())
      p->fail("fractions", "expected one number fraction per material (" + std::to_string(ps.materials.size()) + ")");
    double sum = 0.0;
    for (double f : ps.fractions) sum += f;
    if (std::abs(sum - 1.0) > 1e-9) p->fail("fractions", "the number fractions must sum to 1");
    const std::string assign = p->choice("assign", "random", {"random", "by_size"});
    ps.assign = assign == "by_size" ? ParticleSpec::Assign::by_size : ParticleSpec::Assign::random;
  }
}

// The packing of an earlier run: every lattice and size key would be ignored, so none is allowed (a
// mixture's seed excepted: the materials are drawn again, as the earlier run drew them).
void read_from_frames(TomlReader* p, const std::string& file, ParticleSpec& ps, std::optional<Frame>& frame) {
  for (const char* key : {"lattice", "insert", "diameter", "distribution", "spread"})
    if (p->has(key)) p->fail(key, "not used with particles.from_frames (the packing comes from the file)");
  if (p->has("seed") && ps.materials.size() == 1)
    p->fail("seed", "not used with particles.from_frames and one material (the packing comes from the file)");
  ps.seed = static_cast<std::uint64_t>(p->integer("seed", 1, 0, std::numeric_limits<long>::max()));
  std::string path = p->string("from_frames", std::nullopt);
  if (!path.empty() && path[0] != '/') {
    const auto dir = std::filesystem::path(file).parent_path();
    if (!dir.empty() && !std::filesystem::exists(path)) path = (dir / path).string();
  }
  ps.from_frames = path;
  ps.frame = p->integer("frame", -1, std::numeric_limits<long>::min(), std::numeric_limits<long>::max());
  Frame& f = frame.emplace();
  try {
    f = read_frame(ps.from_frames, ps.frame);
  } catch (const CaseError& e) {
    p->fail("from_frames", e.what());
  }
  ps.count = f.position.size();
  ps.frame_digest = frame_digest(f);
  if (p->has("count") && static_cast<std::size_t>(p->integer("count", std::nullopt, 1, 100000000)) != ps.count)
    p->fail("count", "the frame holds " + std::to_string(ps.count) + " particles");
  p->integer("count", 0, 0, 0);
  double mean = 0.0;
  for (double r : f.radius) mean += 2.0 * r / static_cast<double>(f.radius.size());
  ps.radii.mean_diameter = mean;
  p->finish();
}

// [particles.insert]: the box the random centres are drawn in, and how often a grain may be drawn again.
void read_insertion(TomlReader& t, const Case& c, ParticleSpec& ps) {
  ps.arrangement = ParticleSpec::Arrangement::insertion;
  ps.insertion.dimension = c.dimension;
  ps.insertion.region_min = t.vec3("region_min", std::nullopt);
  ps.insertion.region_max = t.vec3("region_max", std::nullopt);
  if (c.dimension == 2) ps.insertion.region_min.z = ps.insertion.region_max.z = 0.0;
  const mechanics::Vec3 span = ps.insertion.region_max - ps.insertion.region_min;
  if (!(span.x > 0.0) || !(span.y > 0.0) || (c.dimension == 3 && !(span.z > 0.0)))
    t.fail("region_max", "must lie above region_min along every axis");
  // A region of more than 1e6 mean diameters along an axis is a typo, not a bed.
  for (double extent : {span.x, span.y, span.z})
    if (!std::isfinite(extent) || extent > 1e6 * ps.radii.mean_diameter)
      t.fail("region_max", "the region spans more than 1e6 grain diameters along an axis");
  ps.insertion.max_attempts = static_cast<std::uint64_t>(t.integer("max_attempts", 100000, 1, 100000000));
  t.finish();
}

// A seeded lattice or insertion: count, sizes and the lattice (or insertion) table.
void read_lattice_packing(TomlReader* p, const Case& c, ParticleSpec& ps) {
  using mechanics::Vec3;
  p->string("from_frames", "");
  p->forbid("frame", "only with particles.from_frames (which frame of that file to start from)");
  ps.count = static_cast<std::size_t>(p->integer("count", std::nullopt, 1, 100000000));
  // A run holds about 0.5 KiB per grain (docs/performance.md); refuse before allocating what the
  // machine does not have.
  const double need = 600.0 * static_cast<double>(ps.count), have = physical_memory_bytes();
  if (have > 0.0 && need > 0.8 * have)
    p->fail("count", std::to_string(ps.count) + " grains need about " + std::to_string(std::llround(need / 1e9)) +
                         " GB; this machine has " + std::to_string(std::llround(have / 1e9)) +
                         " GB (at most about " + std::to_string(std::llround(0.8 * have / 600.0)) + " grains)");
  ps.seed = static_cast<std::uint64_t>(p->integer("seed", 1, 0, std::numeric_limits<long>::max()));
  ps.radii.mean_diameter = p->number("diameter", std::nullopt, positive);
  const std::string dist = p->choice("distribution", "monodisperse", {"monodisperse", "uniform", "normal"});
  ps.radii.distribution = dist == "uniform" ? mechanics::RadiusDistribution::uniform
                          : dist == "normal" ? mechanics::RadiusDistribution::normal
                                             : mechanics::RadiusDistribution::monodisperse;
  ps.radii.spread = p->number("spread", 0.0, Range{0.0, dist == "normal" ? 0.45 : 0.9});
  if (dist != "monodisperse" && !p->has("spread")) p->fail("spread", "missing; a " + dist + " distribution needs it");
  if (p->has("lattice") && p->has("insert"))
    p->fail("insert", "give [particles.lattice] or [particles.insert], not both");
  if (auto ins = p->table("insert")) {
    read_insertion(*ins, c, ps);
    p->finish();
    return;
  }
  auto l = p->table("lattice");
  if (!l) p->fail_here("missing table [particles.lattice] or [particles.insert] (or give particles.from_frames)");
  ps.lattice.dimension = c.dimension;
  const std::string kind = l->choice("type", c.dimension == 2 ? "hexagonal" : "hcp",
                                     c.dimension == 2 ? std::vector<std::string>{"hexagonal"}
                                                      : std::vector<std::string>{"cubic", "hcp"});
  ps.lattice.kind = kind == "cubic" ? mechanics::LatticeKind::cubic
                    : kind == "hcp" ? mechanics::LatticeKind::hcp
                                    : mechanics::LatticeKind::hexagonal;
  const double d_max = ps.radii.mean_diameter *
                       (1.0 + (dist == "normal" ? 2.0 : 1.0) * (dist == "monodisperse" ? 0.0 : ps.radii.spread));
  ps.lattice.spacing = l->number("spacing", std::nullopt, positive);
  ps.lattice.perturbation = l->number("perturbation", 0.0, non_negative);
  if (ps.lattice.spacing < d_max + 2.0 * ps.lattice.perturbation) {
    std::ostringstream s;
    s.precision(6);
    s << "grains would overlap at the start: spacing must be >= the largest diameter (" << d_max
      << " m) plus twice the perturbation";
    l->fail("spacing", s.str());
  }
  ps.lattice.region_min = l->vec3("region_min", std::nullopt);
  ps.lattice.region_max = l->vec3("region_max", std::nullopt);
  if (c.dimension == 2) ps.lattice.region_min.z = ps.lattice.region_max.z = 0.0;
  // The lattice is walked row by row: a region of more than max_lattice_span spacings along an axis
  // is a typo, not a bed (and would take forever).
  constexpr double max_lattice_span = 1e6;
  const Vec3 span = ps.lattice.region_max - ps.lattice.region_min;
  for (double extent : {span.x, span.y, span.z})
    if (extent / ps.lattice.spacing > max_lattice_span)
      l->fail("region_max", "the region spans more than 1e6 lattice spacings along an axis");
  l->finish();
  p->finish();
}

}  // namespace

ParticleSpec read_particles(TomlReader& root, const Case& c, const std::string& file, std::optional<Frame>& frame) {
  auto p = root.table("particles");
  if (!p) root.fail_here("missing table [particles]");
  ParticleSpec ps;
  read_particle_materials(&*p, c, ps);
  if (p->has("from_frames")) read_from_frames(&*p, file, ps, frame);
  else read_lattice_packing(&*p, c, ps);
  return ps;
}

}  // namespace tpd::io::detail
