// The health check: finiteness first (a NaN position would poison the contact pass), then the walls'
// order around the grains, then the overlaps of the current contacts.
#include "coupling/health_check.hpp"

#include <cmath>
#include <cstdio>

#include "mechanics/contact_graph.hpp"

namespace tpd::coupling {
namespace {

using mechanics::Vec3;

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string vec_text(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", v.x, v.y, v.z);
  return buf;
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// temperature: the grains' [K], or nullptr for the mechanics alone.
std::optional<std::string> find_problem(const mechanics::MechanicsSystem& s, const Eigen::VectorXd* temperature,
                                        double max_overlap) {
  const mechanics::Particles& p = s.particles;
  const std::size_t n = p.size();
  // Grains are named by id, the row frames.h5 gives them (mechanics/grain_ids.hpp), not by their slot.
  auto grain_named = [&](std::size_t i) { return "grain " + std::to_string(i < p.id.size() ? p.id[i] : i); };
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(p.position[i])) return grain_named(i) + ": position " + vec_text(p.position[i]) + " m is not finite";
    if (!finite(p.velocity[i])) return grain_named(i) + ": velocity " + vec_text(p.velocity[i]) + " m/s is not finite";
    if (!finite(p.angular_velocity[i]))
      return grain_named(i) + ": angular velocity " + vec_text(p.angular_velocity[i]) + " rad/s is not finite";
    if (!std::isfinite(p.radius[i]) || p.radius[i] <= 0.0)
      return grain_named(i) + ": radius " + number(p.radius[i]) + " m is not a positive number";
  }
  if (temperature)
    for (Eigen::Index i = 0; i < temperature->size(); ++i)
      if (const double T = (*temperature)[i]; !std::isfinite(T) || T <= 0.0)
        return grain_named(static_cast<std::size_t>(i)) + ": temperature " + number(T) + " K is not a positive number";
  for (const auto& w : s.walls.planes)
    if (!finite(w.point) || !finite(w.force) || !std::isfinite(w.normal_velocity))
      return "wall " + w.name + ": its point " + vec_text(w.point) + " m, force " + vec_text(w.force) +
             " N or velocity " + number(w.normal_velocity) + " m/s is not finite";
  for (const auto& w : s.walls.cylinders)
    if (!finite(w.force)) return "wall " + w.name + ": its force " + vec_text(w.force) + " N is not finite";

  // Every grain inside every wall, allowing the overlap the check allows.
  const double keep = 1.0 - max_overlap;
  for (const auto& w : s.walls.planes)
    for (std::size_t i = 0; i < n; ++i)
      if (const double h = dot(p.position[i] - w.point, w.normal); h < keep * p.radius[i])
        return grain_named(i) + " at " + vec_text(p.position[i]) + " m is " +
               (h < 0.0 ? "behind wall " + w.name : "pressed into wall " + w.name) + " (centre " + number(h) +
               " m from it, radius " + number(p.radius[i]) + " m)";
  for (const auto& w : s.walls.cylinders)
    for (std::size_t i = 0; i < n; ++i) {
      const double rho = std::hypot(p.position[i].x - w.axis_x, p.position[i].y - w.axis_y);
      if (rho + keep * p.radius[i] > w.radius)
        return grain_named(i) + " at " + vec_text(p.position[i]) + " m is " +
               (rho > w.radius ? "outside wall " : "pressed into wall ") + w.name + " (centre " + number(rho) +
               " m from its axis, radius " + number(w.radius) + " m)";
    }

  // The overlaps of the current contacts (particle pairs and walls), against the smaller radius.
  const mechanics::ContactGraph& g = mechanics::current_contacts(s);
  for (std::size_t k = 0; k < g.size(); ++k) {
    const std::uint32_t i = g.i[k];
    const std::int32_t j = g.j[k];
    const double r = j >= 0 ? std::min(p.radius[i], p.radius[static_cast<std::size_t>(j)]) : p.radius[i];
    if (g.overlap[k] > max_overlap * r) {
      const std::size_t w = mechanics::wall_of_partner(j);
      const std::string partner = j >= 0 ? grain_named(static_cast<std::size_t>(j)) : "wall " + s.walls.name(w);
      return grain_named(i) + " overlaps " + partner + " by " + number(g.overlap[k]) + " m, " +
             number(100.0 * g.overlap[k] / r) + " % of the smaller radius (the limit is contact.max_overlap = " +
             number(max_overlap) + ")";
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> find_health_problem(const Scene& scene, double max_overlap) {
  return find_problem(scene.mechanics, scene.thermal ? &scene.thermal->temperature : nullptr, max_overlap);
}

std::optional<std::string> find_mechanics_problem(const mechanics::MechanicsSystem& s, double max_overlap) {
  return find_problem(s, nullptr, max_overlap);
}

}  // namespace tpd::coupling
