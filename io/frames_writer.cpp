// HDF5 frame output (io/h5.hpp; serial, or collective from MPI ranks with parallel HDF5); the XDMF index
// beside it is io/frames_index.cpp's.
#include "io/frames_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/frames_index.hpp"
#include "io/h5.hpp"
#include "io/write_error.hpp"
#include "mechanics/contact_report.hpp"
#include "mechanics/grain_ids.hpp"

namespace tpd::io {

struct FramesWriter::Impl {
  h5::Handle file;
  h5::Handle access, transfer;  // MPI-IO access and collective transfers on several ranks, else empty
  RankShare share;
  h5::Handle time, position, velocity, radius, offset, pair, normal_force, wall_point, temperature;
  // The contacts' lines and what they carry (files written before them have none: then `lines` is false
  // and a resumed run goes on without them).
  h5::Handle tangential_force, line_point, line_index, conductance, heat_flow;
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

  hid_t transfer_list() const { return transfer.valid() ? transfer.id() : H5P_DEFAULT; }
  // This rank's block [first, last) of `total` rows split evenly over the ranks.
  std::pair<hsize_t, hsize_t> block_of(hsize_t total) const {
    const auto r = static_cast<hsize_t>(share.rank), R = static_cast<hsize_t>(share.ranks);
    return {total * r / R, total * (r + 1) / R};
  }
  // Opens (or creates) the file, through MPI-IO when the writer is shared.
  void open(const std::string& path, bool create) {
    if (share.ranks > 1) {
      access = h5::parallel_access();
      transfer = h5::collective_transfer();
    }
    const hid_t list = access.valid() ? access.id() : H5P_DEFAULT;
    file = create ? h5::create_file(path, list) : h5::open_file(path, true, list);
  }

  // Appends `rows` rows to a dataset extendible along axis 0 (every rank grows it; collective): rank 0
  // writes them all (the small tables), or with `split` each rank its block of them (rows_data holds all
  // rows, `per_row` values each).
  void append(const h5::Handle& set, const void* rows_data, hid_t type, hsize_t rows, bool split = false) {
    if (rows == 0) return;
    std::vector<hsize_t> dims = h5::dims_of(set);
    const hsize_t before = dims[0];
    h5::set_rows(set, before + rows);
    auto [first, last] = split ? block_of(rows) : std::pair<hsize_t, hsize_t>{0, share.rank == 0 ? rows : 0};
    hsize_t per_row = 1;
    for (std::size_t k = 1; k < dims.size(); ++k) per_row *= dims[k];
    const auto* bytes = static_cast<const unsigned char*>(rows_data) + first * per_row * H5Tget_size(type);
    h5::write_rows(set, type, bytes, before + first, last - first, transfer_list());
  }
  // Appends one frame's row (F, N, ...) of the n grains' values: each rank writes its block of the grains.
  void append_grains(const h5::Handle& set, const void* grains, hid_t type, hsize_t n) {
    std::vector<hsize_t> dims = h5::dims_of(set);
    const hsize_t frame = dims[0];
    h5::set_rows(set, frame + 1);
    const auto [first, last] = block_of(n);
    hsize_t per_grain = 1;
    for (std::size_t k = 2; k < dims.size(); ++k) per_grain *= dims[k];
    std::vector<hsize_t> start(dims.size(), 0), count = dims;
    start[0] = frame;
    count[0] = 1;
    start[1] = first;
    count[1] = last - first;
    const auto* bytes = static_cast<const unsigned char*>(grains) + first * per_grain * H5Tget_size(type);
    h5::write_block(set, type, bytes, start, count, transfer_list());
  }
  // A static dataset written once, whole, by rank 0 (the others take part in the collective call).
  void write_static(const h5::Handle& set, hid_t type, const void* data) {
    const std::vector<hsize_t> dims = h5::dims_of(set);
    std::vector<hsize_t> start(dims.size(), 0), count = dims;
    if (share.rank != 0) count.assign(dims.size(), 0);
    h5::write_block(set, type, data, start, count, transfer_list());
  }
};

namespace {

// A dataset extendible along axis 0, its other axes fixed: chunk[0] rows per chunk, chunk[k] = dims[k].
h5::Handle extendible(hid_t where, const std::string& name, hid_t type, std::vector<hsize_t> chunk) {
  std::vector<hsize_t> dims = chunk;
  dims[0] = 0;
  return h5::create_dataset(where, name, type, dims, chunk);
}

}  // namespace

FramesWriter::FramesWriter(const std::string& h5_path, const std::string& xmf_path,
                           const mechanics::MechanicsSystem& s, bool with_temperature, const RankShare& share)
    : impl_(std::make_unique<Impl>()),
      xmf_path_(xmf_path),
      h5_name_(std::filesystem::path(h5_path).filename().string()),
      n_(s.particles.size()),
      with_temperature_(with_temperature) {
  Impl& m = *impl_;
  m.share = share;
  m.open(h5_path, true);
  const hid_t root = m.file.id();
  const hid_t real = H5T_NATIVE_DOUBLE;
  const hsize_t n = std::max<hsize_t>(1, n_);
  m.time = extendible(root, "time", real, {64});
  m.position = extendible(root, "position", real, {1, n, 3});
  m.velocity = extendible(root, "velocity", real, {1, n, 3});
  m.radius = extendible(root, "radius", real, {1, n});
  const hsize_t planes = std::max<hsize_t>(1, s.walls.planes.size());
  m.wall_point = extendible(root, "wall_point", real, {16, planes, 3});
  if (with_temperature_) m.temperature = extendible(root, "temperature", real, {1, n});
  const h5::Handle contacts = h5::create_group(root, "contacts");
  m.offset = extendible(contacts.id(), "offset", H5T_NATIVE_UINT64, {64});
  m.pair = extendible(contacts.id(), "pair", H5T_NATIVE_INT64, {4096, 2});
  m.normal_force = extendible(contacts.id(), "normal_force", real, {4096});
  m.tangential_force = extendible(contacts.id(), "tangential_force", real, {4096});
  m.line_point = extendible(contacts.id(), "line_point", real, {4096, 3});
  m.line_index = extendible(contacts.id(), "line_index", H5T_NATIVE_INT64, {4096, 2});
  if (with_temperature_) {
    m.conductance = extendible(contacts.id(), "conductance", real, {4096});
    m.heat_flow = extendible(contacts.id(), "heat_flow", real, {4096});
  }
  const std::uint64_t zero = 0;
  m.append(m.offset, &zero, H5T_NATIVE_UINT64, 1);
  contact_offsets_.assign(1, 0);
  // Static per-particle data and the wall names, for analysis scripts; grains in id order, as every frame.
  const mechanics::Particles& p = s.particles;
  const h5::Handle mass = h5::create_dataset(root, "mass", real, {n_});
  mechanics::to_id_order(p, p.mass.data(), n_, m.scalars);
  if (n_) m.write_static(mass, real, m.scalars.data());
  std::vector<std::uint64_t> ids(n_);  // row k is grain k; for ParaView, which shows point data only
  for (std::size_t k = 0; k < n_; ++k) ids[k] = k;
  const h5::Handle id = h5::create_dataset(root, "id", H5T_NATIVE_UINT64, {n_});
  if (n_) m.write_static(id, H5T_NATIVE_UINT64, ids.data());
  std::string names;
  for (const std::string& w : s.walls.names()) names += (names.empty() ? "" : ",") + w;
  h5::write_text_attribute(root, "walls", names.empty() ? std::string(" ") : names);
  if (!s.walls.planes.empty()) {
    std::vector<mechanics::Vec3> normals;
    for (const auto& w : s.walls.planes) normals.push_back(w.normal);
    m.write_static(h5::create_dataset(root, "wall_normal", real, {s.walls.planes.size(), 3}), real, normals.data());
  }
  if (!s.walls.cylinders.empty()) {  // cylinders never move: (axis x, axis y, radius) [m] once
    std::vector<double> cyl;
    for (const auto& w : s.walls.cylinders) cyl.insert(cyl.end(), {w.axis_x, w.axis_y, w.radius});
    m.write_static(h5::create_dataset(root, "cylinder", real, {s.walls.cylinders.size(), 3}), real, cyl.data());
  }
  if (p.glued() > 0) {  // rough walls: the last grains (by id) are glued, to these walls, for ever
    std::vector<std::uint32_t> glued(p.glued());
    for (std::size_t g = 0; g < p.glued(); ++g) glued[p.id[p.mobile + g] - p.mobile] = p.glued_wall[g];
    m.write_static(h5::create_dataset(root, "glued_wall", H5T_NATIVE_UINT32, {p.glued()}), H5T_NATIVE_UINT32, glued.data());
  }
  // The body force, for measures against a grain's weight.
  h5::write_attribute(root, "gravity", real, &s.gravity.x, 3);
  h5::write_attribute(root, "dimension", H5T_NATIVE_INT, &s.model.dimension);
  h5::flush(m.file);
}

namespace {

// Cuts a dataset extendible along axis 0 to `rows` rows.
void shrink(const h5::Handle& set, hsize_t rows) {
  if (h5::rows_of(set) < rows) throw std::runtime_error("frames.h5 holds fewer frames than the checkpoint needs");
  h5::set_rows(set, rows);
}

}  // namespace

FramesWriter::FramesWriter(const std::string& h5_path, const std::string& xmf_path, const mechanics::MechanicsSystem& s,
                           bool with_temperature, std::size_t keep_frames, const RankShare& share)
    : impl_(std::make_unique<Impl>()),
      xmf_path_(xmf_path),
      h5_name_(std::filesystem::path(h5_path).filename().string()),
      n_(s.particles.size()),
      with_temperature_(with_temperature) {
  Impl& m = *impl_;
  m.share = share;
  try {
    m.open(h5_path, false);
    const hid_t root = m.file.id();
    m.time = h5::open_dataset(root, "time");
    m.position = h5::open_dataset(root, "position");
    m.velocity = h5::open_dataset(root, "velocity");
    m.radius = h5::open_dataset(root, "radius");
    m.wall_point = h5::open_dataset(root, "wall_point");
    if (with_temperature_) m.temperature = h5::open_dataset(root, "temperature");
    m.offset = h5::open_dataset(root, "contacts/offset");
    m.pair = h5::open_dataset(root, "contacts/pair");
    m.normal_force = h5::open_dataset(root, "contacts/normal_force");
    m.lines = h5::exists(root, "contacts/line_point") && h5::exists(root, "id") &&
              (!with_temperature_ || h5::exists(root, "contacts/heat_flow"));
    if (m.lines) {
      m.tangential_force = h5::open_dataset(root, "contacts/tangential_force");
      m.line_point = h5::open_dataset(root, "contacts/line_point");
      m.line_index = h5::open_dataset(root, "contacts/line_index");
      m.line_index_rows = h5::rows_of(m.line_index);
      if (with_temperature_) {
        m.conductance = h5::open_dataset(root, "contacts/conductance");
        m.heat_flow = h5::open_dataset(root, "contacts/heat_flow");
      }
    }
    if (share.shared())
      for (const h5::Handle* set : {&m.time, &m.position, &m.velocity, &m.radius, &m.wall_point, &m.offset, &m.pair})
        if (!h5::allocated_early(*set))
          throw std::runtime_error("it was written on one rank by a tpd older than its MPI-IO writes (2026-12-18), "
                                   "which MPI-IO cannot go on with: resume it on one rank (tpd run --resume without mpirun)");
    const hsize_t keep = keep_frames;
    for (const h5::Handle* set : {&m.time, &m.position, &m.velocity, &m.radius, &m.wall_point}) shrink(*set, keep);
    if (with_temperature_) shrink(m.temperature, keep);
    shrink(m.offset, keep + 1);
    std::vector<std::uint64_t> offsets(keep + 1);
    h5::read_all(m.offset, H5T_NATIVE_UINT64, offsets.data());
    m.contact_total = offsets.back();
    shrink(m.pair, m.contact_total);
    shrink(m.normal_force, m.contact_total);
    if (m.lines) {
      shrink(m.tangential_force, m.contact_total);
      shrink(m.line_point, 2 * m.contact_total);
      if (with_temperature_) {
        shrink(m.conductance, m.contact_total);
        shrink(m.heat_flow, m.contact_total);
      }
    }
    contact_offsets_ = offsets;
    times_.resize(keep);
    if (keep) h5::read_all(m.time, H5T_NATIVE_DOUBLE, times_.data());
    h5::flush(m.file);
  } catch (const h5::Error& e) {
    throw std::runtime_error("cannot go on with " + h5_path + ": " + e.detail());
  }
}

FramesWriter::~FramesWriter() {
  try {
    if (impl_->share.rank == 0) write_xmf();  // the index is complete whatever the frame count (see write())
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
  } catch (const h5::Error& e) {
    throw WriteError("cannot write a frame to " + (std::filesystem::path(xmf_path_).parent_path() / h5_name_).string() +
                     " (is the disk full?): " + e.detail());
  }
  times_.push_back(s.time);
  // The index lists every frame (about 4 kB each), so rewriting it costs O(frames): every frame while
  // there are few, then every F/20-th (at least every tenth), so that the rewrites of a long run add up to
  // O(F) and not O(F^2), and once more when the writer closes. A killed run's index may miss the last 5 %.
  const std::size_t f = times_.size();
  if (impl_->share.rank == 0 && (f <= 100 || f % std::max<std::size_t>(10, f / 20) == 0)) write_xmf();
}

void FramesWriter::append_frame(const mechanics::MechanicsSystem& s, const mechanics::ContactGraph& contacts,
                                const FrameHeat* heat) {
  Impl& m = *impl_;
  const double* temperature = heat ? heat->temperature : nullptr;
  const mechanics::Particles& p = s.particles;
  m.append(m.time, &s.time, H5T_NATIVE_DOUBLE, 1);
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
  m.append_grains(m.position, vectors(p.position), H5T_NATIVE_DOUBLE, n_);
  m.append_grains(m.velocity, vectors(p.velocity), H5T_NATIVE_DOUBLE, n_);
  m.append_grains(m.radius, scalars(p.radius.data()), H5T_NATIVE_DOUBLE, n_);
  std::vector<mechanics::Vec3> points(std::max<std::size_t>(1, s.walls.planes.size()));
  for (std::size_t w = 0; w < s.walls.planes.size(); ++w) points[w] = s.walls.planes[w].point;
  m.append(m.wall_point, points.data(), H5T_NATIVE_DOUBLE, 1);
  if (temperature) m.append_grains(m.temperature, scalars(temperature), H5T_NATIVE_DOUBLE, n_);
  mechanics::canonical_contact_order(p, contacts, impl_->order);  // one sort, for the pairs and the lines
  mechanics::contacts_by_id(p, contacts, impl_->order, impl_->pairs, impl_->forces);
  static_assert(sizeof(std::pair<std::int64_t, std::int64_t>) == 2 * sizeof(std::int64_t));
  m.append(m.pair, m.pairs.data(), H5T_NATIVE_INT64, contacts.size(), true);
  m.append(m.normal_force, m.forces.data(), H5T_NATIVE_DOUBLE, contacts.size(), true);
  if (impl_->lines) append_lines(s, contacts, heat);
  impl_->contact_total += contacts.size();
  const std::uint64_t end = impl_->contact_total;
  m.append(m.offset, &end, H5T_NATIVE_UINT64, 1);
  contact_offsets_.push_back(end);
  h5::flush(m.file);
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
    m.append(m.line_index, more.data(), H5T_NATIVE_INT64, count - m.line_index_rows, true);
    m.line_index_rows = count;
  }
  m.append(m.line_point, m.points.data(), H5T_NATIVE_DOUBLE, 2 * count, true);
  m.append(m.tangential_force, m.tangential.data(), H5T_NATIVE_DOUBLE, count, true);
  if (heat) {
    m.append(m.conductance, m.conductance_out.data(), H5T_NATIVE_DOUBLE, count, true);
    m.append(m.heat_flow, m.heat_out.data(), H5T_NATIVE_DOUBLE, count, true);
  }
}

void FramesWriter::write_xmf() const {
  write_frames_index(xmf_path_, {h5_name_, n_, with_temperature_, impl_->lines, times_, contact_offsets_,
                                 impl_->line_index_rows});
}

}  // namespace tpd::io
