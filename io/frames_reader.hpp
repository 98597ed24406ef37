// Reads one frame of a frames.h5 written by FramesWriter: positions, radii, the plane walls' points
// and, if the run had conduction, temperatures. Used to start a run from an earlier run's packing.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "mechanics/vec3.hpp"

namespace tpd::io {

struct Frame {
  double time = 0.0;                        // [s]
  std::vector<mechanics::Vec3> position;    // [m]
  std::vector<double> radius;               // [m]
  std::vector<mechanics::Vec3> wall_point;  // [m] per plane wall
  std::vector<double> temperature;          // [K]; empty if the run had no conduction
  std::vector<mechanics::Vec3> wall_normal; // per plane wall (empty in files without it)
  std::vector<mechanics::Vec3> cylinder;    // [m] per cylinder wall: (axis x, axis y, radius); empty in older files
  // The last glued_wall.size() grains are glued to these walls (rough walls; empty without them).
  std::vector<std::uint32_t> glued_wall;
  std::vector<double> mass;                 // [kg] per grain (empty in files without it)
  mechanics::Vec3 gravity;                  // [m/s^2] (zero in older files)
  std::vector<std::pair<std::int64_t, std::int64_t>> contact_pair;  // (i, j), j < 0: wall -(1 + j)
  std::vector<double> contact_force;        // [N] elastic normal force per contact
  int dimension = 3;
  long frame_count = 0;
};

// frame: index from 0, or negative from the end (-1: the last). Throws CaseError naming the file.
Frame read_frame(const std::string& path, long frame);
// A fingerprint of what a run takes from a frame (time, positions, radii, wall points, temperatures):
// 16 hex digits of FNV-1a over their bytes. A resumed run compares it with its checkpoint's.
std::string frame_digest(const Frame& f);
// The time of every frame [s], without reading the frames.
std::vector<double> read_frame_times(const std::string& path);

}  // namespace tpd::io
