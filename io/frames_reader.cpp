// HDF5 hyperslab reads of one frame.
#include "io/frames_reader.hpp"

#include <H5Cpp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "io/case_error.hpp"
#include "numerics/fnv_digest.hpp"

namespace tpd::io {
namespace {

// Reads row `frame` of a dataset shaped (F, ...) into out (resized to the row's size).
void read_row(H5::DataSet set, hsize_t frame, std::vector<double>& out) {
  H5::DataSpace space = set.getSpace();
  const int rank = space.getSimpleExtentNdims();
  std::vector<hsize_t> dims(rank), start(rank, 0), count(rank);
  space.getSimpleExtentDims(dims.data());
  count = dims;
  count[0] = 1;
  start[0] = frame;
  hsize_t size = 1;
  for (int k = 1; k < rank; ++k) size *= dims[k];
  out.resize(size);
  space.selectHyperslab(H5S_SELECT_SET, count.data(), start.data());
  H5::DataSpace memory(rank, count.data());
  set.read(out.data(), H5::PredType::NATIVE_DOUBLE, memory, space);
}

// Rows of a dataset along axis 0.
hsize_t rows_of(const H5::DataSet& set) {
  H5::DataSpace space = set.getSpace();
  const int rank = space.getSimpleExtentNdims();
  if (rank < 1) return 0;
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  space.getSimpleExtentDims(dims.data());
  return dims[0];
}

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
std::vector<double> times_of(H5::H5File& file, const std::string& path) {
  H5::DataSet time = file.openDataSet("time");
  if (time.getSpace().getSimpleExtentNdims() != 1) throw CaseError(path + ": /time is not a list of times");
  hsize_t frames = 0;
  time.getSpace().getSimpleExtentDims(&frames);
  std::vector<double> t(frames);
  if (frames) time.read(t.data(), H5::PredType::NATIVE_DOUBLE);
  return t;
}

// A static table of 3 values per row (/wall_normal, /cylinder); empty when the file has none.
std::vector<mechanics::Vec3> table_of_three(H5::H5File& file, const std::string& path, const char* name, const char* row) {
  if (!file.nameExists(name)) return {};
  H5::DataSet set = file.openDataSet(name);
  hsize_t dims[2] = {0, 0};
  if (set.getSpace().getSimpleExtentNdims() != 2) throw CaseError(path + ": /" + name + " is not a table");
  set.getSpace().getSimpleExtentDims(dims);
  if (dims[1] != 3) throw CaseError(path + ": /" + name + " does not hold " + row);
  std::vector<double> flat(dims[0] * dims[1]);
  if (!flat.empty()) set.read(flat.data(), H5::PredType::NATIVE_DOUBLE);
  return as_vectors(flat);
}

// The walls' static data: the planes' normals, the cylinders and the rough walls' glued grains.
void read_wall_tables(H5::H5File& file, const std::string& path, Frame& f) {
  f.wall_normal = table_of_three(file, path, "wall_normal", "3 components per wall");
  f.cylinder = table_of_three(file, path, "cylinder", "(axis x, axis y, radius) per cylinder");
  if (!file.nameExists("glued_wall")) return;
  H5::DataSet gd = file.openDataSet("glued_wall");  // the wall of each of the last grains
  if (gd.getSpace().getSimpleExtentNdims() != 1) throw CaseError(path + ": /glued_wall is not a list of walls");
  f.glued_wall.resize(rows_of(gd));
  if (f.glued_wall.size() > f.position.size())
    throw CaseError(path + ": /glued_wall lists " + std::to_string(f.glued_wall.size()) + " glued grains of " +
                    std::to_string(f.position.size()));
  if (!f.glued_wall.empty()) gd.read(f.glued_wall.data(), H5::PredType::NATIVE_UINT32);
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
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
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
      if (rows_of(file.openDataSet(name)) != frames)
        throw CaseError(path + ": /" + name + " holds " + std::to_string(rows_of(file.openDataSet(name))) + " frames, /time " +
                        std::to_string(frames));
    read_row(file.openDataSet("position"), static_cast<hsize_t>(index), row);
    values_per_position = row.size();
    f.position = as_vectors(row);
    read_row(file.openDataSet("radius"), static_cast<hsize_t>(index), f.radius);
    for (const char* name : {"wall_point", "temperature"})
      if (file.nameExists(name) && rows_of(file.openDataSet(name)) != frames)
        throw CaseError(path + ": /" + name + " holds " + std::to_string(rows_of(file.openDataSet(name))) + " frames, /time " +
                        std::to_string(frames));
    if (file.nameExists("wall_point")) {
      read_row(file.openDataSet("wall_point"), static_cast<hsize_t>(index), row);
      f.wall_point = as_vectors(row);
    }
    if (file.nameExists("temperature")) read_row(file.openDataSet("temperature"), static_cast<hsize_t>(index), f.temperature);
    read_wall_tables(file, path, f);
    file.openGroup("/").openAttribute("dimension").read(H5::PredType::NATIVE_INT, &f.dimension);
    if (file.openGroup("/").attrExists("gravity"))
      file.openGroup("/").openAttribute("gravity").read(H5::PredType::NATIVE_DOUBLE, &f.gravity.x);
    if (file.nameExists("mass") && rows_of(file.openDataSet("mass")) == f.position.size()) {
      f.mass.resize(f.position.size());
      if (!f.mass.empty()) file.openDataSet("mass").read(f.mass.data(), H5::PredType::NATIVE_DOUBLE);
    }
    // Contacts of this frame: rows offset[index] .. offset[index + 1] of /contacts/pair and normal_force.
    H5::DataSet offset = file.openDataSet("contacts/offset");
    if (rows_of(offset) != frames + 1 || offset.getSpace().getSimpleExtentNdims() != 1)
      throw CaseError(path + ": /contacts/offset holds " + std::to_string(rows_of(offset)) + " entries; " +
                      std::to_string(frames) + " frames need " + std::to_string(frames + 1));
    std::vector<std::uint64_t> off(frames + 1);
    offset.read(off.data(), H5::PredType::NATIVE_UINT64);
    const hsize_t first = off[static_cast<std::size_t>(index)], last = off[static_cast<std::size_t>(index) + 1];
    const hsize_t pair_rows = rows_of(file.openDataSet("contacts/pair")),
                  force_rows = rows_of(file.openDataSet("contacts/normal_force"));
    if (last < first || last > pair_rows || last > force_rows)
      throw CaseError(path + ": frame " + std::to_string(index) + ": /contacts/offset points at rows " + std::to_string(first) +
                      " to " + std::to_string(last) + ", outside /contacts/pair (" + std::to_string(pair_rows) +
                      " rows) or /contacts/normal_force (" + std::to_string(force_rows) + ")");
    const hsize_t count = last - first;
    f.contact_pair.resize(count);
    f.contact_force.resize(count);
    if (count > 0) {
      H5::DataSet pair = file.openDataSet("contacts/pair");
      H5::DataSpace space = pair.getSpace();
      hsize_t start[2] = {first, 0}, size[2] = {count, 2};
      space.selectHyperslab(H5S_SELECT_SET, size, start);
      std::vector<std::int64_t> flat(2 * count);
      pair.read(flat.data(), H5::PredType::NATIVE_INT64, H5::DataSpace(2, size), space);
      for (hsize_t k = 0; k < count; ++k) f.contact_pair[k] = {flat[2 * k], flat[2 * k + 1]};
      H5::DataSet force = file.openDataSet("contacts/normal_force");
      H5::DataSpace fspace = force.getSpace();
      fspace.selectHyperslab(H5S_SELECT_SET, &count, &first);
      force.read(f.contact_force.data(), H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, &count), fspace);
    }
  } catch (const H5::Exception& e) {
    throw CaseError(path + ": cannot read frames (" + e.getDetailMsg() + ")");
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
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
    return times_of(file, path);
  } catch (const H5::Exception& e) {
    throw CaseError(path + ": cannot read frames (" + e.getDetailMsg() + ")");
  }
}

}  // namespace tpd::io
