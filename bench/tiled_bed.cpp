// Mirror tiling of a settled block (bench/tiled_bed.hpp): block (a, b) holds the grains at
// x' = a L_x + x (a even) or (a + 1) L_x - x (a odd), and the same along y; velocities are mirrored as
// vectors, angular velocities as pseudo-vectors (a mirror x -> -x turns w into (w_x, -w_y, -w_z)).
#include "bench/tiled_bed.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "coupling/scene.hpp"
#include "io/case_file.hpp"
#include "io/frames_reader.hpp"
#include "mechanics/contact_forces.hpp"

namespace tpd::bench {

using namespace mechanics;

std::pair<std::size_t, std::size_t> block_grid(std::size_t blocks) {
  std::size_t by = static_cast<std::size_t>(std::sqrt(static_cast<double>(std::max<std::size_t>(blocks, 1))));
  while (by > 1 && blocks % by != 0) --by;
  return {std::max<std::size_t>(blocks, 1) / std::max<std::size_t>(by, 1), std::max<std::size_t>(by, 1)};
}

MechanicsSystem tiled_bed(const std::string& frames, std::size_t blocks) {
  const io::Frame f = io::read_frame(frames, -1);
  double lx = 0.0, ly = 0.0;  // [m] the block's far side walls
  for (const Vec3& w : f.wall_point) lx = std::max(lx, w.x), ly = std::max(ly, w.y);
  const auto [bx, by] = block_grid(blocks);
  std::ostringstream t;
  t.precision(17);
  t << "name = \"bench_tiled_bed\"\ndimension = 3\neffects = [\"contact\", \"friction\", \"gravity\"]\n"
    << "[gravity]\nacceleration = [0.0, 0.0, -9.81]\n"
    << "[contact]\nrestitution = 0.5\ntime_step = 1.0e-7\nskin = 2.0e-4\n"
    << "[particles]\nmaterial = \"glass\"\nfrom_frames = \"" << frames << "\"\nframe = -1\n";
  // The walls start where the frame has them (around one block); the far side walls move out below.
  const char* walls[][2] = {{"bottom", "[0.0, 0.0, 1.0]"}, {"x0", "[1.0, 0.0, 0.0]"}, {"x1", "[-1.0, 0.0, 0.0]"},
                            {"y0", "[0.0, 1.0, 0.0]"},     {"y1", "[0.0, -1.0, 0.0]"}};
  for (const auto& w : walls)
    t << "[[walls]]\nname = \"" << w[0] << "\"\npoint = [0.0, 0.0, 0.0]\nnormal = " << w[1] << "\n";  // rigid
  t << "[[stages]]\nname = \"run\"\ntype = \"run\"\nduration = 1.0e-5\n";
  MechanicsSystem s = coupling::build_scene(io::parse_case(t.str(), "<tpd bench: tiled bed of " + frames + ">", {})).mechanics;
  const Particles block = s.particles;
  if (block.glued() != 0) throw std::runtime_error(frames + ": the bench's block must have no glued grains");
  Particles& p = s.particles;
  p = Particles{};
  for (std::size_t b = 0; b < by; ++b) {
    for (std::size_t a = 0; a < bx; ++a) {
      const bool mx = a % 2 == 1, my = b % 2 == 1;
      for (std::size_t i = 0; i < block.size(); ++i) {
        Vec3 x = block.position[i], v = block.velocity[i], w = block.angular_velocity[i];
        if (mx) x.x = lx - x.x, v.x = -v.x, w.y = -w.y, w.z = -w.z;
        if (my) x.y = ly - x.y, v.y = -v.y, w.x = -w.x, w.z = -w.z;
        x.x += static_cast<double>(a) * lx, x.y += static_cast<double>(b) * ly;
        p.position.push_back(x);
        p.velocity.push_back(v);
        p.angular_velocity.push_back(w);
        p.force.push_back({});
        p.torque.push_back({});
        p.radius.push_back(block.radius[i]);
        p.reference_radius.push_back(block.reference_radius[i]);
        p.mass.push_back(block.mass[i]);
        p.inv_mass.push_back(block.inv_mass[i]);
        p.inv_inertia.push_back(block.inv_inertia[i]);
        p.material.push_back(block.material[i]);
        p.id.push_back(static_cast<std::uint32_t>(p.id.size()));
      }
    }
  }
  p.mobile = p.size();
  // The far side walls around all blocks (the frame set them around one).
  for (PlaneWall& w : s.walls.planes) {
    if (w.normal.x < -0.5) w.point = Vec3{static_cast<double>(bx) * lx, 0.0, 0.0};
    if (w.normal.y < -0.5) w.point = Vec3{0.0, static_cast<double>(by) * ly, 0.0};
  }
  s.forces_valid = false;
  compute_forces(s);
  return s;
}

}  // namespace tpd::bench
