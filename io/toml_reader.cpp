// Strict TOML access for case files (toml++ 3.3).
#include "io/toml_reader.hpp"

#include <cmath>
#include <sstream>

namespace tpd::io {

std::string Range::describe() const {
  std::ostringstream s;
  s.precision(12);
  const bool has_min = min > -1e299, has_max = max < 1e299;
  if (has_min && has_max)
    s << (min_open ? "(" : "[") << min << ", " << max << (max_open ? ")" : "]");
  else if (has_min)
    s << (min_open ? "> " : ">= ") << min;
  else if (has_max)
    s << (max_open ? "< " : "<= ") << max;
  else
    s << "any number";
  return s.str();
}

bool Range::contains(double v) const {
  if (!(v == v)) return false;
  if (min_open ? v <= min : v < min) return false;
  if (max_open ? v >= max : v > max) return false;
  return true;
}

std::string where(const toml::source_region& source) {
  const std::string file = source.path ? *source.path : std::string("<case>");
  if (file.rfind("--set ", 0) == 0) return file;
  return file + ":" + std::to_string(source.begin.line) + ":" + std::to_string(source.begin.column);
}

TomlReader::TomlReader(const toml::table& table, std::string path) : table_(&table), path_(std::move(path)) {}

void TomlReader::fail(const std::string& key, const std::string& message) const {
  const toml::node* n = table_->get(key);
  const toml::source_region& src = n ? n->source() : table_->source();
  throw CaseError(where(src) + ": key '" + key_path(key) + "': " + message);
}

void TomlReader::fail_here(const std::string& message) const {
  throw CaseError(where(table_->source()) + ": " + (path_.empty() ? "" : "table '" + path_ + "': ") + message);
}

const toml::node* TomlReader::node(const std::string& key) {
  known_.insert(key);
  return table_->get(key);
}

bool TomlReader::has(const std::string& key) const { return table_->contains(key); }

void TomlReader::forbid(const std::string& key, const std::string& reason) {
  if (node(key)) fail(key, reason);
}

std::vector<std::string> TomlReader::keys() const {
  std::vector<std::string> out;
  for (auto&& [k, v] : *table_) out.emplace_back(k.str());
  return out;
}

double TomlReader::number(const std::string& key, std::optional<double> fallback, Range range) {
  const toml::node* n = node(key);
  if (!n) {
    if (!fallback) fail(key, "missing; a number " + range.describe() + " is required");
    return *fallback;
  }
  if (!n->is_number()) fail(key, std::string("expected a number ") + range.describe() + ", got a " +
                                     std::string(toml::impl::node_type_friendly_names[static_cast<int>(n->type())]));
  const double v = n->is_integer() ? static_cast<double>(*n->value<long>()) : *n->value<double>();
  if (!range.contains(v)) {
    std::ostringstream s;
    s.precision(12);
    s << v;
    fail(key, "value " + s.str() + " is out of range; allowed: " + range.describe());
  }
  return v;
}

long TomlReader::integer(const std::string& key, std::optional<long> fallback, long min, long max) {
  const toml::node* n = node(key);
  const std::string allowed = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (!n) {
    if (!fallback) fail(key, "missing; " + allowed + " is required");
    return *fallback;
  }
  if (!n->is_integer()) fail(key, "expected " + allowed);
  const long v = *n->value<long>();
  if (v < min || v > max) fail(key, "value " + std::to_string(v) + " is out of range; allowed: " + allowed);
  return v;
}

std::string TomlReader::string(const std::string& key, std::optional<std::string> fallback) {
  const toml::node* n = node(key);
  if (!n) {
    if (!fallback) fail(key, "missing; a string is required");
    return *fallback;
  }
  if (!n->is_string()) fail(key, "expected a string");
  return *n->value<std::string>();
}

std::string TomlReader::choice(const std::string& key, std::optional<std::string> fallback,
                               const std::vector<std::string>& allowed) {
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  const toml::node* n = node(key);
  if (!n) {
    if (!fallback) fail(key, "missing; one of " + list + " is required");
    return *fallback;
  }
  if (!n->is_string()) fail(key, "expected a string, one of " + list);
  const std::string v = *n->value<std::string>();
  for (const std::string& a : allowed)
    if (a == v) return v;
  fail(key, "\"" + v + "\" is not allowed; allowed: " + list);
}

bool TomlReader::boolean(const std::string& key, std::optional<bool> fallback) {
  const toml::node* n = node(key);
  if (!n) {
    if (!fallback) fail(key, "missing; true or false is required");
    return *fallback;
  }
  if (!n->is_boolean()) fail(key, "expected true or false");
  return *n->value<bool>();
}

mechanics::Vec3 TomlReader::vec3(const std::string& key, std::optional<mechanics::Vec3> fallback) {
  const toml::node* n = node(key);
  if (!n) {
    if (!fallback) fail(key, "missing; an array of 3 numbers [x, y, z] is required");
    return *fallback;
  }
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3) fail(key, "expected an array of 3 numbers [x, y, z]");
  double v[3];
  for (std::size_t k = 0; k < 3; ++k) {
    const toml::node& e = *a->get(k);
    if (!e.is_number()) fail(key, "expected an array of 3 numbers [x, y, z]");
    v[k] = e.is_integer() ? static_cast<double>(*e.value<long>()) : *e.value<double>();
    if (!std::isfinite(v[k])) fail(key, "expected finite numbers [x, y, z]");
  }
  return {v[0], v[1], v[2]};
}

std::vector<std::string> TomlReader::strings(const std::string& key) {
  const toml::node* n = node(key);
  std::vector<std::string> out;
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "expected an array of strings");
  for (const toml::node& e : *a) {
    if (!e.is_string()) fail(key, "expected an array of strings");
    out.push_back(*e.value<std::string>());
  }
  return out;
}

std::vector<double> TomlReader::numbers(const std::string& key, std::vector<double> fallback, Range range) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (!a || a->empty()) fail(key, "expected a non-empty array of numbers, e.g. [0.0, 30.0]");
  std::vector<double> out;
  for (const toml::node& e : *a) {
    if (!e.is_number()) fail(key, "expected a non-empty array of numbers, e.g. [0.0, 30.0]");
    const double v = e.is_integer() ? static_cast<double>(*e.value<long>()) : *e.value<double>();
    if (!range.contains(v)) fail(key, "every value must be " + range.describe());
    out.push_back(v);
  }
  return out;
}

std::optional<TomlReader> TomlReader::table(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const toml::table* t = n->as_table();
  if (!t) fail(key, "expected a table");
  return TomlReader(*t, key_path(key));
}

std::vector<TomlReader> TomlReader::tables(const std::string& key) {
  const toml::node* n = node(key);
  std::vector<TomlReader> out;
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "expected an array of tables ([[" + key_path(key) + "]])");
  std::size_t k = 0;
  for (const toml::node& e : *a) {
    const toml::table* t = e.as_table();
    if (!t) fail(key, "expected an array of tables ([[" + key_path(key) + "]])");
    out.emplace_back(*t, key_path(key) + "." + std::to_string(k++));
  }
  return out;
}

void TomlReader::finish() const {
  for (auto&& [k, v] : *table_) {
    if (known_.count(std::string(k.str()))) continue;
    std::string list;
    for (const std::string& a : known_) list += (list.empty() ? "" : ", ") + a;
    // A key added by --set has no source of its own; its value carries "--set KEY".
    const toml::source_region& src = k.source().path ? k.source() : v.source();
    throw CaseError(where(src) + ": key '" + key_path(std::string(k.str())) + "': unknown key; allowed here: " +
                    (list.empty() ? "none" : list));
  }
}

void apply_override(toml::table& document, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw CaseError("--set " + assignment + ": expected KEY.PATH=VALUE, e.g. --set stages.0.max_time=0.5");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const std::string source = "--set " + key;
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text, source);
  } catch (const toml::parse_error&) {
    std::string escaped;
    for (char c : text) {
      if (c == '"' || c == '\\') escaped += '\\';
      escaped += c;
    }
    try {
      parsed = toml::parse("v = \"" + escaped + "\"", source);
    } catch (const toml::parse_error& e) {
      throw CaseError(source + ": cannot read the value '" + text + "': " + std::string(e.description()));
    }
  }
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  toml::node* cursor = &document;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    const std::string& part = parts[k];
    if (toml::table* t = cursor->as_table()) {
      if (!t->contains(part)) t->insert(part, toml::table{});
      cursor = t->get(part);
    } else if (toml::array* a = cursor->as_array()) {
      std::size_t index = 0;
      try {
        index = std::stoul(part);
      } catch (...) {
        throw CaseError(source + ": '" + part + "' indexes an array of tables and must be a number");
      }
      if (index >= a->size())
        throw CaseError(source + ": index " + part + " is past the end (the array has " + std::to_string(a->size()) +
                        " entries)");
      cursor = a->get(index);
    } else {
      throw CaseError(source + ": '" + part + "' is not a table, cannot set a key inside it");
    }
  }
  toml::table* target = cursor->as_table();
  if (!target) throw CaseError(source + ": the parent of '" + parts.back() + "' is not a table");
  // The parsed value keeps "--set KEY" as its source, so errors about it name the option.
  target->insert_or_assign(parts.back(), std::move(*parsed.get("v")));
}

}  // namespace tpd::io
