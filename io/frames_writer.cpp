// HDF5 (C++ API, serial) frame output; the XDMF index beside it is io/frames_index.cpp's.
#include "io/frames_writer.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/frames_index.hpp"
#include "io/write_error.hpp"
#include "mechanics/contact_report.hpp"
#include "mechanics/grain_ids.hpp"

namespace tpd::io {

struct FramesWriter::Impl {
  H5::H5File file;
  H5::DataSet time, position, velocity, radius, offset, pair, normal_force, wall_point, temperature;
  // The contacts' lines and what they carry (files written before them have none: then `lines` is false
  // and a resumed run goes on without them).
  H5::DataSet tangential_force, line_point, line_index, conductance, heat_flow;
  bool lines = true;
  hsize_t contact_total = 0;
  hsize_t line_index_rows = 0;  // rows of /contacts/line_index: (2k, 2k+1) for k < rows
  // A frame in id order (mechanics/grain_ids.hpp), buffers kept from frame to frame.
  std::vector<mechanics::Vec3> vectors;
  std::vector<double> scalars;
  std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
  std::vector<double> forces;
  std::vector<std::uint32_t> order;       // the frame's canonical contact order (append_frame)
  mechanics::ContactReport report;
  std::vector<mechanics::Vec3> points;    // [m] line ends, two per contact
  std::vector<double> tangential, conductance_out, heat_out;  // [N], [W/K], [W] per contact, canonical order
};

namespace {

H5::DataSet extendible(H5::Group& where, const std::string& name, const H5::PredType& type,
                       std::vector<hsize_t> chunk) {
  std::vector<hsize_t> dims(chunk.size(), 0), max(chunk.size(), H5S_UNLIMITED);
  for (std::size_t k = 1; k < chunk.size(); ++k) dims[k] = max[k] = chunk[k];
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data(), max.data());
  H5::DSetCreatPropList props;
  props.setChunk(static_cast<int>(chunk.size()), chunk.data());
  return where.createDataSet(name, type, space, props);
}

// Appends `rows` rows (each the dataset's trailing dimensions) to a dataset extendible along axis 0.
void append(H5::DataSet& set, const void* data, const H5::PredType& type, hsize_t rows) {
  if (rows == 0) return;
  H5::DataSpace space = set.getSpace();
  const int rank = space.getSimpleExtentNdims();
  std::vector<hsize_t> dims(rank);
  space.getSimpleExtentDims(dims.data());
  std::vector<hsize_t> grown = dims, start(rank, 0), count = dims;
  grown[0] += rows;
  set.extend(grown.data());
  start[0] = dims[0];
  count[0] = rows;
  H5::DataSpace file_space = set.getSpace();
  file_space.selectHyperslab(H5S_SELECT_SET, count.data(), start.data());
  H5::DataSpace memory(rank, count.data());
  set.write(data, type, memory, file_space);
}

}  // namespace

FramesWriter::FramesWriter(const std::string& h5_path, const std::string& xmf_path,
                           const mechanics::MechanicsSystem& s, bool with_temperature)
    : impl_(std::make_unique<Impl>()),
      xmf_path_(xmf_path),
      h5_name_(std::filesystem::path(h5_path).filename().string()),
      n_(s.particles.size()),
      with_temperature_(with_temperature) {
  H5::Exception::dontPrint();
  impl_->file = H5::H5File(h5_path, H5F_ACC_TRUNC);
  H5::Group root = impl_->file.openGroup("/");
  const hsize_t n = std::max<hsize_t>(1, n_);
  impl_->time = extendible(root, "time", H5::PredType::NATIVE_DOUBLE, {64});
  impl_->position = extendible(root, "position", H5::PredType::NATIVE_DOUBLE, {1, n, 3});
  impl_->velocity = extendible(root, "velocity", H5::PredType::NATIVE_DOUBLE, {1, n, 3});
  impl_->radius = extendible(root, "radius", H5::PredType::NATIVE_DOUBLE, {1, n});
  const hsize_t planes = std::max<hsize_t>(1, s.walls.planes.size());
  impl_->wall_point = extendible(root, "wall_point", H5::PredType::NATIVE_DOUBLE, {16, planes, 3});
  if (with_temperature_) impl_->temperature = extendible(root, "temperature", H5::PredType::NATIVE_DOUBLE, {1, n});
  H5::Group contacts = impl_->file.createGroup("contacts");
  impl_->offset = extendible(contacts, "offset", H5::PredType::NATIVE_UINT64, {64});
  impl_->pair = extendible(contacts, "pair", H5::PredType::NATIVE_INT64, {4096, 2});
  impl_->normal_force = extendible(contacts, "normal_force", H5::PredType::NATIVE_DOUBLE, {4096});
  impl_->tangential_force = extendible(contacts, "tangential_force", H5::PredType::NATIVE_DOUBLE, {4096});
  impl_->line_point = extendible(contacts, "line_point", H5::PredType::NATIVE_DOUBLE, {4096, 3});
  impl_->line_index = extendible(contacts, "line_index", H5::PredType::NATIVE_INT64, {4096, 2});
  if (with_temperature_) {
    impl_->conductance = extendible(contacts, "conductance", H5::PredType::NATIVE_DOUBLE, {4096});
    impl_->heat_flow = extendible(contacts, "heat_flow", H5::PredType::NATIVE_DOUBLE, {4096});
  }
  const std::uint64_t zero = 0;
  append(impl_->offset, &zero, H5::PredType::NATIVE_UINT64, 1);
  contact_offsets_.assign(1, 0);
  // Static per-particle data and the wall names, for analysis scripts; grains in id order, as every frame.
  const mechanics::Particles& p = s.particles;
  hsize_t dims[1] = {n_};
  H5::DataSet mass = root.createDataSet("mass", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, dims));
  mechanics::to_id_order(p, p.mass.data(), n_, impl_->scalars);
  if (n_) mass.write(impl_->scalars.data(), H5::PredType::NATIVE_DOUBLE);
  std::vector<std::uint64_t> ids(n_);  // row k is grain k; for ParaView, which shows point data only
  for (std::size_t k = 0; k < n_; ++k) ids[k] = k;
  H5::DataSet id = root.createDataSet("id", H5::PredType::NATIVE_UINT64, H5::DataSpace(1, dims));
  if (n_) id.write(ids.data(), H5::PredType::NATIVE_UINT64);
  std::string names;
  for (const std::string& w : s.walls.names()) names += (names.empty() ? "" : ",") + w;
  H5::StrType str(H5::PredType::C_S1, std::max<std::size_t>(1, names.size()));
  H5::Attribute attr = root.createAttribute("walls", str, H5::DataSpace(H5S_SCALAR));
  attr.write(str, names.empty() ? std::string(" ") : names);
  hsize_t wall_dims[2] = {s.walls.planes.size(), 3};
  if (!s.walls.planes.empty()) {
    std::vector<mechanics::Vec3> normals;
    for (const auto& w : s.walls.planes) normals.push_back(w.normal);
    root.createDataSet("wall_normal", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(2, wall_dims))
        .write(normals.data(), H5::PredType::NATIVE_DOUBLE);
  }
  if (!s.walls.cylinders.empty()) {  // cylinders never move: (axis x, axis y, radius) [m] once
    std::vector<double> cyl;
    for (const auto& w : s.walls.cylinders) cyl.insert(cyl.end(), {w.axis_x, w.axis_y, w.radius});
    hsize_t cyl_dims[2] = {s.walls.cylinders.size(), 3};
    root.createDataSet("cylinder", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(2, cyl_dims))
        .write(cyl.data(), H5::PredType::NATIVE_DOUBLE);
  }
  if (p.glued() > 0) {  // rough walls: the last grains (by id) are glued, to these walls, for ever
    std::vector<std::uint32_t> glued(p.glued());
    for (std::size_t g = 0; g < p.glued(); ++g) glued[p.id[p.mobile + g] - p.mobile] = p.glued_wall[g];
    hsize_t glued_dims[1] = {p.glued()};
    root.createDataSet("glued_wall", H5::PredType::NATIVE_UINT32, H5::DataSpace(1, glued_dims))
        .write(glued.data(), H5::PredType::NATIVE_UINT32);
  }
  hsize_t three[1] = {3};  // the body force, for measures against a grain's weight
  root.createAttribute("gravity", H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, three))
      .write(H5::PredType::NATIVE_DOUBLE, &s.gravity.x);
  H5::Attribute dim = root.createAttribute("dimension", H5::PredType::NATIVE_INT, H5::DataSpace(H5S_SCALAR));
  dim.write(H5::PredType::NATIVE_INT, &s.model.dimension);
  impl_->file.flush(H5F_SCOPE_GLOBAL);
}

namespace {

// Cuts a dataset extendible along axis 0 to `rows` rows.
void shrink(H5::DataSet& set, hsize_t rows) {
  H5::DataSpace space = set.getSpace();
  std::vector<hsize_t> dims(static_cast<std::size_t>(space.getSimpleExtentNdims()));
  space.getSimpleExtentDims(dims.data());
  if (dims[0] < rows) throw std::runtime_error("frames.h5 holds fewer frames than the checkpoint needs");
  dims[0] = rows;
  set.extend(dims.data());
}

}  // namespace

FramesWriter::FramesWriter(const std::string& h5_path, const std::string& xmf_path, const mechanics::MechanicsSystem& s,
                           bool with_temperature, std::size_t keep_frames)
    : impl_(std::make_unique<Impl>()),
      xmf_path_(xmf_path),
      h5_name_(std::filesystem::path(h5_path).filename().string()),
      n_(s.particles.size()),
      with_temperature_(with_temperature) {
  H5::Exception::dontPrint();
  try {
    impl_->file = H5::H5File(h5_path, H5F_ACC_RDWR);
    impl_->time = impl_->file.openDataSet("time");
    impl_->position = impl_->file.openDataSet("position");
    impl_->velocity = impl_->file.openDataSet("velocity");
    impl_->radius = impl_->file.openDataSet("radius");
    impl_->wall_point = impl_->file.openDataSet("wall_point");
    if (with_temperature_) impl_->temperature = impl_->file.openDataSet("temperature");
    impl_->offset = impl_->file.openDataSet("contacts/offset");
    impl_->pair = impl_->file.openDataSet("contacts/pair");
    impl_->normal_force = impl_->file.openDataSet("contacts/normal_force");
    impl_->lines = impl_->file.nameExists("contacts/line_point") && impl_->file.nameExists("id") &&
                   (!with_temperature_ || impl_->file.nameExists("contacts/heat_flow"));
    if (impl_->lines) {
      impl_->tangential_force = impl_->file.openDataSet("contacts/tangential_force");
      impl_->line_point = impl_->file.openDataSet("contacts/line_point");
      impl_->line_index = impl_->file.openDataSet("contacts/line_index");
      hsize_t dims[2];
      impl_->line_index.getSpace().getSimpleExtentDims(dims);
      impl_->line_index_rows = dims[0];
      if (with_temperature_) {
        impl_->conductance = impl_->file.openDataSet("contacts/conductance");
        impl_->heat_flow = impl_->file.openDataSet("contacts/heat_flow");
      }
    }
    const hsize_t keep = keep_frames;
    for (H5::DataSet* set : {&impl_->time, &impl_->position, &impl_->velocity, &impl_->radius, &impl_->wall_point})
      shrink(*set, keep);
    if (with_temperature_) shrink(impl_->temperature, keep);
    shrink(impl_->offset, keep + 1);
    std::vector<std::uint64_t> offsets(keep + 1);
    impl_->offset.read(offsets.data(), H5::PredType::NATIVE_UINT64);
    impl_->contact_total = offsets.back();
    shrink(impl_->pair, impl_->contact_total);
    shrink(impl_->normal_force, impl_->contact_total);
    if (impl_->lines) {
      shrink(impl_->tangential_force, impl_->contact_total);
      shrink(impl_->line_point, 2 * impl_->contact_total);
      if (with_temperature_) {
        shrink(impl_->conductance, impl_->contact_total);
        shrink(impl_->heat_flow, impl_->contact_total);
      }
    }
    contact_offsets_ = offsets;
    times_.resize(keep);
    if (keep) impl_->time.read(times_.data(), H5::PredType::NATIVE_DOUBLE);
    impl_->file.flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& e) {
    throw std::runtime_error("cannot go on with " + h5_path + ": " + e.getDetailMsg());
  }
}

FramesWriter::~FramesWriter() {
  try {
    write_xmf();  // the index is complete whatever the frame count (see write())
  } catch (...) {
  }
}

void FramesWriter::write(const mechanics::MechanicsSystem& s, const mechanics::ContactGraph& contacts,
                         const FrameHeat* heat) {
  if (with_temperature_ != (heat != nullptr) ||
      (heat && (!heat->temperature || !heat->conductance || heat->conductance->size() != contacts.size() ||
                !heat->wall_temperature || heat->wall_temperature->size() != s.walls.count())))
    throw std::logic_error("FramesWriter: heat given for a run without conduction, missing with it, or incomplete");
  try {
    append_frame(s, contacts, heat);
  } catch (const H5::Exception& e) {
    throw WriteError("cannot write a frame to " + (std::filesystem::path(xmf_path_).parent_path() / h5_name_).string() +
                     " (is the disk full?): " + e.getDetailMsg());
  }
  times_.push_back(s.time);
  // The index lists every frame (about 4 kB each), so rewriting it costs O(frames): every frame while
  // there are few, then every F/20-th (at least every tenth), so that the rewrites of a long run add up to
  // O(F) and not O(F^2), and once more when the writer closes. A killed run's index may miss the last 5 %.
  const std::size_t f = times_.size();
  if (f <= 100 || f % std::max<std::size_t>(10, f / 20) == 0) write_xmf();
}

void FramesWriter::append_frame(const mechanics::MechanicsSystem& s, const mechanics::ContactGraph& contacts,
                                const FrameHeat* heat) {
  const double* temperature = heat ? heat->temperature : nullptr;
  const mechanics::Particles& p = s.particles;
  append(impl_->time, &s.time, H5::PredType::NATIVE_DOUBLE, 1);
  static_assert(sizeof(mechanics::Vec3) == 3 * sizeof(double));
  // Every grain at the row of its id, whatever order the run keeps it in (mechanics/grain_ids.hpp).
  const bool in_order = mechanics::ids_in_order(p);
  auto vectors = [&](const std::vector<mechanics::Vec3>& v) {
    if (in_order) return v.data();
    mechanics::to_id_order(p, v.data(), n_, impl_->vectors);
    return static_cast<const mechanics::Vec3*>(impl_->vectors.data());
  };
  auto scalars = [&](const double* v) {
    if (in_order) return v;
    mechanics::to_id_order(p, v, n_, impl_->scalars);
    return static_cast<const double*>(impl_->scalars.data());
  };
  append(impl_->position, vectors(p.position), H5::PredType::NATIVE_DOUBLE, 1);
  append(impl_->velocity, vectors(p.velocity), H5::PredType::NATIVE_DOUBLE, 1);
  append(impl_->radius, scalars(p.radius.data()), H5::PredType::NATIVE_DOUBLE, 1);
  std::vector<mechanics::Vec3> points(std::max<std::size_t>(1, s.walls.planes.size()));
  for (std::size_t w = 0; w < s.walls.planes.size(); ++w) points[w] = s.walls.planes[w].point;
  append(impl_->wall_point, points.data(), H5::PredType::NATIVE_DOUBLE, 1);
  if (temperature) append(impl_->temperature, scalars(temperature), H5::PredType::NATIVE_DOUBLE, 1);
  mechanics::canonical_contact_order(p, contacts, impl_->order);  // one sort, for the pairs and the lines
  mechanics::contacts_by_id(p, contacts, impl_->order, impl_->pairs, impl_->forces);
  static_assert(sizeof(std::pair<std::int64_t, std::int64_t>) == 2 * sizeof(std::int64_t));
  append(impl_->pair, impl_->pairs.data(), H5::PredType::NATIVE_INT64, contacts.size());
  append(impl_->normal_force, impl_->forces.data(), H5::PredType::NATIVE_DOUBLE, contacts.size());
  if (impl_->lines) append_lines(s, contacts, heat);
  impl_->contact_total += contacts.size();
  const std::uint64_t end = impl_->contact_total;
  append(impl_->offset, &end, H5::PredType::NATIVE_UINT64, 1);
  contact_offsets_.push_back(end);
  impl_->file.flush(H5F_SCOPE_GLOBAL);
}

void FramesWriter::append_lines(const mechanics::MechanicsSystem& s, const mechanics::ContactGraph& contacts,
                                const FrameHeat* heat) {
  Impl& m = *impl_;
  const mechanics::Particles& p = s.particles;
  const std::size_t count = contacts.size();
  mechanics::report_contacts(s, contacts, m.report);
  m.points.resize(2 * count);
  m.tangential.resize(count);
  m.conductance_out.resize(heat ? count : 0);
  m.heat_out.resize(heat ? count : 0);
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t c = m.order[k];
    const bool pair = c < contacts.pairs;
    // A pair's first grain is its lower id (mechanics/grain_ids.hpp): the line starts there.
    const bool swapped = pair && p.id[contacts.i[c]] > p.id[static_cast<std::size_t>(contacts.j[c])];
    m.points[2 * k] = swapped ? m.report.end_j[c] : m.report.end_i[c];
    m.points[2 * k + 1] = swapped ? m.report.end_i[c] : m.report.end_j[c];
    m.tangential[k] = m.report.tangential_force[c];
    if (heat) {
      const double H = (*heat->conductance)[c];  // [W/K]
      const double Ti = heat->temperature[contacts.i[c]];
      const double other = pair ? heat->temperature[static_cast<std::size_t>(contacts.j[c])]
                                : (*heat->wall_temperature)[mechanics::wall_of_partner(contacts.j[c])];
      const double into_i = H * (other - Ti);  // [W]
      m.conductance_out[k] = H;
      m.heat_out[k] = swapped ? -into_i : into_i;
    }
  }
  if (count > m.line_index_rows) {  // the ramp (2k, 2k+1) every frame's lines index into
    std::vector<std::int64_t> more;
    for (hsize_t k = m.line_index_rows; k < count; ++k) more.insert(more.end(), {2 * static_cast<std::int64_t>(k), 2 * static_cast<std::int64_t>(k) + 1});
    append(m.line_index, more.data(), H5::PredType::NATIVE_INT64, count - m.line_index_rows);
    m.line_index_rows = count;
  }
  append(m.line_point, m.points.data(), H5::PredType::NATIVE_DOUBLE, 2 * count);
  append(m.tangential_force, m.tangential.data(), H5::PredType::NATIVE_DOUBLE, count);
  if (heat) {
    append(m.conductance, m.conductance_out.data(), H5::PredType::NATIVE_DOUBLE, count);
    append(m.heat_flow, m.heat_out.data(), H5::PredType::NATIVE_DOUBLE, count);
  }
}

void FramesWriter::write_xmf() const {
  write_frames_index(xmf_path_, {h5_name_, n_, with_temperature_, impl_->lines, times_, contact_offsets_,
                                 impl_->line_index_rows});
}

}  // namespace tpd::io
