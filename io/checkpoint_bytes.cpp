// CheckpointData to bytes and back (io/checkpoint_bytes.hpp): kind (1 byte: r, i, t), name length, name,
// value count, values.
#include "io/checkpoint_bytes.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "numerics/fnv_digest.hpp"

namespace tpd::io {
namespace {

void put(std::vector<char>& out, const void* data, std::size_t size) {
  const auto* b = static_cast<const char*>(data);
  out.insert(out.end(), b, b + size);
}
void put(numerics::Fnv1a& h, const void* data, std::size_t size) { h.mix(data, size); }

// One entry into `out` (bytes, or a digest of them).
template <class Out>
void put_entry(Out& out, char kind, const std::string& name, const void* values, std::size_t count, std::size_t size) {
  const std::uint64_t name_size = name.size(), value_count = count;
  put(out, &kind, 1);
  put(out, &name_size, sizeof name_size);
  put(out, name.data(), name.size());
  put(out, &value_count, sizeof value_count);
  put(out, values, count * size);
}

template <class Out>
void put_all(Out& out, const CheckpointData& data) {
  for (const auto& [name, v] : data.reals) put_entry(out, 'r', name, v.data(), v.size(), sizeof(double));
  for (const auto& [name, v] : data.integers) put_entry(out, 'i', name, v.data(), v.size(), sizeof(std::int64_t));
  for (const auto& [name, s] : data.texts) put_entry(out, 't', name, s.data(), s.size(), 1);
}

struct Reader {
  const std::vector<char>& in;
  std::size_t at = 0;
  void take(void* to, std::size_t size) {
    if (size > in.size() - at) throw std::invalid_argument("checkpoint bytes end inside an entry");
    if (size > 0) std::memcpy(to, in.data() + at, size);  // an empty list's data() may be null
    at += size;
  }
  std::size_t count() {
    std::uint64_t n = 0;
    take(&n, sizeof n);
    if (n > in.size()) throw std::invalid_argument("checkpoint bytes: a count beyond their size");
    return static_cast<std::size_t>(n);
  }
  std::string text() {
    std::string s(count(), '\0');
    take(s.data(), s.size());
    return s;
  }
  template <class T>
  std::vector<T> values() {
    std::vector<T> v(count());
    take(v.data(), v.size() * sizeof(T));
    return v;
  }
};

}  // namespace

std::vector<char> checkpoint_bytes(const CheckpointData& data) {
  std::vector<char> out;
  put_all(out, data);
  return out;
}

std::uint64_t checkpoint_digest(const CheckpointData& data) {
  numerics::Fnv1a h;
  put_all(h, data);
  return h.value();
}

CheckpointData checkpoint_from_bytes(const std::vector<char>& bytes) {
  CheckpointData data;
  Reader r{bytes};
  while (r.at < bytes.size()) {
    char kind = 0;
    r.take(&kind, 1);
    std::string name = r.text();
    if (kind == 'r') data.reals[name] = r.values<double>();
    else if (kind == 'i') data.integers[name] = r.values<std::int64_t>();
    else if (kind == 't') data.texts[name] = r.text();
    else throw std::invalid_argument("checkpoint bytes: an entry of unknown kind");
  }
  return data;
}

}  // namespace tpd::io
