// The replay page of one run: the run's rows decimated to the page's frame
// rate, packed as base64 little-endian Float32Arrays, with scene.json and
// summary.json, into viewer/replay.html.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include "run_folder_input.h"
#include "tethersim/scenario/input_file.h"
#include "view_pages.h"

namespace tethersim {
namespace {

namespace fs = std::filesystem;

// Rows 0, k, 2k, ... and always the last.
std::vector<std::size_t> Decimate(std::size_t rows, std::size_t every) {
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < rows; i += every) keep.push_back(i);
  if (keep.back() != rows - 1) keep.push_back(rows - 1);
  return keep;
}

std::string Pack(const NumericTable& t, const std::vector<std::size_t>& keep) {
  const std::size_t n = t.columns.size();
  std::vector<float> out;
  out.reserve(keep.size() * n);
  for (std::size_t r : keep) out.insert(out.end(), t.values.begin() + static_cast<long>(r * n),
                                        t.values.begin() + static_cast<long>((r + 1) * n));
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = reinterpret_cast<const unsigned char*>(out.data());   // little-endian, as the browser reads it
  const std::size_t len = out.size() * sizeof(float);
  std::string s;
  s.reserve((len + 2) / 3 * 4);
  for (std::size_t i = 0; i < len; i += 3) {
    const unsigned v = (b[i] << 16) | (i + 1 < len ? b[i + 1] << 8 : 0) | (i + 2 < len ? b[i + 2] : 0);
    s += kAlphabet[(v >> 18) & 63];
    s += kAlphabet[(v >> 12) & 63];
    s += i + 1 < len ? kAlphabet[(v >> 6) & 63] : '=';
    s += i + 2 < len ? kAlphabet[v & 63] : '=';
  }
  return s;
}

}  // namespace

std::string ReplayPage(const fs::path& dir, const PageLibraries& libs, double frame_rate_hz) {
  const fs::path scene_file = dir / "scene.json", summary_file = dir / "summary.json";
  if (!Exists(scene_file)) throw ViewError(scene_file.string() + ": missing; run the scenario again with this tethersim");
  const Json scene = ParseJson(ReadInputFile(scene_file.string(), "a run's scene.json"), scene_file.string());
  CheckSceneJson(JsonIn(scene, scene_file.string()));
  const Json summary = ParseJson(ReadInputFile(summary_file.string(), "a run's summary.json"), summary_file.string());
  CheckRunSummary(JsonIn(summary, summary_file.string()));
  const fs::path series_file = FindRunTable(dir, "timeseries");
  if (series_file.empty())
    throw ViewError(dir.string() + ": no timeseries.csv, .csv.gz or .partial.csv: nothing to replay (a run with "
                                   "output.timeseries: false keeps its summary only)");
  const NumericTable series = ParseNumericCsv(ReadRunTable(series_file.string(), "a run's time series"), series_file.string());
  CheckTimeSeries(series, JsonIn(scene, scene_file.string()), series_file.string());

  double source_rate_hz = scene["output"]["rate_hz"].get<double>();
  if (series.rows > 1) {
    const double span = series.values[(series.rows - 1) * series.columns.size()] - series.values[0];
    if (span > 0) source_rate_hz = static_cast<double>(series.rows - 1) / span;
  }
  const std::size_t every = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(source_rate_hz / frame_rate_hz)));
  const std::vector<std::size_t> keep = Decimate(series.rows, every);

  Json data;
  data["scene"] = scene;
  data["summary"] = summary;
  data["complete"] = summary.at("complete").get<bool>();
  data["failure"] = summary.at("complete").get<bool>() ? "" : summary.at("failure").at("message").get<std::string>();
  data["source_rate_hz"] = source_rate_hz;
  data["frame_rate_hz"] = source_rate_hz / static_cast<double>(every);
  data["frames"] = keep.size();
  data["columns"] = series.columns;
  data["series"] = Pack(series, keep);
  const fs::path links_csv = FindRunTable(dir, "tether_links");
  if (!links_csv.empty()) {
    const NumericTable links = ParseNumericCsv(ReadRunTable(links_csv.string(), "a run's link positions"), links_csv.string());
    CheckLinkTable(links, series, JsonIn(scene, scene_file.string()), links_csv.string());
    data["link_columns"] = links.columns;
    data["links"] = Pack(links, keep);
  } else {
    data["link_columns"] = nullptr;
    data["links"] = nullptr;
  }
  return FillTemplate("viewer/replay.html", {{"TITLE", HtmlEscape(scene.at("scenario").get<std::string>())},
                                             {"DYGRAPH_CSS", libs.dygraph_css},
                                             {"THREE", libs.three},
                                             {"ORBIT_CONTROLS", libs.orbit_controls},
                                             {"DYGRAPH", libs.dygraph},
                                             {"DATA", ScriptSafe(data.dump(-1, ' ', false, Json::error_handler_t::replace))},
                                             {"REPLAY", std::string(ViewerFile("viewer/replay.js"))}});
}

}  // namespace tethersim
