// A strict reader over one TOML table: every accessor names the key it knows (present or not), so
// finish() can reject any key nobody asked for. Errors carry file:line:column, the full key path and
// what is allowed.
#pragma once
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "io/case_error.hpp"
#include "mechanics/vec3.hpp"

namespace tpd::io {

struct Range {
  double min = -1e300, max = 1e300;
  bool min_open = false, max_open = false;  // true: the bound itself is not allowed
  std::string describe() const;
  bool contains(double v) const;
};

class TomlReader {
 public:
  TomlReader(const toml::table& table, std::string path);

  double number(const std::string& key, std::optional<double> fallback, Range range = {});
  long integer(const std::string& key, std::optional<long> fallback, long min, long max);
  std::string string(const std::string& key, std::optional<std::string> fallback);
  std::string choice(const std::string& key, std::optional<std::string> fallback,
                     const std::vector<std::string>& allowed);
  // choice() read straight into an enum: `options` pairs each allowed name with its value.
  template <class E>
  E option(const std::string& key, E fallback, const std::vector<std::pair<std::string, E>>& options) {
    std::vector<std::string> names;
    std::optional<std::string> fallback_name;
    for (const auto& [name, value] : options) {
      names.push_back(name);
      if (value == fallback) fallback_name = name;
    }
    const std::string given = choice(key, fallback_name, names);
    for (const auto& [name, value] : options)
      if (name == given) return value;
    return fallback;
  }
  // A key this table must not have here, with the reason (a key of another variant of the table).
  void forbid(const std::string& key, const std::string& reason);
  bool boolean(const std::string& key, std::optional<bool> fallback);
  mechanics::Vec3 vec3(const std::string& key, std::optional<mechanics::Vec3> fallback);
  std::vector<std::string> strings(const std::string& key);
  // An array of numbers, each in range; absent: the fallback.
  std::vector<double> numbers(const std::string& key, std::vector<double> fallback, Range range = {});
  std::optional<TomlReader> table(const std::string& key);
  std::vector<TomlReader> tables(const std::string& key);  // an array of tables, or absent
  std::vector<std::string> keys() const;                   // keys present, in order of the file
  bool has(const std::string& key) const;
  const toml::node* raw(const std::string& key) { return node(key); }  // for shapes the accessors lack

  // Rejects keys that no accessor named.
  void finish() const;

  const std::string& path() const { return path_; }
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;  // about the table itself

 private:
  const toml::node* node(const std::string& key);
  const toml::table* table_;
  std::string path_;
  std::set<std::string> known_;
};

// "file:line:col" of a node, or "--set KEY" for a value given on the command line.
std::string where(const toml::source_region& source);

// Applies one "a.b.c=value" override to the document. The value is parsed as TOML; what does not
// parse is taken as a string. Indices into arrays of tables are numbers: "stages.1.max_time=2".
void apply_override(toml::table& document, const std::string& assignment);

}  // namespace tpd::io
