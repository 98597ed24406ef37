// HDF5 hyperslab reads of one frame.
#include "io/frames_reader.hpp"

#include <H5Cpp.h>

#include "io/case_error.hpp"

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

std::vector<mechanics::Vec3> as_vectors(const std::vector<double>& flat) {
  std::vector<mechanics::Vec3> v(flat.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return v;
}

// /time: one entry per frame [s].
std::vector<double> times_of(H5::H5File& file) {
  H5::DataSet time = file.openDataSet("time");
  hsize_t frames = 0;
  time.getSpace().getSimpleExtentDims(&frames);
  std::vector<double> t(frames);
  if (frames) time.read(t.data(), H5::PredType::NATIVE_DOUBLE);
  return t;
}

}  // namespace

Frame read_frame(const std::string& path, long frame) {
  Frame f;
  try {
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
    const std::vector<double> times = times_of(file);
    const hsize_t frames = times.size();
    f.frame_count = static_cast<long>(frames);
    const long index = frame < 0 ? static_cast<long>(frames) + frame : frame;
    if (index < 0 || index >= static_cast<long>(frames))
      throw CaseError(path + ": frame " + std::to_string(frame) + " does not exist; the file has " +
                      std::to_string(frames) + " frames");
    std::vector<double> row;
    f.time = times[static_cast<std::size_t>(index)];
    read_row(file.openDataSet("position"), static_cast<hsize_t>(index), row);
    f.position = as_vectors(row);
    read_row(file.openDataSet("radius"), static_cast<hsize_t>(index), f.radius);
    if (file.nameExists("wall_point")) {
      read_row(file.openDataSet("wall_point"), static_cast<hsize_t>(index), row);
      f.wall_point = as_vectors(row);
    }
    if (file.nameExists("temperature")) read_row(file.openDataSet("temperature"), static_cast<hsize_t>(index), f.temperature);
    if (file.nameExists("wall_normal")) {
      H5::DataSet wn = file.openDataSet("wall_normal");
      hsize_t dims[2] = {0, 0};
      wn.getSpace().getSimpleExtentDims(dims);
      std::vector<double> flat(dims[0] * dims[1]);
      if (!flat.empty()) wn.read(flat.data(), H5::PredType::NATIVE_DOUBLE);
      f.wall_normal = as_vectors(flat);
    }
    file.openGroup("/").openAttribute("dimension").read(H5::PredType::NATIVE_INT, &f.dimension);
    // Contacts of this frame: rows offset[index] .. offset[index + 1] of /contacts/pair and normal_force.
    H5::DataSet offset = file.openDataSet("contacts/offset");
    std::vector<std::uint64_t> off(frames + 1);
    offset.read(off.data(), H5::PredType::NATIVE_UINT64);
    const hsize_t first = off[static_cast<std::size_t>(index)], count = off[static_cast<std::size_t>(index) + 1] - first;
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
  return f;
}

std::vector<double> read_frame_times(const std::string& path) {
  try {
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
    return times_of(file);
  } catch (const H5::Exception& e) {
    throw CaseError(path + ": cannot read frames (" + e.getDetailMsg() + ")");
  }
}

}  // namespace tpd::io
