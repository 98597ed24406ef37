// A table's columns declared once, each as {name, unit, value}: a file's header ("name [unit]") and its
// rows come from the same list, so they cannot drift apart. series.csv and analysis.csv read doubles
// from a sample; `tpd study` reads cells (numbers, counts, texts) from a run's row for its three formats.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace tpd::app {

template <class Source, class Value = double>
struct Column {
  std::string name;  // e.g. "mean_force"
  std::string unit;  // e.g. "N", "-"; empty: the header is the name alone
  std::function<Value(const Source&)> value;

  std::string header() const { return unit.empty() ? name : name + " [" + unit + "]"; }
};

template <class Source, class Value = double>
class ColumnTable {
 public:
  using Reader = std::function<Value(const Source&)>;

  void add(std::string name, std::string unit, Reader value) {
    columns_.push_back({std::move(name), std::move(unit), std::move(value)});
  }
  // Another table's columns, each reading its own source that `part` takes out of this table's source.
  template <class Part, class Get>
  void append(const ColumnTable<Part, Value>& other, Get part) {
    for (const auto& c : other.columns())
      add(c.name, c.unit, [read = c.value, part](const Source& s) { return read(part(s)); });
  }

  const std::vector<Column<Source, Value>>& columns() const { return columns_; }
  std::vector<std::string> headers() const {
    std::vector<std::string> h;
    for (const auto& c : columns_) h.push_back(c.header());
    return h;
  }
  // Into a buffer the caller keeps (one row per sample).
  void row(const Source& s, std::vector<Value>& out) const {
    out.clear();
    for (const auto& c : columns_) out.push_back(c.value(s));
  }
  std::vector<Value> row(const Source& s) const {
    std::vector<Value> out;
    row(s, out);
    return out;
  }

 private:
  std::vector<Column<Source, Value>> columns_;
};

}  // namespace tpd::app
