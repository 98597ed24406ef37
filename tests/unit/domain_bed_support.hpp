// The beds of the decomposed-mechanics tests (test_domain_mechanics, test_domain_relaxation): a test case's
// lattice fallen under a strong gravity (its top wall, for the 2D bed, then pressed on by a load), and the
// differences the tests measure between a state on the ranks and the serial one.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "coupling/scene.hpp"
#include "io/case_file.hpp"
#include "mechanics/mechanics_system.hpp"
#include "mechanics/verlet_stepper.hpp"

namespace tpd::test {

using mechanics::MechanicsSystem;
using mechanics::Vec3;

struct Bed {
  std::string name, case_file;
  std::vector<std::string> sets;  // --set overrides: a strong gravity
  bool load_top = false;  // the 2D bed's top wall: pressed onto the bed by a load
  std::uint64_t fall_steps = 3000;  // [steps] of the collapse before the comparison starts
  std::uint64_t steps = 1500;       // [steps] compared
  // [-] forces and torques, relative to the largest; positions [m]: what round-off (the sums' order) may grow to
  double force_tolerance = 1e-10, position_tolerance = 1e-12;
};

inline MechanicsSystem fallen_bed(const Bed& bed) {
  const io::Case c = io::load_case(std::string(TPD_SOURCE_DIR) + "/tests/cases/" + bed.case_file, bed.sets);
  MechanicsSystem s = coupling::build_scene(c).mechanics;
  mechanics::advance(s, bed.fall_steps, mechanics::StepOptions{0.3});
  if (bed.load_top) {
    mechanics::PlaneWall& top = s.walls.planes.back();
    double highest = -1e300;
    for (std::size_t i = 0; i < s.particles.mobile; ++i)
      highest = std::max(highest, s.particles.position[i].y + s.particles.radius[i]);
    top.point.y = highest + 1e-5;
    top.motion = mechanics::WallMotion::load;
    top.load = 100.0;
    top.mass = 0.012;
    s.forces_valid = false;
  }
  return s;
}

inline double largest(const std::vector<Vec3>& v) {
  double m = 0.0;
  for (const Vec3& a : v) m = std::max({m, std::abs(a.x), std::abs(a.y), std::abs(a.z)});
  return m;
}

inline double largest_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max({m, std::abs(a[i].x - b[i].x), std::abs(a[i].y - b[i].y), std::abs(a[i].z - b[i].z)});
  return m;
}

inline double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

inline bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z) return false;
  return a.size() == b.size();
}

}  // namespace tpd::test
