#include "tethersim/app/output_estimate.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tethersim/app/output_columns.h"

namespace tethersim {
namespace {

// Measured with scripts/measure_output.py (5 s of each of the 53 shipped
// scenarios that run as they are, with output.tether_links on, at commit
// a81d497 + this change): the mean bytes of a data cell with its ',' or '\n'
// ("%.9g" of the value) over all their rows, and the gzip ratio (compressed
// over plain bytes of the whole files, zlib 1.2.13 at kGzipLevel).
constexpr double kTimeseriesBytesPerCell = 11.85;   // over 1.62 million cells
// A long run that settles compresses better: the 200 s run of
// scenarios/paper/rotate_translate_05_torque.yaml, 13.2 MB plain, gives
// 0.304 (this estimate 26 % high; the plain estimate 3.3 % low).
constexpr double kTimeseriesGzipRatio = 0.3975;
constexpr double kLinkBytesPerCell = 12.89;         // over 4.35 million cells
constexpr double kLinkGzipRatio = 0.4086;
// summary.json, scene.json and resolved_scenario.yaml together: a least-squares
// fit over the same runs (within -11 % .. +7 % of each).
constexpr double kOtherBytes = 8206;
constexpr double kOtherBytesPerTether = 1502;
constexpr double kOtherBytesPerRobot = 425;
constexpr double kOtherBytesWithControl = 4623;
// A cylinder's prism in scene.json, per side (block.cylinder_sides): measured
// on scenarios/shapes/cylinder_roll_velocity.yaml, scene.json 9,971, 34,565
// and 134,161 bytes at 16, 64 and 256 sides, 512-519 bytes a side.
constexpr double kOtherBytesPerCylinderSide = 516;

double TableBytes(const std::vector<std::string>& columns, long rows, double bytes_per_cell, double gzip_ratio,
                  bool compress) {
  double header = 0;
  for (const std::string& c : columns) header += static_cast<double>(c.size()) + 1;   // the name and its ',' or '\n'
  const double plain = header + static_cast<double>(rows) * static_cast<double>(columns.size()) * bytes_per_cell;
  return compress ? plain * gzip_ratio : plain;
}

}  // namespace

OutputEstimate EstimateRunOutput(const Scenario& s) {
  OutputEstimate e;
  const long rows = OutputRows(s);
  const bool gz = s.output.compress;
  if (s.output.timeseries)
    e.timeseries_bytes = TableBytes(TimeseriesColumns(s), rows, kTimeseriesBytesPerCell, kTimeseriesGzipRatio, gz);
  if (s.output.tether_links) e.links_bytes = TableBytes(LinkColumns(s), rows, kLinkBytesPerCell, kLinkGzipRatio, gz);
  e.other_bytes = kOtherBytes + kOtherBytesPerTether * static_cast<double>(s.tethers.size()) +
                  kOtherBytesPerRobot * static_cast<double>(s.robots.size()) +
                  (s.control.enabled ? kOtherBytesWithControl : 0.0) +
                  (s.block.shape == ObjectShape::kCylinder ? kOtherBytesPerCylinderSide * s.block.cylinder_sides : 0.0);
  if (s.block.shape == ObjectShape::kMesh) {
    std::error_code ec;
    const std::uintmax_t mesh = std::filesystem::file_size(s.block.mesh_file, ec);
    if (!ec) e.other_bytes += static_cast<double>(mesh);   // the copy in the folder
  }
  return e;
}

}  // namespace tethersim
