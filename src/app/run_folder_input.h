// Readers of the files in a run folder that `view` and `sweep-merge` take as
// input (summary.json, scene.json, timeseries.csv, tether_links.csv, or
// their .csv.gz): each
// checks the file against the shape tethersim writes and throws InputError
// naming the file and the key, or the CSV line and column.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include "json_input.h"

namespace tethersim {

// CSV tables larger than this are refused, a .csv.gz one when it
// decompresses to more (a 200 s run at the default rate writes about 13 MB;
// the page holds every kept frame in memory).
constexpr std::size_t kMaxTableBytes = std::size_t{1} << 30;

// A run folder's table `stem` ("timeseries", "tether_links"): the first of
// stem.csv, stem.csv.gz, stem.partial.csv, stem.partial.csv.gz that exists,
// or an empty path if none does (a run with output.timeseries false).
std::filesystem::path FindRunTable(const std::filesystem::path& dir, const std::string& stem);

// A table's text: the file's bytes, decompressed when its name ends in .gz;
// at most kMaxTableBytes either way. InputError naming the file otherwise.
std::string ReadRunTable(const std::string& path, const std::string& what);


// The keys of summary.json that sweep-merge and the replay page read: types
// and ranges as RunSummaryJson writes them.
void CheckRunSummary(const JsonIn& summary);

// scene.json: every key the replay page reads, with its type, range and
// cross-references (a robot index within robots, triangle indices within
// their part's vertices, names by the scenario name rule).
void CheckSceneJson(const JsonIn& scene);

// A CSV table of numbers with a header line, as the run writes it: a UTF-8
// header of distinct names, every cell a finite number or nan (a value the
// run did not have: a command column of the other kind), every row as wide
// as the header, at least one row.
struct NumericTable {
  std::vector<std::string> columns;
  std::vector<float> values;      // row-major
  std::vector<double> first;      // the first column's values at full precision
  std::size_t rows = 0;
  std::unordered_map<std::string, std::size_t> index;   // column name to position
  bool Has(const std::string& column) const { return index.count(column) > 0; }
};
NumericTable ParseNumericCsv(const std::string& text, const std::string& file);

// The time series' columns the page draws from, for the scene, present and
// finite in every row: time_s first and increasing, the block's position and
// attitude, each robot's x, y and heading, and with links each tether's link
// points.
void CheckTimeSeries(const NumericTable& series, const JsonIn& scene, const std::string& file);
void CheckLinkTable(const NumericTable& links, const NumericTable& series, const JsonIn& scene, const std::string& file);

}  // namespace tethersim
