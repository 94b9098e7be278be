#include "tethersim/app/view_command.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

#include "run_folder_input.h"
#include "tethersim/app/atomic_file.h"
#include "tethersim/app/output_path.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/input_file.h"
#include "view_pages.h"

namespace tethersim {

const std::map<std::string, std::string_view>& ViewerFiles();   // generated from viewer/

namespace {
namespace fs = std::filesystem;

// The filesystem's answer without its exceptions (a name too long, a folder
// that may not be read): false.
bool IsFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

std::string Library(const std::string& js_root, const std::string& rel, const char* package) {
  const fs::path p = fs::path(js_root) / rel;
  if (!Exists(p)) throw ViewError(p.string() + ": missing; install Debian's " + package + " (bash scripts/setup.sh does)");
  std::string text = ReadInputFile(p.string(), std::string("a JavaScript library of ") + package, kMaxTableBytes);
  // A source map named by the file is not shipped beside the inlined copy.
  const std::size_t map = text.rfind("//# sourceMappingURL=");
  if (map != std::string::npos) text.erase(map);
  const std::size_t css_map = text.rfind("/*# sourceMappingURL=");
  if (css_map != std::string::npos) text.erase(css_map);
  return text;
}

// A page `view` writes: refused before any work if a folder is in its place.
void CheckPagePath(const fs::path& page) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(page, ec)))
    throw InputError(Origin{page.string(), 0, 0}, "", "is a folder; view writes a page here");
}

int WriteSweep(const fs::path& dir, const PageLibraries& libs, double rate_hz) {
  const SweepTable table = ReadSweepTable(dir);
  std::vector<std::string> links;
  int written = 0;
  std::vector<fs::path> runs;
  for (std::size_t k = 0; k < table.ids.size(); ++k) {
    runs.push_back(InsideFolder(dir, dir / "runs" / table.ids[k]));
    CheckPagePath(runs.back() / "replay.html");
  }
  CheckPagePath(dir / "index.html");
  std::vector<bool> data;
  for (const fs::path& run : runs)
    data.push_back(Exists(run / "scene.json") && Exists(run / "summary.json") &&
                   !FindRunTable(run, "timeseries").empty());
  // Every run's files are read and checked before the first page is written,
  // so that a damaged run leaves no pages behind (the pages are rebuilt below
  // rather than held: a sweep's pages together can exceed memory).
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (data[k]) ReplayPage(runs[k], libs, rate_hz);
  if (!IsFolder(dir / "runs")) spdlog::info("{}: no runs/ folder (a merged sweep): the index has no replays", dir.string());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (!data[k]) {
      links.emplace_back();
      continue;
    }
    WriteFileAtomic((runs[k] / "replay.html").string(), ReplayPage(runs[k], libs, rate_hz));
    links.push_back("runs/" + table.ids[k] + "/replay.html");
    ++written;
  }
  const fs::path index = dir / "index.html";
  WriteFileAtomic(index.string(), SweepIndexPage(table, links));
  spdlog::info("{}: {} runs, {} replays", index.string(), table.ids.size(), written);
  return 0;
}

}  // namespace

PageLibraries LoadPageLibraries(const std::string& js_root) {
  return {Library(js_root, "three/three.min.js", "libjs-three"),
          Library(js_root, "three/examples/js/controls/OrbitControls.js", "libjs-three"),
          Library(js_root, "dygraphs/dygraph.min.js", "libjs-dygraphs"),
          Library(js_root, "dygraphs/dygraph.min.css", "libjs-dygraphs")};
}

void CheckFrameRate(double frame_rate_hz) {
  if (!(std::isfinite(frame_rate_hz) && frame_rate_hz > 0 && frame_rate_hz <= kMaxFrameRateHz))
    throw InputError(Origin{"--frame-rate", 0, 0}, "",
                     "must be a number above 0 and at most " + std::to_string(static_cast<int>(kMaxFrameRateHz)));
}

void CheckCanView(const std::string& js_root, const std::string& run_dir) {
  try {
    LoadPageLibraries(js_root);
  } catch (const ViewError& e) {
    throw InputError(Origin{"--view", 0, 0}, "", e.what());
  }
  CheckPagePath(fs::path(run_dir) / "replay.html");
}

bool Exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

std::string_view ViewerFile(const std::string& viewer_file) { return ViewerFiles().at(viewer_file); }

std::string FillTemplate(const std::string& viewer_file, const std::vector<std::pair<std::string, std::string>>& values) {
  const std::string_view t = ViewerFile(viewer_file);
  std::string out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t a = t.find("@@", pos);
    if (a == std::string_view::npos) break;
    const std::size_t b = t.find("@@", a + 2);
    if (b == std::string_view::npos) break;
    const std::string_view name = t.substr(a + 2, b - a - 2);
    out.append(t.substr(pos, a - pos));
    bool found = false;
    for (const auto& [k, v] : values) {
      if (k == name) {
        out += v;
        found = true;
        break;
      }
    }
    if (!found) throw std::logic_error(viewer_file + ": no value for @@" + std::string(name) + "@@");
    pos = b + 2;
  }
  out.append(t.substr(pos));
  return out;
}

std::string HtmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string ScriptSafe(const std::string& json) {
  // '<' occurs in JSON text only inside strings, where \u003c is the same
  // character: no "</script>", "<!--" or "<script" can end or confuse the element.
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

int ViewCommand(const ViewOptions& opt) {
  const fs::path dir(opt.dir);
  try {
    if (!IsFolder(dir)) throw ViewError(opt.dir + ": no such folder");
    // A sweep folder: results.csv, with runs/ (a sweep's or shard's) or without
    // (a merged folder: an index with no replays).
    const bool sweep = Exists(dir / "results.csv");
    const bool run = Exists(dir / "summary.json");
    if (!sweep && !run && Exists(dir / "plan.json"))
      throw ViewError(opt.dir + ": a sweep folder without results.csv (the sweep was stopped): run the sweep again to "
                                "finish it, then view it");
    if (!sweep && !run)
      throw ViewError(opt.dir + ": neither a run folder (summary.json) nor a sweep folder (results.csv)");
    CheckFrameRate(opt.frame_rate_hz);
    const PageLibraries libs = LoadPageLibraries(opt.js_root);
    if (sweep) return WriteSweep(dir, libs, opt.frame_rate_hz);
    const fs::path page = dir / "replay.html";
    CheckPagePath(page);
    WriteFileAtomic(page.string(), ReplayPage(dir, libs, opt.frame_rate_hz));
    spdlog::info("{}", page.string());
    return 0;
  } catch (const ViewError& e) {
    std::fprintf(stderr, "tethersim: view: %s\n", ShowValue(e.what(), 800).c_str());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "tethersim: view: %s\n", ShowValue(e.what(), 800).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tethersim: view: %s\n", ShowValue(e.what(), 800).c_str());
    return 1;
  }
}

}  // namespace tethersim
