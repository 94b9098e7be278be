// The replay page of one run: the run's rows decimated to the page's frame
// rate, packed as base64 little-endian Float32Arrays, with scene.json and
// summary.json, into viewer/replay.html.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>

#include "view_pages.h"

namespace tethersim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

struct Table {
  std::vector<std::string> columns;
  std::vector<float> values;   // row-major
  std::size_t rows = 0;
};

Table ReadNumericCsv(const fs::path& p) {
  const std::string text = ReadText(p);
  Table t;
  std::size_t eol = text.find('\n');
  if (eol == std::string::npos) throw ViewError(p.string() + ": no header line");
  {
    std::size_t a = 0;
    const std::string head = text.substr(0, eol);
    while (true) {
      const std::size_t c = head.find(',', a);
      t.columns.push_back(head.substr(a, c == std::string::npos ? std::string::npos : c - a));
      if (c == std::string::npos) break;
      a = c + 1;
    }
  }
  const std::size_t n = t.columns.size();
  const char* s = text.c_str() + eol + 1;
  const char* end = text.c_str() + text.size();
  int line = 2;
  while (s < end && *s) {
    for (std::size_t k = 0; k < n; ++k) {
      char* next = nullptr;
      const double v = std::strtod(s, &next);
      const char want = k + 1 < n ? ',' : '\n';
      if (next == s || (*next != want && !(k + 1 == n && next == end)))
        throw ViewError(p.string() + ":" + std::to_string(line) + ": expected " + std::to_string(n) + " numbers");
      t.values.push_back(static_cast<float>(v));
      s = next + 1;
    }
    ++t.rows;
    ++line;
  }
  if (t.rows == 0) throw ViewError(p.string() + ": no rows");
  return t;
}

// Rows 0, k, 2k, ... and always the last.
std::vector<std::size_t> Decimate(std::size_t rows, std::size_t every) {
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < rows; i += every) keep.push_back(i);
  if (keep.back() != rows - 1) keep.push_back(rows - 1);
  return keep;
}

std::string Pack(const Table& t, const std::vector<std::size_t>& keep) {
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

fs::path Either(const fs::path& dir, const char* whole, const char* partial) {
  return fs::exists(dir / whole) ? dir / whole : dir / partial;
}

}  // namespace

std::string ReplayPage(const fs::path& dir, const PageLibraries& libs, double frame_rate_hz) {
  if (!fs::exists(dir / "scene.json"))
    throw ViewError((dir / "scene.json").string() + ": missing; run the scenario again with this tethersim");
  const Json scene = Json::parse(ReadText(dir / "scene.json"));
  const Json summary = Json::parse(ReadText(dir / "summary.json"));
  const Table series = ReadNumericCsv(Either(dir, "timeseries.csv", "timeseries.partial.csv"));
  if (series.columns.empty() || series.columns.front() != "time_s")
    throw ViewError((dir / "timeseries.csv").string() + ": the first column is not time_s");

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
  data["complete"] = summary.value("complete", false);
  data["failure"] = summary.contains("failure") ? summary["failure"].value("message", "") : "";
  data["source_rate_hz"] = source_rate_hz;
  data["frame_rate_hz"] = source_rate_hz / static_cast<double>(every);
  data["frames"] = keep.size();
  data["columns"] = series.columns;
  data["series"] = Pack(series, keep);
  const fs::path links_csv = Either(dir, "tether_links.csv", "tether_links.partial.csv");
  if (fs::exists(links_csv)) {
    const Table links = ReadNumericCsv(links_csv);
    if (links.rows != series.rows)
      throw ViewError(links_csv.string() + ": " + std::to_string(links.rows) + " rows, the time series has " +
                      std::to_string(series.rows));
    data["link_columns"] = links.columns;
    data["links"] = Pack(links, keep);
  } else {
    data["link_columns"] = nullptr;
    data["links"] = nullptr;
  }
  return FillTemplate("viewer/replay.html", {{"TITLE", HtmlEscape(scene.value("scenario", ""))},
                                             {"DYGRAPH_CSS", libs.dygraph_css},
                                             {"THREE", libs.three},
                                             {"ORBIT_CONTROLS", libs.orbit_controls},
                                             {"DYGRAPH", libs.dygraph},
                                             {"DATA", ScriptSafe(data.dump())},
                                             {"REPLAY", std::string(ViewerFile("viewer/replay.js"))}});
}

}  // namespace tethersim
