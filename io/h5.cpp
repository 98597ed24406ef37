// The HDF5 C API calls behind io/h5.hpp: each checks its result and turns a failure into h5::Error with
// the API call's name and the innermost reason from HDF5's error stack.
#include "io/h5.hpp"

#include <cstring>

namespace tpd::io::h5 {
namespace {

struct StackWords {
  std::string api, reason;  // the outermost call (the API function) and the innermost description
};

herr_t collect(unsigned n, const H5E_error2_t* e, void* data) {
  auto* words = static_cast<StackWords*>(data);
  if (n == 0) words->api = std::string(e->func_name ? e->func_name : "HDF5") + ": " + (e->desc ? e->desc : "");
  words->reason = e->desc ? e->desc : "";
  return 0;
}

[[noreturn]] void fail(const std::string& what) {
  StackWords words;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect, &words);
  H5Eclear2(H5E_DEFAULT);
  std::string message = what;
  if (!words.api.empty()) message += ": " + words.api;
  if (!words.reason.empty() && words.api.find(words.reason) == std::string::npos) message += " (" + words.reason + ")";
  throw Error(message);
}

hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) fail(what);
  return id;
}

void checked_call(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

Handle space_of(const Handle& set) {
  return Handle(checked(H5Dget_space(set.id()), "cannot read a dataset's shape"), H5Sclose);
}

Handle simple_space(const std::vector<hsize_t>& dims, const std::vector<hsize_t>* max = nullptr) {
  return Handle(checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max ? max->data() : nullptr),
                        "cannot make a dataspace"),
                H5Sclose);
}

// The file and memory spaces of rows [first, first + count) along axis 0.
std::pair<Handle, Handle> rows_spaces(const Handle& set, hsize_t first, hsize_t count) {
  Handle file = space_of(set);
  const int rank = H5Sget_simple_extent_ndims(file.id());
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 1)), 1);
  if (rank > 0) H5Sget_simple_extent_dims(file.id(), dims.data(), nullptr);
  std::vector<hsize_t> start(dims.size(), 0), size = dims;
  start[0] = first;
  size[0] = count;
  if (count == 0) {
    checked_call(H5Sselect_none(file.id()), "cannot select no rows");
    Handle memory = simple_space(size);
    checked_call(H5Sselect_none(memory.id()), "cannot select no rows");
    return {std::move(file), std::move(memory)};
  }
  checked_call(H5Sselect_hyperslab(file.id(), H5S_SELECT_SET, start.data(), nullptr, size.data(), nullptr),
               "cannot select rows " + std::to_string(first) + " to " + std::to_string(first + count));
  return {std::move(file), simple_space(size)};
}

}  // namespace

bool parallel_available() {
#ifdef H5_HAVE_PARALLEL
  return true;
#else
  return false;
#endif
}

Handle parallel_access() {
#ifdef H5_HAVE_PARALLEL
  Handle list(checked(H5Pcreate(H5P_FILE_ACCESS), "cannot make file-access properties"), H5Pclose);
  checked_call(H5Pset_fapl_mpio(list.id(), MPI_COMM_WORLD, MPI_INFO_NULL), "cannot set MPI-IO access");
  return list;
#else
  throw Error("this tpd's HDF5 is serial: it cannot write a file from several MPI ranks");
#endif
}

Handle collective_transfer() {
#ifdef H5_HAVE_PARALLEL
  Handle list(checked(H5Pcreate(H5P_DATASET_XFER), "cannot make transfer properties"), H5Pclose);
  checked_call(H5Pset_dxpl_mpio(list.id(), H5FD_MPIO_COLLECTIVE), "cannot set collective transfers");
  return list;
#else
  throw Error("this tpd's HDF5 is serial: it cannot write a file from several MPI ranks");
#endif
}

void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

Handle create_file(const std::string& path, hid_t access) {
  quiet();
  return Handle(checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access), "cannot create " + path), H5Fclose);
}

Handle open_file(const std::string& path, bool writable, hid_t access) {
  quiet();
  return Handle(checked(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, access), "cannot open " + path),
                H5Fclose);
}

void flush(const Handle& file) { checked_call(H5Fflush(file.id(), H5F_SCOPE_GLOBAL), "cannot flush the file"); }

bool exists(hid_t where, const std::string& path) {
  std::size_t from = 0;
  while (true) {
    const std::size_t slash = path.find('/', from);
    const std::string prefix = path.substr(0, slash);
    const htri_t there = H5Lexists(where, prefix.c_str(), H5P_DEFAULT);
    if (there < 0) fail("cannot look for " + prefix);
    if (there == 0) return false;
    if (slash == std::string::npos) return true;
    from = slash + 1;
  }
}

Handle create_group(hid_t where, const std::string& name) {
  return Handle(checked(H5Gcreate2(where, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "cannot create group " + name),
                H5Gclose);
}

Handle open_group(hid_t where, const std::string& name) {
  return Handle(checked(H5Gopen2(where, name.c_str(), H5P_DEFAULT), "cannot open group " + name), H5Gclose);
}

std::vector<std::string> members(hid_t group) {
  H5G_info_t info;
  checked_call(H5Gget_info(group, &info), "cannot list a group");
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t size = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (size < 0) fail("cannot read a group member's name");
    std::string name(static_cast<std::size_t>(size) + 1, '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(size));
    names.push_back(name);
  }
  return names;
}

Handle create_dataset(hid_t where, const std::string& name, hid_t type, const std::vector<hsize_t>& dims,
                      const std::vector<hsize_t>& chunk) {
  Handle props(checked(H5Pcreate(H5P_DATASET_CREATE), "cannot make dataset properties"), H5Pclose);
  Handle space;
  if (chunk.empty()) {
    space = simple_space(dims);
  } else {
    std::vector<hsize_t> max = dims;
    max[0] = H5S_UNLIMITED;
    space = simple_space(dims, &max);
    checked_call(H5Pset_chunk(props.id(), static_cast<int>(chunk.size()), chunk.data()), "cannot chunk " + name);
    // Space for every chunk when the dataset grows, as parallel HDF5 needs it: a file a serial run wrote
    // with HDF5's default (a chunk's space when it is first written) fails when a run resumed on several
    // ranks goes on writing it (Open MPI's pwritev: Invalid argument, here with HDF5 1.10.8).
    checked_call(H5Pset_alloc_time(props.id(), H5D_ALLOC_TIME_EARLY), "cannot set the allocation time of " + name);
  }
  // No fill values: tpd writes every element of every dataset (whole rows of the extendible ones), so
  // HDF5 would fill each chunk it allocates and then overwrite it (0.13 s of a 0.67 s frame of 4e5 grains
  // on 2 ranks here; serially, with the early allocation, 0.46 s against 0.28 s). A chunk's unused tail
  // past the extent is read from the file's new space (zeros), never taken from the heap: the chunks are
  // allocated before they are written.
  checked_call(H5Pset_fill_time(props.id(), H5D_FILL_TIME_NEVER), "cannot set the fill time of " + name);
  return Handle(checked(H5Dcreate2(where, name.c_str(), type, space.id(), H5P_DEFAULT, props.id(), H5P_DEFAULT),
                        "cannot create dataset " + name),
                H5Dclose);
}

Handle open_dataset(hid_t where, const std::string& name) {
  return Handle(checked(H5Dopen2(where, name.c_str(), H5P_DEFAULT), "cannot open dataset " + name), H5Dclose);
}

bool allocated_early(const Handle& set) {
  const Handle props(checked(H5Dget_create_plist(set.id()), "cannot read a dataset's properties"), H5Pclose);
  H5D_alloc_time_t when = H5D_ALLOC_TIME_DEFAULT;
  checked_call(H5Pget_alloc_time(props.id(), &when), "cannot read a dataset's allocation time");
  return when == H5D_ALLOC_TIME_EARLY;
}

std::vector<hsize_t> dims_of(const Handle& set) {
  const Handle space = space_of(set);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 0) fail("cannot read a dataset's rank");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  return dims;
}

hsize_t rows_of(const Handle& set) {
  const std::vector<hsize_t> dims = dims_of(set);
  return dims.empty() ? 0 : dims[0];
}

void set_rows(const Handle& set, hsize_t rows) {
  std::vector<hsize_t> dims = dims_of(set);
  dims.at(0) = rows;
  checked_call(H5Dset_extent(set.id(), dims.data()), "cannot resize a dataset to " + std::to_string(rows) + " rows");
}

void write_all(const Handle& set, hid_t type, const void* data, hid_t transfer) {
  checked_call(H5Dwrite(set.id(), type, H5S_ALL, H5S_ALL, transfer, data), "cannot write a dataset");
}

void read_all(const Handle& set, hid_t type, void* data) {
  checked_call(H5Dread(set.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "cannot read a dataset");
}

void write_rows(const Handle& set, hid_t type, const void* data, hsize_t first, hsize_t count, hid_t transfer) {
  const auto [file, memory] = rows_spaces(set, first, count);
  checked_call(H5Dwrite(set.id(), type, memory.id(), file.id(), transfer, data), "cannot write rows");
}

void write_block(const Handle& set, hid_t type, const void* data, const std::vector<hsize_t>& start,
                 const std::vector<hsize_t>& count, hid_t transfer) {
  Handle file = space_of(set);
  Handle memory = simple_space(count);
  bool empty = false;
  for (hsize_t c : count) empty = empty || c == 0;
  if (empty) {
    checked_call(H5Sselect_none(file.id()), "cannot select nothing");
    checked_call(H5Sselect_none(memory.id()), "cannot select nothing");
  } else {
    checked_call(H5Sselect_hyperslab(file.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
                 "cannot select a block");
  }
  checked_call(H5Dwrite(set.id(), type, memory.id(), file.id(), transfer, data), "cannot write a block");
}

void read_rows(const Handle& set, hid_t type, void* data, hsize_t first, hsize_t count) {
  if (count == 0) return;
  const auto [file, memory] = rows_spaces(set, first, count);
  checked_call(H5Dread(set.id(), type, memory.id(), file.id(), H5P_DEFAULT, data), "cannot read rows");
}

void write_attribute(hid_t where, const std::string& name, hid_t type, const void* data, hsize_t count) {
  Handle space = count == 0 ? Handle(checked(H5Screate(H5S_SCALAR), "cannot make a dataspace"), H5Sclose)
                            : simple_space({count});
  Handle attr(checked(H5Acreate2(where, name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                      "cannot create attribute " + name),
              H5Aclose);
  checked_call(H5Awrite(attr.id(), type, data), "cannot write attribute " + name);
}

void read_attribute(hid_t where, const std::string& name, hid_t type, void* data) {
  Handle attr(checked(H5Aopen(where, name.c_str(), H5P_DEFAULT), "cannot open attribute " + name), H5Aclose);
  checked_call(H5Aread(attr.id(), type, data), "cannot read attribute " + name);
}

bool has_attribute(hid_t where, const std::string& name) {
  const htri_t there = H5Aexists(where, name.c_str());
  if (there < 0) fail("cannot look for attribute " + name);
  return there > 0;
}

void write_text_attribute(hid_t where, const std::string& name, const std::string& text) {
  // Fixed-length, NUL-terminated C strings of the text's size (one NUL for an empty text).
  Handle type(checked(H5Tcopy(H5T_C_S1), "cannot make a string type"), H5Tclose);
  const std::string stored = text.empty() ? std::string(1, '\0') : text;
  checked_call(H5Tset_size(type.id(), stored.size()), "cannot size a string type");
  write_attribute(where, name, type.id(), stored.data());
}

namespace {

herr_t collect_name(hid_t, const char* name, const H5A_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> text_attributes(hid_t where) {
  std::vector<std::string> names;
  hsize_t at = 0;
  checked_call(H5Aiterate2(where, H5_INDEX_NAME, H5_ITER_INC, &at, collect_name, &names), "cannot list attributes");
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& name : names) {
    const Handle attr(checked(H5Aopen(where, name.c_str(), H5P_DEFAULT), "cannot open attribute " + name), H5Aclose);
    const Handle type(checked(H5Aget_type(attr.id()), "cannot read attribute " + name + "'s type"), H5Tclose);
    if (H5Tget_class(type.id()) != H5T_STRING || H5Tis_variable_str(type.id()) > 0) continue;  // not a text
    const std::size_t size = H5Tget_size(type.id());
    std::string text(size, '\0');
    checked_call(H5Aread(attr.id(), type.id(), text.data()), "cannot read attribute " + name);
    text.resize(strnlen(text.data(), size));
    out.emplace_back(name, std::move(text));
  }
  return out;
}

}  // namespace tpd::io::h5
