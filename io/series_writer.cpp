// CSV with full precision (17 significant digits).
#include "io/series_writer.hpp"

#include <stdexcept>

namespace tpd::io {

SeriesWriter::SeriesWriter(const std::string& path, const std::vector<std::string>& columns)
    : out_(path), columns_(columns.size()) {
  if (!out_) throw std::runtime_error("cannot write " + path);
  out_.precision(17);
  for (std::size_t k = 0; k < columns.size(); ++k) out_ << (k ? "," : "") << columns[k];
  out_ << '\n' << std::flush;
}

void SeriesWriter::write(const std::vector<double>& row) {
  if (row.size() != columns_) throw std::logic_error("series row has the wrong number of columns");
  for (std::size_t k = 0; k < row.size(); ++k) out_ << (k ? "," : "") << row[k];
  out_ << '\n' << std::flush;
  ++rows_;
}

}  // namespace tpd::io
