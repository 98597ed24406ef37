// series.csv: one row per sample, a header naming every column with its unit ("time [s]"), flushed
// after each row so an interrupted run keeps what it has.
#pragma once
#include <fstream>
#include <string>
#include <vector>

namespace tpd::io {

class SeriesWriter {
 public:
  SeriesWriter(const std::string& path, const std::vector<std::string>& columns);
  // Goes on with an existing file (a resumed run): keeps its header, which must name these columns, and
  // its first keep_rows rows; later rows (written after the checkpoint) are dropped.
  SeriesWriter(const std::string& path, const std::vector<std::string>& columns, std::size_t keep_rows);
  void write(const std::vector<double>& row);
  std::size_t rows() const { return rows_; }

 private:
  std::ofstream out_;
  std::string path_;
  std::size_t columns_;
  std::size_t rows_ = 0;
};

}  // namespace tpd::io
