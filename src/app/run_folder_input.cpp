#include "run_folder_input.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>

#include "tethersim/app/gzip.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/input_file.h"
#include "tethersim/scenario/name_rule.h"
#include "tethersim/scenario/schema.h"

namespace tethersim {
namespace {

void Vec(const JsonIn& v, std::size_t n) {
  if (v.Size() != n) v.Fail("must be a list of " + std::to_string(n) + " numbers");
  for (std::size_t i = 0; i < n; ++i) v.At(i).Number();
}

double Positive(const JsonIn& v) {
  const double x = v.Number();
  if (!(x > 0)) v.Fail("must be > 0");
  return x;
}

void NonNegative(const JsonIn& v) {
  if (v.Number() < 0) v.Fail("must be 0 or more");
}

std::string OneOf(const JsonIn& v, const std::set<std::string>& choices) {
  const std::string s = v.String();
  if (!choices.count(s)) {
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
    v.Fail("must be one of " + list + " (got '" + ShowValue(s, 40) + "')");
  }
  return s;
}

std::string Name(const JsonIn& v) {
  const std::string s = v.String();
  if (const std::string why = NameProblem(s); !why.empty()) v.Fail(why);
  return s;
}

void Pose(const JsonIn& p) {
  Vec(p.At("p_m"), 3);
  Vec(p.At("q_wxyz"), 4);
  double n = 0;
  for (std::size_t i = 0; i < 4; ++i) n += p.At("q_wxyz").At(i).Number() * p.At("q_wxyz").At(i).Number();
  if (std::abs(n - 1) > 1e-3) p.At("q_wxyz").Fail("must be a unit quaternion");
}

void Parts(const JsonIn& parts) {
  for (std::size_t i = 0; i < parts.Size(); ++i) {
    const JsonIn part = parts.At(i);
    const JsonIn v = part.At("vertices_m"), t = part.At("triangles");
    for (std::size_t k = 0; k < v.Size(); ++k) Vec(v.At(k), 3);
    for (std::size_t k = 0; k < t.Size(); ++k) {
      if (t.At(k).Size() != 3) t.At(k).Fail("must be a list of 3 vertex indices");
      for (std::size_t c = 0; c < 3; ++c) t.At(k).At(c).Integer(0, static_cast<long long>(v.Size()) - 1);
    }
  }
}

// The most links a tether in scene.json may have: tether.links' range.
long long MaxLinks() { return static_cast<long long>(FindKey("tether.links")->max); }

[[noreturn]] void FailAt(const std::string& file, int line, int column, const std::string& problem) {
  throw InputError(Origin{file, line, column}, "", problem);
}

}  // namespace

void CheckRunSummary(const JsonIn& s) {
  s.RequireObject();
  const bool complete = s.At("complete").Bool();
  if (!complete) s.At("failure").At("message").String();
  double v = 0;
  for (const char* k : {"simulated_s", "wall_s", "real_time_factor"})
    NonNegative(s.At(k));
  const JsonIn tethers = s.At("tethers");
  for (std::size_t i = 0; i < tethers.Size(); ++i) {
    const JsonIn t = tethers.At(i);
    for (const char* k : {"max_tension_N", "max_stretch"}) t.At(k).NumberOrNull(&v);
    if (t.Has("tracking_rms_error_N")) t.At("tracking_rms_error_N").NumberOrNull(&v);
  }
  if (s.Has("control") && !s.At("control").IsNull()) {
    const JsonIn c = s.At("control");
    c.At("converged").Bool();
    for (const char* k : {"settle_time_s", "final_angle_error_rad", "final_x_error_m", "angle_overshoot_rad", "x_overshoot_m"})
      c.At(k).NumberOrNull(&v);
    c.At("infeasible_steps").Integer(0, 1LL << 53);
  }
}

void CheckSceneJson(const JsonIn& scene) {
  Name(scene.At("scenario"));
  const JsonIn block = scene.At("block");
  // Runs written before the shapes (tethersim 0.1.0 before be8c2e9) have
  // only size_m and are drawn as a box, as the page does.
  const std::string shape = block.Has("shape") ? OneOf(block.At("shape"), {"box", "cylinder", "mesh"}) : "box";
  Vec(block.At("size_m"), 3);
  for (std::size_t i = 0; i < 3; ++i) Positive(block.At("size_m").At(i));
  if (block.Has("initial")) Pose(block.At("initial"));
  if (shape == "cylinder") {
    OneOf(block.At("cylinder_axis"), {"x", "y", "z"});
    Positive(block.At("radius_m"));
  }
  if (block.Has("parts")) Parts(block.At("parts"));
  if (shape == "mesh" && block.At("parts").Size() == 0) block.At("parts").Fail("a mesh needs at least one part");

  const JsonIn robot = scene.At("robot");
  Vec(robot.At("chassis_size_m"), 3);
  for (std::size_t i = 0; i < 3; ++i) Positive(robot.At("chassis_size_m").At(i));
  Vec(robot.At("hitch_m"), 3);
  for (const char* k : {"chassis_z_m", "wheel_radius_m", "wheel_width_m", "wheelbase_m", "track_m"}) Positive(robot.At(k));

  const JsonIn robots = scene.At("robots");
  std::set<std::string> names;
  for (std::size_t i = 0; i < robots.Size(); ++i)
    if (!names.insert(Name(robots.At(i).At("name"))).second) robots.At(i).At("name").Fail("appears twice");
  const long long last_robot = static_cast<long long>(robots.Size()) - 1;

  const JsonIn tethers = scene.At("tethers");
  std::set<std::string> tether_names;
  for (std::size_t i = 0; i < tethers.Size(); ++i) {
    const JsonIn t = tethers.At(i);
    if (!tether_names.insert(Name(t.At("name"))).second) t.At("name").Fail("appears twice");
    Positive(t.At("length_m"));
    t.At("links").Integer(1, MaxLinks());
    NonNegative(t.At("radius_m"));
    Vec(t.At("block_point_m"), 3);
    const JsonIn end = t.At("end");
    const std::string type = OneOf(end.At("type"), {"robot", "fixed", "path", "force", "winch"});
    if (type == "robot") {
      Name(end.At("robot"));
      end.At("robot_index").Integer(0, last_robot);
    } else if (type == "fixed") {
      Vec(end.At("point_m"), 3);
    } else if (type == "winch") {
      Vec(end.At("point_m"), 3);
      Positive(end.At("drum_radius_m"));
      if (end.Has("robot_index")) end.At("robot_index").Integer(0, last_robot);
    } else if (type == "path") {
      const JsonIn path = end.At("path_t_s_xyz_m");
      if (path.Size() == 0) path.Fail("a path needs at least one waypoint");
      for (std::size_t k = 0; k < path.Size(); ++k) Vec(path.At(k), 4);
    }
  }
  const JsonIn output = scene.At("output");
  Positive(output.At("rate_hz"));
  output.At("tether_links").Bool();
  const JsonIn control = scene.At("control");
  if (!control.IsNull()) {
    Pose(control.At("target"));
    for (const char* k : {"target_angle_rad", "target_dx_m"}) control.At(k).Number();
    if (control.Has("max_tension_N")) control.At("max_tension_N").Number();   // written since the tension colours
    for (const char* k : {"angle_tolerance_rad", "x_tolerance_m"}) Positive(control.At(k));
    OneOf(control.At("x_reference"), {"centre", "pivot"});
  }
}

std::filesystem::path FindRunTable(const std::filesystem::path& dir, const std::string& stem) {
  for (const char* end : {".csv", ".csv.gz", ".partial.csv", ".partial.csv.gz"}) {
    const std::filesystem::path p = dir / (stem + end);
    std::error_code ec;
    if (std::filesystem::exists(p, ec)) return p;
  }
  return {};
}

std::string ReadRunTable(const std::string& path, const std::string& what) {
  return IsGzipName(path) ? ReadGzipInputFile(path, what, kMaxTableBytes) : ReadInputFile(path, what, kMaxTableBytes);
}

NumericTable ParseNumericCsv(const std::string& text, const std::string& file) {
  NumericTable t;
  const std::size_t eol = text.find('\n');
  if (eol == std::string::npos) FailAt(file, 1, 0, "no header line");
  {
    const std::string head = text.substr(0, eol);
    CheckUtf8(head, file);
    std::size_t a = 0;
    while (true) {
      const std::size_t c = head.find(',', a);
      std::string name = head.substr(a, c == std::string::npos ? std::string::npos : c - a);
      const int column = static_cast<int>(t.columns.size()) + 1;
      if (name.empty()) FailAt(file, 1, column, "an empty column name");
      if (!t.index.emplace(name, t.columns.size()).second)
        FailAt(file, 1, column, "column '" + ShowValue(name, 60) + "' appears twice");
      t.columns.push_back(std::move(name));
      if (c == std::string::npos) break;
      a = c + 1;
    }
  }
  const std::size_t n = t.columns.size();
  const char* s = text.c_str() + eol + 1;
  const char* end = text.c_str() + text.size();
  int line = 2;
  while (s < end) {
    for (std::size_t k = 0; k < n; ++k) {
      const int column = static_cast<int>(k) + 1;
      const char c0 = *s;
      const bool nan = std::strncmp(s, "nan", 3) == 0 || std::strncmp(s, "-nan", 4) == 0;
      if (!nan && !((c0 >= '0' && c0 <= '9') || c0 == '-' || c0 == '+' || c0 == '.'))
        FailAt(file, line, column, "column " + ShowValue(t.columns[k], 60) + ": expected a number");
      char* next = nullptr;
      const double v = std::strtod(s, &next);
      if (next == s) FailAt(file, line, column, "column " + ShowValue(t.columns[k], 60) + ": expected a number");
      const bool row_ends = next == end || *next == '\n';
      if (k + 1 < n && row_ends)
        FailAt(file, line, column, "the row ends after " + std::to_string(k + 1) + " numbers; the header has " +
                                       std::to_string(n) + " columns");
      if (next < end && *next != (k + 1 < n ? ',' : '\n'))
        FailAt(file, line, column, "column " + ShowValue(t.columns[k], 60) + ": expected a number and then " +
                                       (k + 1 < n ? "','" : "the end of the line (the header has " + std::to_string(n) + " columns)"));
      if (!nan && !(std::abs(v) <= 3.4e38))
        FailAt(file, line, column, "column " + ShowValue(t.columns[k], 60) + ": is not a finite number");
      t.values.push_back(static_cast<float>(v));
      if (k == 0) t.first.push_back(v);
      s = next + 1;
    }
    ++t.rows;
    ++line;
  }
  if (t.rows == 0) FailAt(file, 2, 0, "no rows");
  return t;
}

namespace {

// The column must be there and finite in every row.
void NeedFinite(const NumericTable& t, const std::string& column, const std::string& file, const char* why) {
  const auto it = t.index.find(column);
  if (it == t.index.end()) FailAt(file, 1, 0, "has no column " + ShowValue(column, 80) + ", which " + why);
  const std::size_t n = t.columns.size();
  for (std::size_t r = 0; r < t.rows; ++r)
    if (!std::isfinite(t.values[r * n + it->second]))
      FailAt(file, static_cast<int>(r) + 2, static_cast<int>(it->second) + 1,
             "column " + ShowValue(column, 60) + ": is nan, but " + why);
}

}  // namespace

void CheckTimeSeries(const NumericTable& series, const JsonIn& scene, const std::string& file) {
  if (series.columns.front() != "time_s") FailAt(file, 1, 1, "the first column is not time_s");
  NeedFinite(series, "time_s", file, "the time is needed in every row");
  for (std::size_t r = 1; r < series.rows; ++r)
    if (!(series.first[r] > series.first[r - 1]))
      FailAt(file, static_cast<int>(r) + 2, 1, "column time_s: does not increase");
  const char* why = "scene.json's scene needs it";
  for (const char* c : {"block_x_m", "block_y_m", "block_z_m"}) NeedFinite(series, c, file, why);
  const bool quat = series.Has("block_qw") && series.Has("block_qx") && series.Has("block_qy") && series.Has("block_qz");
  if (quat) {
    for (const char* c : {"block_qw", "block_qx", "block_qy", "block_qz"}) NeedFinite(series, c, file, why);
  } else {
    NeedFinite(series, "block_angle_rad", file, why);
  }
  const JsonIn robots = scene.At("robots");
  for (std::size_t i = 0; i < robots.Size(); ++i) {
    const std::string name = robots.At(i).At("name").String();
    for (const char* c : {"_x_m", "_y_m", "_heading_rad"}) NeedFinite(series, name + c, file, why);
  }
}

void CheckLinkTable(const NumericTable& links, const NumericTable& series, const JsonIn& scene, const std::string& file) {
  if (links.rows != series.rows)
    FailAt(file, 0, 0, std::to_string(links.rows) + " rows, the time series has " + std::to_string(series.rows));
  const JsonIn tethers = scene.At("tethers");
  for (std::size_t i = 0; i < tethers.Size(); ++i) {
    const std::string name = tethers.At(i).At("name").String();
    const long long n = tethers.At(i).At("links").Integer(1, MaxLinks());
    for (long long k = 0; k <= n; ++k) {
      const std::string point = name + "_p" + std::to_string(k);
      for (const char* axis : {"_x_m", "_y_m", "_z_m"}) NeedFinite(links, point + axis, file, "scene.json's tethers need it");
      // The page reads a point's y and z right after its x.
      const std::size_t x = links.index.at(point + "_x_m");
      if (links.index.at(point + "_y_m") != x + 1 || links.index.at(point + "_z_m") != x + 2)
        FailAt(file, 1, static_cast<int>(x) + 1, "columns " + ShowValue(point, 60) + "_x_m, _y_m, _z_m must follow each other");
    }
  }
}

}  // namespace tethersim
