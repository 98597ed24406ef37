// Walls: infinite planes (fixed, moving at a set normal speed, or load-driven) and the inside of a
// vertical cylinder (fixed). A particle touches a plane when h = (x - p).n < r (overlap r - h) and the
// cylinder when rho + r > R; the contact law is the particle-particle one with R* = r, m* = m.
// A load-driven plane of mass M moves along its normal n: M ds/dt^2 = L + F_particles . n.
#pragma once
#include <type_traits>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "mechanics/vec3.hpp"

namespace tpd::mechanics {

enum class WallMotion { fixed, velocity, load };

struct PlaneWall {
  std::string name;
  Vec3 point;                    // [m] a point of the plane; moves with the wall
  Vec3 normal;                   // [-] unit normal pointing into the granular domain
  WallMotion motion = WallMotion::fixed;
  double speed = 0.0;            // [m/s] set speed along the normal (motion = velocity)
  double load = 0.0;             // [N] force pushing the wall along its normal (motion = load)
  double mass = 1.0;             // [kg] wall mass (motion = load)
  double normal_velocity = 0.0;  // [m/s] current velocity along the normal
  std::uint16_t law_index = 0;   // row of the ContactTable for this wall's material (or rigid)
  Vec3 force;                    // [N] force of the particles on the wall, last evaluation
};

struct CylinderWall {
  std::string name;
  double axis_x = 0.0, axis_y = 0.0;  // [m] the vertical axis passes through (axis_x, axis_y)
  double radius = 0.0;                // [m] inner radius
  std::uint16_t law_index = 0;
  Vec3 force;  // [N]
};

// The walls of a run, in its one wall numbering: w = 0..P-1 are the planes, P..P+C-1 the cylinders (what
// contacts, wall links, temperature programs and outputs index by).
struct Walls {
  std::vector<PlaneWall> planes;
  std::vector<CylinderWall> cylinders;
  std::size_t count() const { return planes.size() + cylinders.size(); }
  bool is_plane(std::size_t w) const { return w < planes.size(); }
  const CylinderWall& cylinder(std::size_t w) const { return cylinders[w - planes.size()]; }  // w >= planes
  const std::string& name(std::size_t w) const { return is_plane(w) ? planes[w].name : cylinder(w).name; }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (std::size_t w = 0; w < count(); ++w) out.push_back(name(w));
    return out;
  }
  std::uint16_t law_index(std::size_t w) const { return is_plane(w) ? planes[w].law_index : cylinder(w).law_index; }
  // [m] overlap of a sphere at x of radius r with wall w: r - (x - p).n (plane), rho + r - R (cylinder);
  // it touches when > 0.
  double overlap(std::size_t w, const Vec3& x, double r) const {
    if (is_plane(w)) return r - dot(x - planes[w].point, planes[w].normal);
    const CylinderWall& c = cylinder(w);
    return std::hypot(x.x - c.axis_x, x.y - c.axis_y) + r - c.radius;
  }
  // A sphere at x of radius r against wall w: the overlap [m] (> 0: touching) and the unit normal from the
  // sphere towards the wall (a plane's -n; a cylinder's radial direction, with rho = |x - axis| computed
  // as a norm: the form the contact stiffness and the relaxation's step limit use). On a cylinder's axis
  // the normal is undefined: overlap 0, normal 0.
  struct Touch {
    double overlap;  // [m]
    Vec3 normal;     // [-]
  };
  Touch touch(std::size_t w, const Vec3& x, double r) const {
    if (is_plane(w)) return {r - dot(x - planes[w].point, planes[w].normal), -planes[w].normal};
    const CylinderWall& c = cylinder(w);
    const Vec3 rho{x.x - c.axis_x, x.y - c.axis_y, 0.0};
    const double len = norm(rho);
    if (len == 0.0) return {0.0, Vec3{}};
    return {len + r - c.radius, (1.0 / len) * rho};
  }
  Vec3& force(std::size_t w) { return is_plane(w) ? planes[w].force : cylinders[w - planes.size()].force; }  // [N]
  const Vec3& force(std::size_t w) const { return is_plane(w) ? planes[w].force : cylinder(w).force; }
};

// The checkpointed fields (io/checkpoint_archive.hpp): what moves, per plane, and every wall's force.
// The geometry of a cylinder and the planes' normals come from the case.
template <class Archive, class Self>
  requires std::is_same_v<std::remove_const_t<Self>, Walls>
void checkpoint_fields(Archive& a, Self& walls) {
  auto& planes = walls.planes;
  const std::size_t P = planes.size();
  a.real_items("walls/point", P, [&](std::size_t w) { return std::tie(planes[w].point); });
  a.real_items("walls/force", walls.count(), [&](std::size_t w) { return std::tie(walls.force(w)); });
  a.real_items("walls/values", P, [&](std::size_t w) {
    auto& p = planes[w];
    return std::tie(p.normal_velocity, p.speed, p.load, p.mass);
  });
  a.integer_items("walls/motion", P, [&](std::size_t w) { return std::tie(planes[w].motion); });
}

}  // namespace tpd::mechanics
