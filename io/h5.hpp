// The HDF5 C API behind handles that close themselves, and the few calls tpd's files need: a failed call
// throws h5::Error with HDF5's own words. The C API, not the C++ one, because Debian's parallel HDF5
// (libhdf5-openmpi-dev), which writes a run's frames collectively from its MPI ranks, has no C++ API; the
// serial build uses the same calls on the serial library.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <exception>
#include <string>
#include <vector>

namespace tpd::io::h5 {

// What HDF5 said when a call failed: the API call and the innermost reason. Not a std::runtime_error:
// callers tell a file's failure (exit 2) from a solver's (exit 1).
class Error : public std::exception {
 public:
  explicit Error(std::string what) : what_(std::move(what)) {}
  const char* what() const noexcept override { return what_.c_str(); }
  const std::string& detail() const { return what_; }

 private:
  std::string what_;
};

// Silences HDF5's own printing of its error stack (tpd says what failed, once); idempotent.
void quiet();

// An HDF5 identifier and the call that closes it.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// The memory type of T (double, int, std::int64_t, std::uint64_t, std::uint32_t).
template <class T>
hid_t native();
template <> inline hid_t native<double>() { return H5T_NATIVE_DOUBLE; }
template <> inline hid_t native<int>() { return H5T_NATIVE_INT; }
template <> inline hid_t native<long>() { return H5T_NATIVE_LONG; }
template <> inline hid_t native<long long>() { return H5T_NATIVE_LLONG; }
template <> inline hid_t native<unsigned long>() { return H5T_NATIVE_ULONG; }
template <> inline hid_t native<unsigned long long>() { return H5T_NATIVE_ULLONG; }
template <> inline hid_t native<unsigned>() { return H5T_NATIVE_UINT; }

// Whether this build's HDF5 writes in parallel (Debian's libhdf5-openmpi-dev, with TPD_MPI).
bool parallel_available();
// A file-access list for MPI-IO over MPI_COMM_WORLD (every rank opens the file, and every call that
// changes its structure is collective), and a transfer list for collective writes. They throw without
// parallel HDF5.
Handle parallel_access();
Handle collective_transfer();

// Files. `access` is a file-access property list (H5P_DEFAULT, or an MPI-IO one: parallel_access()).
Handle create_file(const std::string& path, hid_t access = H5P_DEFAULT);
Handle open_file(const std::string& path, bool writable, hid_t access = H5P_DEFAULT);
void flush(const Handle& file);

// Whether `path` ("a", "a/b") names a link below `where`, every step of it.
bool exists(hid_t where, const std::string& path);
Handle create_group(hid_t where, const std::string& name);
Handle open_group(hid_t where, const std::string& name);
// The names of a group's members, in HDF5's name order.
std::vector<std::string> members(hid_t group);

// Datasets. `chunk` empty: contiguous, of fixed `dims`; else chunked, unlimited along axis 0 and of fixed
// size along the others.
Handle create_dataset(hid_t where, const std::string& name, hid_t type, const std::vector<hsize_t>& dims,
                      const std::vector<hsize_t>& chunk = {});
Handle open_dataset(hid_t where, const std::string& name);
// Whether a chunked dataset gets its chunks' space as it grows (create_dataset's), which writing it from
// several ranks needs; HDF5's default, and the frames.h5 of tpd before 2026-12-18, allocate on first write.
bool allocated_early(const Handle& set);
std::vector<hsize_t> dims_of(const Handle& set);
// Rows along axis 0 (0 for a scalar).
hsize_t rows_of(const Handle& set);
void set_rows(const Handle& set, hsize_t rows);  // extends or cuts along axis 0 (collective in parallel)
// The whole dataset, from or into memory of its size.
void write_all(const Handle& set, hid_t type, const void* data, hid_t transfer = H5P_DEFAULT);
void read_all(const Handle& set, hid_t type, void* data);
// Rows [first, first + count) along axis 0, all trailing axes. count 0 selects nothing (a rank with no
// share of a collective write still calls it).
void write_rows(const Handle& set, hid_t type, const void* data, hsize_t first, hsize_t count,
                hid_t transfer = H5P_DEFAULT);
void read_rows(const Handle& set, hid_t type, void* data, hsize_t first, hsize_t count);
// A block of a dataset: `count` along each axis from `start`; an empty block (any count 0) selects nothing.
void write_block(const Handle& set, hid_t type, const void* data, const std::vector<hsize_t>& start,
                 const std::vector<hsize_t>& count, hid_t transfer = H5P_DEFAULT);

// Attributes: numbers (a scalar when count is 0, else a list) and fixed-length strings.
void write_attribute(hid_t where, const std::string& name, hid_t type, const void* data, hsize_t count = 0);
void read_attribute(hid_t where, const std::string& name, hid_t type, void* data);
bool has_attribute(hid_t where, const std::string& name);
void write_text_attribute(hid_t where, const std::string& name, const std::string& text);
// Every attribute of `where` that is a fixed-length string: (name, text), in name order.
std::vector<std::pair<std::string, std::string>> text_attributes(hid_t where);

}  // namespace tpd::io::h5
