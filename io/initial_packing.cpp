// The packing a case describes: an earlier run's frame or seeded lattice sites and radii; which material
// each grain gets (a seeded draw of exactly round(f N) each, or by size); and the mechanics time step,
// dt = contact.time_step, or time_step_fraction x min_i pi r_i sqrt(rho_i / G_i) / (0.1631 nu_i + 0.8766).
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "io/case_error.hpp"
#include "io/case_file.hpp"
#include "io/frames_reader.hpp"
#include "mechanics/contact_law.hpp"

namespace tpd::io {

using mechanics::Vec3;

InitialPacking initial_packing(const Case& c, const Frame* frame) {
  const ParticleSpec& ps = c.particles;
  InitialPacking out;
  if (!ps.from_frames.empty()) {
    const Frame f = frame ? *frame : read_frame(ps.from_frames, ps.frame);
    out.positions = f.position;
    out.radii = f.radius;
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
    // Each grain inside every wall by its own radius.
    auto inside = [&](const Vec3& x, double r) {
      for (const WallSpec& w : c.walls) {
        if (w.type == WallSpec::Type::plane && mechanics::dot(x - w.point, w.normal) < r) return false;
        if (w.type == WallSpec::Type::cylinder && std::hypot(x.x - w.axis_x, x.y - w.axis_y) + r > w.radius) return false;
      }
      return true;
    };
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
