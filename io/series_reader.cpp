// CSV reader for series.csv and friends; see series_reader.hpp.
#include "io/series_reader.hpp"

#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/case_error.hpp"

namespace tpd::io {
namespace {

std::vector<std::string> split(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();  // a file with Windows line ends
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

bool matches(const std::string& header, const std::string& name) {
  if (header == name) return true;
  const auto bracket = header.find(" [");
  return bracket != std::string::npos && header.compare(0, bracket, name) == 0 && bracket == name.size();
}

}  // namespace

bool SeriesTable::has(const std::string& name) const {
  for (const std::string& n : names)
    if (matches(n, name)) return true;
  return false;
}

const std::vector<double>& SeriesTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (matches(names[c], name)) return columns[c];
  std::string there;
  for (const std::string& n : names) there += (there.empty() ? "" : ", ") + n;
  throw CaseError(path + ": no column '" + name + "'; the columns are: " + there);
}

SeriesTable read_series(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CaseError(path + ": cannot open the file");
  SeriesTable t;
  t.path = path;
  std::string line;
  if (!std::getline(in, line)) throw CaseError(path + ":1: empty file; expected a header row of column names");
  t.names = split(line);
  t.columns.resize(t.names.size());
  for (long row = 2; std::getline(in, line); ++row) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != t.names.size())
      throw CaseError(path + ":" + std::to_string(row) + ": " + std::to_string(cells.size()) + " cells, the header has " +
                      std::to_string(t.names.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      t.columns[c].push_back(end != cells[c].c_str() ? v : std::numeric_limits<double>::quiet_NaN());
    }
  }
  return t;
}

}  // namespace tpd::io
