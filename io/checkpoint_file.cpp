// HDF5 (C++ API): groups /reals, /integers (1-D datasets) and /texts (string attributes of /texts).
#include "io/checkpoint_file.hpp"

#include <H5Cpp.h>

#include <cstdio>
#include <filesystem>

#include "io/case_error.hpp"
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

template <class T>
void write_array(H5::Group& g, const std::string& name, const std::vector<T>& v, const H5::PredType& type) {
  hsize_t dims[1] = {v.size()};
  H5::DataSet set = g.createDataSet(name, type, H5::DataSpace(1, dims));
  if (!v.empty()) set.write(v.data(), type);
}

template <class T>
std::vector<T> read_array(H5::Group& g, const std::string& name, const H5::PredType& type, const std::string& path) {
  H5::DataSet set = g.openDataSet(name);
  if (set.getSpace().getSimpleExtentNdims() != 1) throw CaseError(path + ": the checkpoint's " + name + " is not a list");
  hsize_t n = 0;
  set.getSpace().getSimpleExtentDims(&n);
  std::vector<T> v(n);
  if (n) set.read(v.data(), type);
  return v;
}

std::vector<std::string> members(H5::Group& g) {
  std::vector<std::string> out;
  for (hsize_t k = 0; k < g.getNumObjs(); ++k) out.push_back(g.getObjnameByIdx(k));
  return out;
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

void write_checkpoint(const std::string& path, const CheckpointData& data) {
  const std::string tmp = path + ".tmp";
  try {
    H5::Exception::dontPrint();
    {
      H5::H5File file(tmp, H5F_ACC_TRUNC);
      H5::Group reals = file.createGroup("reals"), integers = file.createGroup("integers"),
                texts = file.createGroup("texts");
      for (const auto& [name, v] : data.reals) write_array(reals, stored(name), v, H5::PredType::NATIVE_DOUBLE);
      for (const auto& [name, v] : data.integers) write_array(integers, stored(name), v, H5::PredType::NATIVE_INT64);
      for (const auto& [name, s] : data.texts) {
        H5::StrType type(H5::PredType::C_S1, std::max<std::size_t>(1, s.size()));
        texts.createAttribute(stored(name), type, H5::DataSpace(H5S_SCALAR)).write(type, s.empty() ? std::string(1, '\0') : s);
      }
      file.flush(H5F_SCOPE_GLOBAL);
    }
    std::filesystem::rename(tmp, path);
  } catch (const H5::Exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw WriteError("cannot write the checkpoint " + path + " (is the disk full?): " + e.getDetailMsg());
  }
}

CheckpointData read_checkpoint(const std::string& path) {
  CheckpointData data;
  try {
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::Group reals = file.openGroup("reals"), integers = file.openGroup("integers"), texts = file.openGroup("texts");
    for (const std::string& name : members(reals))
      data.reals[loaded(name)] = read_array<double>(reals, name, H5::PredType::NATIVE_DOUBLE, path);
    for (const std::string& name : members(integers))
      data.integers[loaded(name)] = read_array<std::int64_t>(integers, name, H5::PredType::NATIVE_INT64, path);
    for (int k = 0; k < texts.getNumAttrs(); ++k) {
      H5::Attribute a = texts.openAttribute(static_cast<unsigned>(k));
      std::string s;
      a.read(a.getStrType(), s);
      if (s.size() == 1 && s[0] == '\0') s.clear();
      data.texts[loaded(a.getName())] = s;
    }
  } catch (const H5::Exception& e) {
    throw CaseError(path + ": cannot read the checkpoint (" + e.getDetailMsg() + ")");
  }
  return data;
}

}  // namespace tpd::io
