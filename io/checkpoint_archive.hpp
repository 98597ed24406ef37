// Capture and restore from one list: a state struct names each checkpointed field once, in a function
// template `checkpoint_fields(Archive& a, Self& s)` called with SaveArchive (Self const: the fields are
// copied into a CheckpointData) or with LoadArchive (the fields are read back, every size checked against
// the scene built from the same case). Vectors are stored flat (x, y, z); an empty optional is NaN.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "io/case_error.hpp"
#include "io/checkpoint_file.hpp"
#include "mechanics/vec3.hpp"

namespace tpd::io {

namespace archive_detail {

using mechanics::Vec3;
constexpr double none = std::numeric_limits<double>::quiet_NaN();

inline void put(std::vector<double>& out, const double& x) { out.push_back(x); }
inline void put(std::vector<double>& out, const std::optional<double>& x) { out.push_back(x ? *x : none); }
inline void put(std::vector<double>& out, const Vec3& x) { out.insert(out.end(), {x.x, x.y, x.z}); }
inline constexpr std::size_t width(const Vec3*) { return 3; }
template <class T>
constexpr std::size_t width(const T*) { return 1; }

inline void take(const double* in, double& x) { x = in[0]; }
inline void take(const double* in, std::optional<double>& x) { x = std::isnan(in[0]) ? std::nullopt : std::optional<double>(in[0]); }
inline void take(const double* in, Vec3& x) { x = {in[0], in[1], in[2]}; }

template <class T>
std::int64_t widen(const T& x) { return static_cast<std::int64_t>(x); }
template <class T>
void narrow(std::int64_t v, T& x) {
  if constexpr (std::is_same_v<T, bool>) x = v != 0;
  else x = static_cast<T>(v);
}

[[noreturn]] inline void wrong_size(const std::string& key, std::size_t have, std::size_t need, const char* what = "") {
  const std::string w = what;
  if (w == " at least" || w == " at most")
    throw CaseError("checkpoint: " + key + " holds " + std::to_string(have) + " values, the scene needs" + w + " " +
                    std::to_string(need));
  throw CaseError("checkpoint: " + key + " holds " + std::to_string(have) + " values, the scene needs " +
                  std::to_string(need) + w);
}

}  // namespace archive_detail

class SaveArchive {
 public:
  static constexpr bool loading = false;
  explicit SaveArchive(CheckpointData& d) : d_(d) {}

  // One value per item of the scene (the loader checks the count), or a list of any length (`_resized`).
  template <class T>
  void reals(const std::string& key, const std::vector<T>& v) { flatten(key, v); }
  template <class T>
  void reals_resized(const std::string& key, const std::vector<T>& v) { flatten(key, v); }
  void reals(const std::string& key, const Eigen::VectorXd& v) { d_.reals[key].assign(v.data(), v.data() + v.size()); }
  template <class T>
  void integers(const std::string& key, const std::vector<T>& v) { widen_all(key, v); }
  template <class T>
  void integers_resized(const std::string& key, const std::vector<T>& v) { widen_all(key, v); }
  // Never changes in a run: the loader compares instead of assigning.
  template <class T>
  void integers_fixed(const std::string& key, const std::vector<T>& v) { widen_all(key, v); }
  template <class T>
  void integers_fixed_if_present(const std::string& key, const std::vector<T>& v) { widen_all(key, v); }

  // Scalars packed into one entry. `required`: how many the loader needs (older files hold fewer of the
  // later ones); 0: the whole entry may be missing.
  template <class... T>
  void real_pack(const std::string& key, const T&... x) {
    std::vector<double>& out = d_.reals[key];
    out.clear();
    (archive_detail::put(out, x), ...);
  }
  template <class... T>
  void integer_pack(const std::string& key, std::size_t /*required*/, const T&... x) {
    d_.integers[key] = {archive_detail::widen(x)...};
  }
  // n items, each giving the same fields: get(i) returns a std::tie of them (doubles, optionals, Vec3s).
  template <class Get>
  void real_items(const std::string& key, std::size_t n, Get get) {
    std::vector<double>& out = d_.reals[key];
    out.clear();
    for (std::size_t i = 0; i < n; ++i) std::apply([&](const auto&... x) { (archive_detail::put(out, x), ...); }, get(i));
  }
  template <class Get>
  void integer_items(const std::string& key, std::size_t n, Get get) {
    std::vector<std::int64_t>& out = d_.integers[key];
    out.clear();
    for (std::size_t i = 0; i < n; ++i) std::apply([&](const auto&... x) { (out.push_back(archive_detail::widen(x)), ...); }, get(i));
  }

 private:
  template <class T>
  void flatten(const std::string& key, const std::vector<T>& v) {
    std::vector<double>& out = d_.reals[key];
    out.clear();
    out.reserve(v.size() * archive_detail::width(static_cast<const T*>(nullptr)));
    for (const T& x : v) archive_detail::put(out, x);
  }
  template <class T>
  void widen_all(const std::string& key, const std::vector<T>& v) {
    d_.integers[key].assign(v.begin(), v.end());
  }
  CheckpointData& d_;
};

class LoadArchive {
 public:
  static constexpr bool loading = true;
  explicit LoadArchive(const CheckpointData& d) : d_(d) {}
  // An entry that older files hold under another name: read from there when the new name is missing.
  void former_name(const std::string& key, const std::string& former) { former_[key] = former; }

  template <class T>
  void reals(const std::string& key, std::vector<T>& v) { unflatten(key, v, false); }
  template <class T>
  void reals_resized(const std::string& key, std::vector<T>& v) { unflatten(key, v, true); }
  void reals(const std::string& key, Eigen::VectorXd& v) {
    const std::vector<double>& in = real(key);
    if (in.size() != static_cast<std::size_t>(v.size())) archive_detail::wrong_size(key, in.size(), static_cast<std::size_t>(v.size()));
    v = Eigen::Map<const Eigen::VectorXd>(in.data(), v.size());
  }
  template <class T>
  void integers(const std::string& key, std::vector<T>& v) {
    const auto& in = integer(key);
    if (in.size() != v.size()) archive_detail::wrong_size(key, in.size(), v.size());
    narrow_all(in, v);
  }
  template <class T>
  void integers_resized(const std::string& key, std::vector<T>& v) {
    const auto& in = integer(key);
    v.resize(in.size());
    narrow_all(in, v);
  }
  template <class T>
  void integers_fixed(const std::string& key, const std::vector<T>& v) {
    const auto& in = integer(key);
    bool same = in.size() == v.size();
    for (std::size_t i = 0; same && i < v.size(); ++i) same = in[i] == archive_detail::widen(v[i]);
    if (!same) throw CaseError("checkpoint: " + key + " is not this case's (the file is damaged, or it belongs to another case)");
  }
  // The same for an entry that older files do not hold.
  template <class T>
  void integers_fixed_if_present(const std::string& key, const std::vector<T>& v) {
    if (has_integers(key)) integers_fixed(key, v);
  }

  template <class... T>
  void real_pack(const std::string& key, T&... x) {
    const std::vector<double>& in = real(key);
    if (in.size() != sizeof...(T)) archive_detail::wrong_size(key, in.size(), sizeof...(T));
    std::size_t k = 0;
    (archive_detail::take(&in[k++], x), ...);
  }
  template <class... T>
  void integer_pack(const std::string& key, std::size_t required, T&... x) {
    if (required == 0 && !has_integers(key)) return;
    const auto& in = integer(key);
    const std::size_t need = required == 0 ? sizeof...(T) : required;
    if (in.size() < need || in.size() > sizeof...(T))
      archive_detail::wrong_size(key, in.size(), in.size() < need ? need : sizeof...(T), in.size() < need ? " at least" : " at most");
    std::size_t k = 0;  // the first in.size() fields are assigned; the later ones keep their defaults
    ((k < in.size() ? archive_detail::narrow(in[k], x) : void(), ++k), ...);
  }
  template <class Get>
  void real_items(const std::string& key, std::size_t n, Get get) {
    const std::vector<double>& in = real(key);
    std::size_t per = 0;
    if (n > 0) std::apply([&](auto&... x) { per = (archive_detail::width(&x) + ...); }, get(0));
    if (in.size() != n * per) archive_detail::wrong_size(key, in.size(), n * per);
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i)
      std::apply([&](auto&... x) { ((archive_detail::take(&in[k], x), k += archive_detail::width(&x)), ...); }, get(i));
  }
  template <class Get>
  void integer_items(const std::string& key, std::size_t n, Get get) {
    const auto& in = integer(key);
    std::size_t per = 0;
    if (n > 0) per = std::tuple_size_v<decltype(get(0))>;
    if (in.size() != n * per) archive_detail::wrong_size(key, in.size(), n * per);
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) std::apply([&](auto&... x) { (archive_detail::narrow(in[k++], x), ...); }, get(i));
  }

 private:
  template <class T>
  void unflatten(const std::string& key, std::vector<T>& v, bool resize) {
    const std::vector<double>& in = real(key);
    const std::size_t w = archive_detail::width(static_cast<const T*>(nullptr));
    if (resize) {
      if (in.size() % w != 0)
        throw CaseError("checkpoint: " + key + " holds " + std::to_string(in.size()) + " values, not a multiple of " +
                        std::to_string(w) + " (" + std::to_string(w) + " per item)");
      v.resize(in.size() / w);
    } else if (in.size() != w * v.size()) {
      archive_detail::wrong_size(key, in.size(), w * v.size(), w == 3 ? " (3 per item)" : "");
    }
    for (std::size_t i = 0; i < v.size(); ++i) archive_detail::take(&in[w * i], v[i]);
  }
  template <class T>
  void narrow_all(const std::vector<std::int64_t>& in, std::vector<T>& v) {
    for (std::size_t i = 0; i < v.size(); ++i) archive_detail::narrow(in[i], v[i]);
  }
  std::string stored(const std::string& key, bool real) const {
    const bool here = real ? d_.reals.count(key) > 0 : d_.integers.count(key) > 0;
    const auto f = former_.find(key);
    return here || f == former_.end() ? key : f->second;
  }
  const std::vector<double>& real(const std::string& key) const { return d_.real(stored(key, true)); }
  const std::vector<std::int64_t>& integer(const std::string& key) const { return d_.integer(stored(key, false)); }
  bool has_integers(const std::string& key) const { return d_.integers.count(stored(key, false)) > 0; }
  const CheckpointData& d_;
  std::map<std::string, std::string> former_;
};

}  // namespace tpd::io
