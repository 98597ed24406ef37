// The packing a case describes: an earlier run's frame or seeded lattice sites and radii; which material
// each grain gets (a seeded draw of exactly round(f N) each, or by size); and the mechanics time step,
// dt = contact.time_step, or time_step_fraction x min_i pi r_i sqrt(rho_i / G_i) / (0.1631 nu_i + 0.8766).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "io/case_error.hpp"
#include "io/case_file.hpp"
#include "io/frames_reader.hpp"
#include "mechanics/contact_law.hpp"

namespace tpd::io {

using mechanics::Vec3;

std::uint32_t run_wall_index(const Case& c, std::size_t k) {
  const bool plane = c.walls[k].type == WallSpec::Type::plane;
  std::uint32_t index = 0;
  for (std::size_t q = 0; q < c.walls.size(); ++q) {
    const bool q_plane = c.walls[q].type == WallSpec::Type::plane;
    if (plane ? (q_plane && q < k) : (q_plane || q < k)) ++index;
  }
  return index;
}

namespace {

// Whether a grain of radius r at x lies inside every wall of the case (but `skip`) by its radius.
bool inside_walls(const Case& c, const Vec3& x, double r, std::size_t skip = ~std::size_t{0}) {
  for (std::size_t k = 0; k < c.walls.size(); ++k) {
    if (k == skip) continue;
    const WallSpec& w = c.walls[k];
    if (w.type == WallSpec::Type::plane && mechanics::dot(x - w.point, w.normal) < r) return false;
    if (w.type == WallSpec::Type::cylinder && std::hypot(x.x - w.axis_x, x.y - w.axis_y) + r > w.radius) return false;
  }
  return true;
}

// The glued layers of the case's rough walls, one after the other, for a poured packing: on a plane the
// insertion region's projection, on a cylinder the band from the region's bottom to rough_top.
mechanics::GluedLayer rough_wall_layers(const Case& c) {
  const ParticleSpec& ps = c.particles;
  mechanics::GluedLayer layer;
  const double r_mean = 0.5 * ps.radii.mean_diameter;  // [m]
  for (std::size_t k = 0; k < c.walls.size(); ++k) {
    const WallSpec& w = c.walls[k];
    if (!w.rough) continue;
    mechanics::GluePatch patch;
    if (w.type == WallSpec::Type::plane) {
      patch.kind = mechanics::GluePatch::Kind::plane;
      patch.point = w.point, patch.normal = w.normal;
      patch.lo = ps.insertion.region_min, patch.hi = ps.insertion.region_max;
    } else {
      patch.kind = mechanics::GluePatch::Kind::cylinder;
      patch.axis_x = w.axis_x, patch.axis_y = w.axis_y, patch.radius = w.radius;
      patch.z_min = ps.insertion.region_min.z, patch.z_max = w.rough_top;
    }
    // Twice the grains that would tile the patch: RSA covers about 0.55 of it. Beyond them, cycle.
    const double tiles = patch.area() / (std::numbers::pi * r_mean * r_mean);
    constexpr double max_glued = 2e6;  // a run holds about 0.5 KiB per grain; more is a typo, not a wall
    if (!(0.55 * tiles <= max_glued))
      throw CaseError("wall \"" + w.name + "\" would be rough with about " + std::to_string(std::llround(std::min(0.55 * tiles, 1e18))) +
                      " glued grains (at most 2e6): shrink particles.insert's region" +
                      (w.type == WallSpec::Type::cylinder ? " or walls.rough_top" : ""));
    const auto count = static_cast<std::size_t>(std::min(2.0 * tiles, 1e8)) + 64;
    const std::uint64_t seed = ps.seed + 7919 * (k + 1);
    const std::vector<double> radii = mechanics::draw_radii(ps.radii, count, seed);
    const double r_max = *std::max_element(radii.begin(), radii.end());
    mechanics::glue_layer(
        patch, run_wall_index(c, k), [&](std::size_t i) { return radii[i % radii.size()]; }, r_max, seed,
        [&](const Vec3& x, double r) { return inside_walls(c, x, r, k); }, layer);
  }
  return layer;
}

}  // namespace

InitialPacking initial_packing(const Case& c, const Frame* frame) {
  const ParticleSpec& ps = c.particles;
  InitialPacking out;
  if (!ps.from_frames.empty()) {
    const Frame f = frame ? *frame : read_frame(ps.from_frames, ps.frame);
    // The frame's last glued_wall.size() grains are glued (read_frame checked the count).
    const auto mobile = static_cast<std::ptrdiff_t>(f.position.size() - f.glued_wall.size());
    out.positions.assign(f.position.begin(), f.position.begin() + mobile);
    out.radii.assign(f.radius.begin(), f.radius.begin() + mobile);
    out.glued.position.assign(f.position.begin() + mobile, f.position.end());
    out.glued.radius.assign(f.radius.begin() + mobile, f.radius.end());
    out.glued.wall = f.glued_wall;
    out.plane_points = f.wall_point;
    out.material = assign_materials(ps, out.radii);
    return out;
  }
  out.radii = mechanics::draw_radii(ps.radii, ps.count, ps.seed);
  double r_max = 0.0;
  for (double r : out.radii) r_max = std::max(r_max, r);
  auto accept = [&](const Vec3& x) {
    for (const WallSpec& w : c.walls) {
      if (w.type == WallSpec::Type::plane && mechanics::dot(x - w.point, w.normal) < r_max + ps.lattice.perturbation) return false;
      if (w.type == WallSpec::Type::cylinder && std::hypot(x.x - w.axis_x, x.y - w.axis_y) + r_max + ps.lattice.perturbation > w.radius)
        return false;
    }
    return true;
  };
  if (ps.arrangement == ParticleSpec::Arrangement::insertion) {
    // The rough walls' glued grains first; then each grain inside every wall by its own radius, clear of them.
    out.glued = rough_wall_layers(c);
    double reach = r_max;  // [m]
    for (double r : out.glued.radius) reach = std::max(reach, r);
    const mechanics::LayerIndex glued(out.glued, reach);
    auto inside = [&](const Vec3& x, double r) { return inside_walls(c, x, r) && !glued.overlaps(x, r); };
    out.positions = mechanics::random_insertion(ps.insertion, out.radii, ps.seed, inside);
    if (out.positions.size() < ps.count)
      throw CaseError("random insertion placed " + std::to_string(out.positions.size()) + " of " + std::to_string(ps.count) +
                      " grains (each drawn up to particles.insert.max_attempts times): enlarge particles.insert.region_max");
    out.material = assign_materials(ps, out.radii);
    return out;
  }
  out.positions = mechanics::lattice_sites(ps.lattice, ps.count, ps.seed, accept);
  if (out.positions.size() < ps.count)
    throw CaseError("only " + std::to_string(out.positions.size()) + " lattice sites fit in the region and walls, " +
                    std::to_string(ps.count) + " asked for: enlarge particles.lattice.region_max or reduce the count");
  out.material = assign_materials(ps, out.radii);
  return out;
}

std::vector<std::uint16_t> assign_materials(const ParticleSpec& ps, const std::vector<double>& radii) {
  const std::size_t n = radii.size();
  std::vector<std::uint16_t> out(n, 0);
  if (ps.materials.size() <= 1) return out;
  // Exactly round(f_k N) grains per material, the rounding remainder to the first.
  std::vector<std::size_t> counts(ps.fractions.size());
  std::size_t assigned = 0;
  for (std::size_t k = 1; k < counts.size(); ++k) {
    counts[k] = static_cast<std::size_t>(std::llround(ps.fractions[k] * static_cast<double>(n)));
    counts[k] = std::min(counts[k], n - assigned);
    assigned += counts[k];
  }
  counts[0] = n - assigned;
  std::vector<std::uint16_t> labels;
  labels.reserve(n);
  for (std::size_t k = 0; k < counts.size(); ++k) labels.insert(labels.end(), counts[k], static_cast<std::uint16_t>(k));
  if (ps.assign == ParticleSpec::Assign::by_size) {
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return radii[a] > radii[b]; });
    for (std::size_t rank = 0; rank < n; ++rank) out[order[rank]] = labels[rank];
    return out;
  }
  // Fisher-Yates with our own index draw, so the assignment does not depend on the standard library.
  std::mt19937_64 rng(ps.seed ^ 0x5851f42d4c957f2dULL);
  for (std::size_t i = n; i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(rng() % i);
    std::swap(labels[i - 1], labels[j]);
  }
  return labels;
}

double smallest_rayleigh_time(const Case& c, const InitialPacking& packing) {
  double t = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < packing.radii.size(); ++i) {
    const mechanics::Material& m = c.materials.at(c.particles.materials.at(packing.material.at(i)));
    t = std::min(t, mechanics::rayleigh_time(packing.radii[i], m.density, m.shear_modulus(), m.poisson_ratio));
  }
  return t;
}

double mechanics_time_step(const Case& c, const InitialPacking& packing) {
  if (c.time_step) return *c.time_step;
  return c.time_step_fraction * smallest_rayleigh_time(c, packing);
}

}  // namespace tpd::io
