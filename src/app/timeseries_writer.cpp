#include "tethersim/app/timeseries_writer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace tethersim {

TimeseriesWriter::TimeseriesWriter(const std::string& final_path, const std::vector<std::string>& columns, bool gzip)
    : file_(final_path, gzip), width_(columns.size()) {
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  header += '\n';
  file_.Write(header);
}

void TimeseriesWriter::Row(const std::vector<double>& values) {
  if (values.size() != width_) throw std::logic_error("timeseries row has the wrong width");
  line_.clear();
  char buf[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i] == 0.0 ? 0.0 : values[i];  // no "-0"
    const int n = std::snprintf(buf, sizeof buf, "%.9g", v);
    if (i) line_ += ',';
    line_.append(buf, static_cast<std::size_t>(n));
  }
  line_ += '\n';
  file_.Write(line_);
  ++rows_;
}

}  // namespace tethersim
