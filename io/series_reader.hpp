// Reads a CSV written by SeriesWriter (or any CSV with one header row of names and numeric rows):
// columns by name, where a name matches either the whole header ("phi [-]") or the part before its
// unit ("phi"). Empty or non-numeric cells read as NaN.
#pragma once
#include <string>
#include <vector>

namespace tpd::io {

struct SeriesTable {
  std::string path;
  std::vector<std::string> names;            // header, in file order
  std::vector<std::vector<double>> columns;  // columns[c][row]
  // The column called `name`; throws CaseError naming the file, the column and the ones there are.
  const std::vector<double>& column(const std::string& name) const;
  bool has(const std::string& name) const;
};

SeriesTable read_series(const std::string& path);  // throws CaseError if unreadable

}  // namespace tpd::io
