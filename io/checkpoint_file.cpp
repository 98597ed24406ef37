// HDF5 (io/h5.hpp): groups /reals, /integers (1-D datasets) and /texts (string attributes of /texts).
#include "io/checkpoint_file.hpp"

#include <cstdio>
#include <filesystem>

#include "io/case_error.hpp"
#include "io/h5.hpp"
#include "io/write_error.hpp"

namespace tpd::io {

const std::vector<double>& CheckpointData::real(const std::string& name) const {
  const auto it = reals.find(name);
  if (it == reals.end()) throw CaseError("checkpoint: no entry reals/" + name);
  return it->second;
}
const std::vector<std::int64_t>& CheckpointData::integer(const std::string& name) const {
  const auto it = integers.find(name);
  if (it == integers.end()) throw CaseError("checkpoint: no entry integers/" + name);
  return it->second;
}
const std::string& CheckpointData::text(const std::string& name) const {
  const auto it = texts.find(name);
  if (it == texts.end()) throw CaseError("checkpoint: no entry texts/" + name);
  return it->second;
}

namespace {

// A list, whole or (several ranks) this rank's block of it: rows [n r / R, n (r + 1) / R).
template <class T>
void write_array(hid_t g, const std::string& name, const std::vector<T>& v, const RankShare& share, hid_t transfer) {
  const h5::Handle set = h5::create_dataset(g, name, h5::native<T>(), {v.size()});
  if (v.empty()) return;
  const auto n = static_cast<hsize_t>(v.size()), r = static_cast<hsize_t>(share.rank), R = static_cast<hsize_t>(share.ranks);
  const hsize_t first = n * r / R, last = n * (r + 1) / R;
  h5::write_rows(set, h5::native<T>(), v.data() + first, first, last - first, transfer);
}

template <class T>
std::vector<T> read_array(hid_t g, const std::string& name, const std::string& path) {
  const h5::Handle set = h5::open_dataset(g, name);
  const std::vector<hsize_t> dims = h5::dims_of(set);
  if (dims.size() != 1) throw CaseError(path + ": the checkpoint's " + name + " is not a list");
  std::vector<T> v(dims[0]);
  if (!v.empty()) h5::read_all(set, h5::native<T>(), v.data());
  return v;
}

// Entry names may contain '/', which HDF5 reads as a path: stored with ':' instead.
std::string stored(std::string name) {
  for (char& ch : name)
    if (ch == '/') ch = ':';
  return name;
}
std::string loaded(std::string name) {
  for (char& ch : name)
    if (ch == ':') ch = '/';
  return name;
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointData& data, const RankShare& share) {
  const std::string tmp = path + ".tmp";
  try {
    {
      h5::Handle access, transfer;  // MPI-IO and collective writes on several ranks
      if (share.shared()) access = h5::parallel_access(), transfer = h5::collective_transfer();
      const hid_t transfer_list = transfer.valid() ? transfer.id() : H5P_DEFAULT;
      const h5::Handle file = h5::create_file(tmp, access.valid() ? access.id() : H5P_DEFAULT);
      const h5::Handle reals = h5::create_group(file.id(), "reals"), integers = h5::create_group(file.id(), "integers"),
                       texts = h5::create_group(file.id(), "texts");
      for (const auto& [name, v] : data.reals) write_array(reals.id(), stored(name), v, share, transfer_list);
      for (const auto& [name, v] : data.integers) write_array(integers.id(), stored(name), v, share, transfer_list);
      for (const auto& [name, s] : data.texts) h5::write_text_attribute(texts.id(), stored(name), s);
      h5::flush(file);
    }  // closed on every rank (collectively on several) before rank 0 renames it
    if (share.rank == 0) std::filesystem::rename(tmp, path);
  } catch (const h5::Error& e) {
    std::error_code ec;
    if (share.rank == 0) std::filesystem::remove(tmp, ec);
    throw WriteError("cannot write the checkpoint " + path + " (is the disk full?): " + e.detail());
  }
}

CheckpointData read_checkpoint(const std::string& path) {
  CheckpointData data;
  try {
    const h5::Handle file = h5::open_file(path, false);
    const h5::Handle reals = h5::open_group(file.id(), "reals"), integers = h5::open_group(file.id(), "integers"),
                     texts = h5::open_group(file.id(), "texts");
    for (const std::string& name : h5::members(reals.id()))
      data.reals[loaded(name)] = read_array<double>(reals.id(), name, path);
    for (const std::string& name : h5::members(integers.id()))
      data.integers[loaded(name)] = read_array<std::int64_t>(integers.id(), name, path);
    for (auto& [name, text] : h5::text_attributes(texts.id())) data.texts[loaded(name)] = text;
  } catch (const h5::Error& e) {
    throw CaseError(path + ": cannot read the checkpoint (" + e.detail() + ")");
  }
  return data;
}

}  // namespace tpd::io
