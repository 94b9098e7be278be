// The two pages of `tethersim view` and what they share: the inlined
// libraries, the embedded templates, and their filling.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tethersim {

// Bad input to `view` (a missing file or library): exit status 2.
class ViewError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The JavaScript libraries inlined into the pages, read from js_root.
struct PageLibraries {
  std::string three;            // three/three.min.js (r111)
  std::string orbit_controls;   // three/examples/js/controls/OrbitControls.js
  std::string dygraph;          // dygraphs/dygraph.min.js
  std::string dygraph_css;      // dygraphs/dygraph.min.css
};
PageLibraries LoadPageLibraries(const std::string& js_root);

// An embedded file of viewer/ with each @@NAME@@ replaced by its value (only
// in the template: the values are inserted as they are).
std::string FillTemplate(const std::string& viewer_file, const std::vector<std::pair<std::string, std::string>>& values);
// An embedded file of viewer/ as it is.
std::string_view ViewerFile(const std::string& viewer_file);
std::string HtmlEscape(const std::string& s);
// Whether p exists; false too where the file system cannot say (a name too
// long, a folder that may not be read, a loop of links).
bool Exists(const std::filesystem::path& p);
// JSON text made safe inside a <script> element (every '<' written as \u003c).
std::string ScriptSafe(const std::string& json);

// The replay page of a run folder (timeseries.csv or .partial.csv, or their
// .csv.gz, scene.json, summary.json, and tether_links.csv when present); a
// ViewError for a run that kept no time series.
std::string ReplayPage(const std::filesystem::path& run_dir, const PageLibraries& libs, double frame_rate_hz);

// A sweep folder's results.csv (and plan.json, when there, for the name, the
// base scenario and the fixed overrides).
struct SweepTable {
  std::string name;                                 // the sweep's name, else the folder's
  std::string scenario;                             // the base scenario file
  std::vector<std::string> fixed;                   // the sweep's fixed overrides
  std::vector<std::string> columns;                 // results.csv's header after run_id
  std::vector<std::string> parameters;              // the varied keys among them
  std::vector<std::string> ids;                     // run_id per row, each run_<digits>, no two alike
  std::vector<int> lines;                           // the line of results.csv each row starts on
  std::vector<std::vector<std::string>> cells;      // the rest of each row
};
SweepTable ReadSweepTable(const std::filesystem::path& sweep_dir);
// results.csv's text alone (`file` names it in errors): the columns, the
// rows, each run id checked.
SweepTable ParseSweepTable(const std::string& text, const std::string& file);
// The index page; replay_links[k] is the replay of the k-th row relative to
// the folder ("" for a run without data).
std::string SweepIndexPage(const SweepTable& table, const std::vector<std::string>& replay_links);

}  // namespace tethersim
