// CSV tables with a header of unit-named columns and rows of numbers printed
// the same way on every run ("%.9g"), into an AtomicFile (gzip-compressed
// with gzip: the same bytes inside).
#pragma once

#include <string>
#include <vector>

#include "tethersim/app/atomic_file.h"

namespace tethersim {

class TimeseriesWriter {
 public:
  TimeseriesWriter(const std::string& final_path, const std::vector<std::string>& columns, bool gzip = false);
  void Row(const std::vector<double>& values);
  long rows() const { return rows_; }
  void Commit() { file_.Commit(); }
  void CommitAs(const std::string& path) { file_.CommitAs(path); }
  AtomicFile& file() { return file_; }

 private:
  AtomicFile file_;
  std::size_t width_;
  long rows_ = 0;
  std::string line_;
};

}  // namespace tethersim
