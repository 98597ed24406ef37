// HDF5 hyperslab reads of one frame (io/h5.hpp).
#include "io/frames_reader.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "io/case_error.hpp"
#include "io/h5.hpp"
#include "numerics/fnv_digest.hpp"

namespace tpd::io {
namespace {

// Reads row `frame` of a dataset shaped (F, ...) into out (resized to the row's size).
void read_row(const h5::Handle& set, hsize_t frame, std::vector<double>& out) {
  const std::vector<hsize_t> dims = h5::dims_of(set);
  hsize_t size = 1;
  for (std::size_t k = 1; k < dims.size(); ++k) size *= dims[k];
  out.resize(size);
  h5::read_rows(set, H5T_NATIVE_DOUBLE, out.data(), frame, 1);
}

using h5::rows_of;

// What is wrong with a frame's contents, or "": shapes that agree, finite positions, positive radii and
// temperatures, contact rows inside their datasets and naming existing grains.
std::string problem_of(const Frame& f, std::size_t values_per_position) {
  const std::size_t n = f.position.size();
  if (values_per_position % 3 != 0) return "/position does not hold 3 coordinates per grain";
  if (f.radius.size() != n)
    return "/radius holds " + std::to_string(f.radius.size()) + " values for " + std::to_string(n) + " grains";
  if (!f.temperature.empty() && f.temperature.size() != n)
    return "/temperature holds " + std::to_string(f.temperature.size()) + " values for " + std::to_string(n) + " grains";
  for (std::size_t i = 0; i < n; ++i) {
    const mechanics::Vec3& x = f.position[i];
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
      return "grain " + std::to_string(i) + ": its position is not finite";
    if (!std::isfinite(f.radius[i]) || f.radius[i] <= 0.0)
      return "grain " + std::to_string(i) + ": its radius " + std::to_string(f.radius[i]) + " m is not a positive number";
    if (!f.temperature.empty() && (!std::isfinite(f.temperature[i]) || f.temperature[i] <= 0.0))
      return "grain " + std::to_string(i) + ": its temperature " + std::to_string(f.temperature[i]) +
             " K is not a positive number";
  }
  for (const mechanics::Vec3& x : f.wall_point)
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) return "/wall_point: a wall's point is not finite";
  for (const mechanics::Vec3& x : f.wall_normal)
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) return "/wall_normal: a wall's normal is not finite";
  for (const auto& [i, j] : f.contact_pair)
    if (i < 0 || static_cast<std::size_t>(i) >= n || (j >= 0 && static_cast<std::size_t>(j) >= n))
      return "/contacts/pair names grain " + std::to_string(i) + " or " + std::to_string(j) + " of " + std::to_string(n);
  if (!std::isfinite(f.time)) return "/time is not finite";
  return "";
}

std::vector<mechanics::Vec3> as_vectors(const std::vector<double>& flat) {
  std::vector<mechanics::Vec3> v(flat.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return v;
}

// /time: one entry per frame [s].
std::vector<double> times_of(const h5::Handle& file, const std::string& path) {
  const h5::Handle time = h5::open_dataset(file.id(), "time");
  const std::vector<hsize_t> dims = h5::dims_of(time);
  if (dims.size() != 1) throw CaseError(path + ": /time is not a list of times");
  std::vector<double> t(dims[0]);
  if (!t.empty()) h5::read_all(time, H5T_NATIVE_DOUBLE, t.data());
  return t;
}

// A static table of 3 values per row (/wall_normal, /cylinder); empty when the file has none.
std::vector<mechanics::Vec3> table_of_three(const h5::Handle& file, const std::string& path, const char* name,
                                            const char* row) {
  if (!h5::exists(file.id(), name)) return {};
  const h5::Handle set = h5::open_dataset(file.id(), name);
  const std::vector<hsize_t> dims = h5::dims_of(set);
  if (dims.size() != 2) throw CaseError(path + ": /" + name + " is not a table");
  if (dims[1] != 3) throw CaseError(path + ": /" + name + " does not hold " + row);
  std::vector<double> flat(dims[0] * dims[1]);
  if (!flat.empty()) h5::read_all(set, H5T_NATIVE_DOUBLE, flat.data());
  return as_vectors(flat);
}

// The walls' static data: the planes' normals, the cylinders and the rough walls' glued grains.
void read_wall_tables(const h5::Handle& file, const std::string& path, Frame& f) {
  f.wall_normal = table_of_three(file, path, "wall_normal", "3 components per wall");
  f.cylinder = table_of_three(file, path, "cylinder", "(axis x, axis y, radius) per cylinder");
  if (!h5::exists(file.id(), "glued_wall")) return;
  const h5::Handle gd = h5::open_dataset(file.id(), "glued_wall");  // the wall of each of the last grains
  if (h5::dims_of(gd).size() != 1) throw CaseError(path + ": /glued_wall is not a list of walls");
  f.glued_wall.resize(rows_of(gd));
  if (f.glued_wall.size() > f.position.size())
    throw CaseError(path + ": /glued_wall lists " + std::to_string(f.glued_wall.size()) + " glued grains of " +
                    std::to_string(f.position.size()));
  if (!f.glued_wall.empty()) h5::read_all(gd, H5T_NATIVE_UINT32, f.glued_wall.data());
  const std::size_t walls = f.wall_normal.size() + f.cylinder.size();
  for (std::uint32_t w : f.glued_wall)
    if (w >= walls) throw CaseError(path + ": /glued_wall names wall " + std::to_string(w) + "; the file has " + std::to_string(walls));
}

// HDF5 on a FIFO or a device would block or read garbage: only regular files are opened.
void require_regular_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw CaseError(path + ": no such file (a frames.h5 is written by tpd run: run the case that makes it first)");
  if (!std::filesystem::is_regular_file(path, ec)) throw CaseError(path + ": not a regular file; give the frames.h5 of a tpd run");
}

}  // namespace

Frame read_frame(const std::string& path, long frame) {
  Frame f;
  std::size_t values_per_position = 0;  // of the frame's row of /position
  require_regular_file(path);
  try {
    const h5::Handle file = h5::open_file(path, false);
    const hid_t root = file.id();
    auto open = [&](const char* name) { return h5::open_dataset(root, name); };
    const std::vector<double> times = times_of(file, path);
    const hsize_t frames = times.size();
    f.frame_count = static_cast<long>(frames);
    const long index = frame < 0 ? static_cast<long>(frames) + frame : frame;
    if (index < 0 || index >= static_cast<long>(frames))
      throw CaseError(path + ": frame " + std::to_string(frame) + " does not exist; the file has " +
                      std::to_string(frames) + " frames");
    std::vector<double> row;
    f.time = times[static_cast<std::size_t>(index)];
    for (const char* name : {"position", "radius"})
      if (rows_of(open(name)) != frames)
        throw CaseError(path + ": /" + name + " holds " + std::to_string(rows_of(open(name))) + " frames, /time " +
                        std::to_string(frames));
    read_row(open("position"), static_cast<hsize_t>(index), row);
    values_per_position = row.size();
    f.position = as_vectors(row);
    read_row(open("radius"), static_cast<hsize_t>(index), f.radius);
    for (const char* name : {"wall_point", "temperature"})
      if (h5::exists(root, name) && rows_of(open(name)) != frames)
        throw CaseError(path + ": /" + name + " holds " + std::to_string(rows_of(open(name))) + " frames, /time " +
                        std::to_string(frames));
    if (h5::exists(root, "wall_point")) {
      read_row(open("wall_point"), static_cast<hsize_t>(index), row);
      f.wall_point = as_vectors(row);
    }
    if (h5::exists(root, "temperature")) read_row(open("temperature"), static_cast<hsize_t>(index), f.temperature);
    read_wall_tables(file, path, f);
    h5::read_attribute(root, "dimension", H5T_NATIVE_INT, &f.dimension);
    if (h5::has_attribute(root, "gravity")) h5::read_attribute(root, "gravity", H5T_NATIVE_DOUBLE, &f.gravity.x);
    if (h5::exists(root, "mass") && rows_of(open("mass")) == f.position.size()) {
      f.mass.resize(f.position.size());
      if (!f.mass.empty()) h5::read_all(open("mass"), H5T_NATIVE_DOUBLE, f.mass.data());
    }
    // Contacts of this frame: rows offset[index] .. offset[index + 1] of /contacts/pair and normal_force.
    const h5::Handle offset = open("contacts/offset");
    if (rows_of(offset) != frames + 1 || h5::dims_of(offset).size() != 1)
      throw CaseError(path + ": /contacts/offset holds " + std::to_string(rows_of(offset)) + " entries; " +
                      std::to_string(frames) + " frames need " + std::to_string(frames + 1));
    std::vector<std::uint64_t> off(frames + 1);
    h5::read_all(offset, H5T_NATIVE_UINT64, off.data());
    const hsize_t first = off[static_cast<std::size_t>(index)], last = off[static_cast<std::size_t>(index) + 1];
    const h5::Handle pair = open("contacts/pair"), force = open("contacts/normal_force");
    const hsize_t pair_rows = rows_of(pair), force_rows = rows_of(force);
    if (last < first || last > pair_rows || last > force_rows)
      throw CaseError(path + ": frame " + std::to_string(index) + ": /contacts/offset points at rows " + std::to_string(first) +
                      " to " + std::to_string(last) + ", outside /contacts/pair (" + std::to_string(pair_rows) +
                      " rows) or /contacts/normal_force (" + std::to_string(force_rows) + ")");
    const hsize_t count = last - first;
    f.contact_pair.resize(count);
    f.contact_force.resize(count);
    if (count > 0) {
      if (h5::dims_of(pair).size() != 2 || h5::dims_of(pair)[1] != 2)
        throw CaseError(path + ": /contacts/pair does not hold 2 grains per contact");
      std::vector<std::int64_t> flat(2 * count);
      h5::read_rows(pair, H5T_NATIVE_INT64, flat.data(), first, count);
      for (hsize_t k = 0; k < count; ++k) f.contact_pair[k] = {flat[2 * k], flat[2 * k + 1]};
      h5::read_rows(force, H5T_NATIVE_DOUBLE, f.contact_force.data(), first, count);
    }
  } catch (const h5::Error& e) {
    throw CaseError(path + ": cannot read frames (" + e.detail() + ")");
  }
  if (const std::string problem = problem_of(f, values_per_position); !problem.empty())
    throw CaseError(path + ": frame " + std::to_string(frame) + ": " + problem);
  return f;
}

std::string frame_digest(const Frame& f) {
  numerics::Fnv1a h;
  h.mix(&f.time, sizeof f.time);
  h.mix(f.position.data(), f.position.size() * sizeof(mechanics::Vec3));
  h.mix(f.radius.data(), f.radius.size() * sizeof(double));
  h.mix(f.wall_point.data(), f.wall_point.size() * sizeof(mechanics::Vec3));
  h.mix(f.temperature.data(), f.temperature.size() * sizeof(double));
  if (!f.glued_wall.empty()) h.mix(f.glued_wall.data(), f.glued_wall.size() * sizeof(std::uint32_t));
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h.value()));
  return buf;
}

std::vector<double> read_frame_times(const std::string& path) {
  require_regular_file(path);
  try {
    return times_of(h5::open_file(path, false), path);
  } catch (const h5::Error& e) {
    throw CaseError(path + ": cannot read frames (" + e.detail() + ")");
  }
}

}  // namespace tpd::io
