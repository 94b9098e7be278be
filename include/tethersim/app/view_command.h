// `tethersim view DIR`: a run folder gets DIR/replay.html, a sweep folder
// (results.csv and runs/) gets DIR/index.html and a replay per run with data.
// The pages are self-contained: three.js and dygraphs are inlined from
// Debian's libjs-three and libjs-dygraphs.
#pragma once

#include <string>

namespace tethersim {

// The highest --frame-rate: a page keeps at most this many frames per
// simulated second (a run writes output.rate_hz rows per second).
constexpr double kMaxFrameRateHz = 1000;

struct ViewOptions {
  std::string dir;
  double frame_rate_hz = 25.0;                 // frames kept in the page (the run's rows, decimated)
  std::string js_root = "/usr/share/javascript";  // where the Debian JavaScript packages install
};

// Exit status: 0 written, 2 bad input (no such run or sweep, a library missing), 1 I/O.
int ViewCommand(const ViewOptions& opt);

// Throws InputError unless frame_rate_hz is finite, above 0 and at most
// kMaxFrameRateHz (--frame-rate).
void CheckFrameRate(double frame_rate_hz);

// Throws InputError if the viewer's JavaScript libraries are not under
// js_root or a folder stands where run_dir's replay.html goes: what `run
// --view` checks before it runs.
void CheckCanView(const std::string& js_root, const std::string& run_dir);

}  // namespace tethersim
