// CSV with full precision (17 significant digits).
#include "io/series_writer.hpp"

#include <filesystem>
#include <stdexcept>

#include "io/write_error.hpp"

namespace tpd::io {

SeriesWriter::SeriesWriter(const std::string& path, const std::vector<std::string>& columns)
    : out_(path), path_(path), columns_(columns.size()) {
  if (!out_) throw WriteError("cannot write " + path);
  out_.precision(17);
  for (std::size_t k = 0; k < columns.size(); ++k) out_ << (k ? "," : "") << columns[k];
  out_ << '\n' << std::flush;
  if (!out_) throw WriteError("cannot write " + path + " (is the disk full?)");
}

SeriesWriter::SeriesWriter(const std::string& path, const std::vector<std::string>& columns, std::size_t keep_rows)
    : path_(path), columns_(columns.size()), rows_(keep_rows) {
  std::vector<std::string> lines;
  {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path + " to go on with it");
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  std::string header;
  for (std::size_t k = 0; k < columns.size(); ++k) header += (k ? "," : "") + columns[k];
  if (lines.empty() || lines.front() != header) throw std::runtime_error(path + ": its columns are not this run's");
  if (lines.size() < keep_rows + 1)
    throw std::runtime_error(path + " has " + std::to_string(lines.size() - 1) + " rows, the checkpoint needs " +
                             std::to_string(keep_rows));
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    for (std::size_t k = 0; k <= keep_rows; ++k) out << lines[k] << '\n';
    if (!out) {
      out.close();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw WriteError("cannot write " + tmp + " (is the disk full?)");
    }
  }
  std::filesystem::rename(tmp, path);
  out_.open(path, std::ios::app);
  if (!out_) throw WriteError("cannot write " + path);
  out_.precision(17);
}

void SeriesWriter::write(const std::vector<double>& row) {
  if (row.size() != columns_) throw std::logic_error("series row has the wrong number of columns");
  for (std::size_t k = 0; k < row.size(); ++k) out_ << (k ? "," : "") << row[k];
  out_ << '\n' << std::flush;
  if (!out_) throw WriteError("cannot write " + path_ + " (is the disk full?)");
  ++rows_;
}

}  // namespace tpd::io
