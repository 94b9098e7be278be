#include "tethersim/scenario/scenario_loader.h"

#include <cmath>
#include <limits>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "tethersim/scenario/scenario_fields.h"
#include "scenario/yaml_layers.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/embedded_config.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/input_file.h"
#include "tethersim/scenario/mesh_file.h"
#include "tethersim/scenario/object_geometry.h"
#include "tethersim/scenario/name_rule.h"

namespace tethersim {
namespace {

std::string Fmt(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// Reads typed, range-checked values through the layered source.
class Reader {
 public:
  explicit Reader(const ScenarioSource& src) : src_(src) {}

  double Number(const KeyPath& p) const {
    Located l = Need(p);
    const KeyInfo& k = Info(p);
    double v = ScalarNumber(l, p);
    CheckRange(k, v, l, p);
    return v;
  }

  int Integer(const KeyPath& p) const {
    Located l = Need(p);
    const KeyInfo& k = Info(p);
    double v = ScalarNumber(l, p);
    if (v != std::floor(v)) Fail(l, p, "must be a whole number (got " + Text(l) + ")");
    CheckRange(k, v, l, p);
    return static_cast<int>(v);
  }

  std::uint64_t Unsigned(const KeyPath& p) const {
    Located l = Need(p);
    const KeyInfo& k = Info(p);
    double v = ScalarNumber(l, p);
    if (v != std::floor(v)) Fail(l, p, "must be a whole number (got " + Text(l) + ")");
    CheckRange(k, v, l, p);
    try {
      return l.node.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      return static_cast<std::uint64_t>(v);
    }
  }

  bool Bool(const KeyPath& p) const {
    Located l = Need(p);
    if (!l.node.IsScalar()) Fail(l, p, "must be true or false");
    try {
      return l.node.as<bool>();
    } catch (const YAML::Exception&) {
      Fail(l, p, "must be true or false (got " + Text(l) + ")");
    }
    return false;
  }

  std::string String(const KeyPath& p) const {
    Located l = Need(p);
    if (!l.node.IsScalar()) Fail(l, p, "must be a string");
    return l.node.as<std::string>();
  }

  std::string OptionalString(const KeyPath& p) const {
    Located l = src_.Get(p);
    if (!l.node.IsDefined() || l.node.IsNull()) return "";
    if (!l.node.IsScalar()) Fail(l, p, "must be a string");
    return l.node.as<std::string>();
  }

  std::string Choice(const KeyPath& p) const {
    Located l = Need(p);
    const KeyInfo& k = Info(p);
    const std::string v = l.node.IsScalar() ? l.node.as<std::string>() : "";
    for (const std::string& c : k.choices)
      if (c == v) return v;
    std::string all;
    for (const std::string& c : k.choices) all += (all.empty() ? "" : ", ") + c;
    Fail(l, p, "must be one of " + all + " (got '" + (l.node.IsScalar() ? v : Text(l)) + "')");
    return "";
  }

  bool Has(const KeyPath& p) const {
    Located l = src_.Get(p);
    return l.node.IsDefined() && !l.node.IsNull();
  }

  Eigen::Vector3d Vec3(const KeyPath& p, bool positive = false) const {
    Located l = Need(p);
    if (!l.node.IsSequence() || l.node.size() != 3)
      Fail(l, p, "must be a list of 3 numbers [x, y, z] (got " + Text(l) + ")");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      // Through a const node: the defaults' tree is shared by the threads that load runs.
      Located e{std::as_const(l.node)[static_cast<std::size_t>(i)], l.origin};
      v[i] = ScalarNumber(e, p);
      if (positive && !(v[i] > 0)) Fail(l, p, "each component must be > 0 (got " + Text(l) + ")");
    }
    return v;
  }

  std::vector<Waypoint> Waypoints(const KeyPath& p) const {
    Located l = Need(p);
    if (!l.node.IsSequence() || l.node.size() == 0)
      Fail(l, p, "must be a non-empty list of [t_s, x_m, y_m, z_m]");
    std::vector<Waypoint> out;
    for (std::size_t i = 0; i < l.node.size(); ++i) {
      const YAML::Node w = std::as_const(l.node)[i];
      if (!w.IsSequence() || w.size() != 4)
        Fail(l, p, "item " + std::to_string(i) + " must be [t_s, x_m, y_m, z_m]");
      double vals[4];
      for (std::size_t j = 0; j < 4; ++j) vals[j] = ScalarNumber(Located{w[j], l.origin}, p);
      if (!out.empty() && !(vals[0] > out.back().t_s))
        Fail(l, p, "waypoint times must increase (item " + std::to_string(i) + ")");
      out.push_back({vals[0], Eigen::Vector3d(vals[1], vals[2], vals[3])});
    }
    return out;
  }

  std::size_t ListSize(const KeyPath& p) const {
    Located l = src_.Get(p);
    if (!l.node.IsDefined() || l.node.IsNull()) return 0;
    return l.node.size();
  }

  [[noreturn]] void Fail(const Located& l, const KeyPath& p, const std::string& what) const {
    throw InputError(l.origin, DisplayPath(p), what);
  }
  [[noreturn]] void FailAt(const KeyPath& p, const std::string& what) const {
    Fail(src_.Get(p), p, what);
  }

 private:
  static const KeyInfo& Info(const KeyPath& p) {
    const KeyInfo* k = FindKey(PatternPath(p));
    if (!k) throw std::logic_error("key missing from the schema: " + DisplayPath(p));
    return *k;
  }

  Located Need(const KeyPath& p) const {
    Located l = src_.Get(p);
    if (!l.node.IsDefined() || l.node.IsNull()) Fail(l, p, "has no value");
    return l;
  }

  static std::string Text(const Located& l) {
    YAML::Emitter e;
    e.SetSeqFormat(YAML::Flow);
    e.SetMapFormat(YAML::Flow);
    e << l.node;
    return e.c_str();
  }

  double ScalarNumber(const Located& l, const KeyPath& p) const {
    if (!l.node.IsScalar()) Fail(l, p, "must be a number (got " + Text(l) + ")");
    const std::string s = l.node.Scalar();
    double v = 0;
    try {
      v = l.node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(l, p, "must be a number (got '" + s + "')");
    }
    if (!std::isfinite(v)) Fail(l, p, "must be a finite number (got '" + s + "')");
    return v;
  }

  void CheckRange(const KeyInfo& k, double v, const Located& l, const KeyPath& p) const {
    const bool low = k.min_open ? !(v > k.min) : !(v >= k.min);
    const bool high = k.max_open ? !(v < k.max) : !(v <= k.max);
    if (low) Fail(l, p, std::string("must be ") + (k.min_open ? "> " : ">= ") + Fmt(k.min) + " (got " + Fmt(v) + ")");
    if (high) Fail(l, p, std::string("must be ") + (k.max_open ? "< " : "<= ") + Fmt(k.max) + " (got " + Fmt(v) + ")");
  }

  const ScenarioSource& src_;
};

KeyPath P(std::initializer_list<std::string> parts) { return KeyPath(parts); }
KeyPath Item(const char* list, std::size_t i, std::initializer_list<std::string> rest) {
  KeyPath p{list, std::to_string(i)};
  p.insert(p.end(), rest.begin(), rest.end());
  return p;
}

// Reads every declared key through the layered source into its field; a key
// not in use (a tether end's keys of another end.type) is not read.
class ReadVisitor : public FieldVisitor {
 public:
  explicit ReadVisitor(const Reader& r) : r_(r) {}

  void Number(const Field& f, double& v) override {
    if (const KeyPath p = Path(f); Wanted(f, p)) v = r_.Number(p);
  }
  void Integer(const Field& f, int& v) override {
    if (const KeyPath p = Path(f); Wanted(f, p)) v = r_.Integer(p);
  }
  void Unsigned(const Field& f, std::uint64_t& v) override {
    if (const KeyPath p = Path(f); Wanted(f, p)) v = r_.Unsigned(p);
  }
  void Bool(const Field& f, bool& v) override {
    if (const KeyPath p = Path(f); Wanted(f, p)) v = r_.Bool(p);
  }
  void String(const Field& f, std::string& v) override {
    const KeyPath p = Path(f);
    if (f.info.fallback == "=''") {   // free text: absent or null is empty
      if (f.active) v = r_.OptionalString(p);
      return;
    }
    if (Wanted(f, p)) v = r_.String(p);
  }
  void Choice(const Field& f, int& index) override {
    const KeyPath p = Path(f);
    if (!Wanted(f, p)) return;
    const std::string c = r_.Choice(p);
    for (std::size_t i = 0; i < f.info.choices.size(); ++i)
      if (f.info.choices[i] == c) index = static_cast<int>(i);
  }
  void Vec3(const Field& f, Eigen::Vector3d& v) override {
    if (const KeyPath p = Path(f); Wanted(f, p)) v = r_.Vec3(p, f.info.positive);
  }
  void Waypoints(const Field& f, std::vector<Waypoint>& v) override {
    if (const KeyPath p = Path(f); Wanted(f, p)) v = r_.Waypoints(p);
  }
  void List(const Field& f, std::size_t& size, const std::function<void(std::size_t)>& item) override {
    const KeyPath p = Path(f);
    size = r_.ListSize(p);
    const KeyPath outer = prefix_;
    for (std::size_t i = 0; i < size; ++i) {
      prefix_ = p;
      prefix_.push_back(std::to_string(i));
      item(i);
    }
    prefix_ = outer;
  }

 private:
  KeyPath Path(const Field& f) const {
    KeyPath p = prefix_;
    for (std::string& part : SplitPath(f.info.path)) p.push_back(std::move(part));
    return p;
  }
  bool Wanted(const Field& f, const KeyPath& p) const {
    if (!f.active) return false;
    if (f.info.fallback.empty() && !r_.Has(p)) {
      if (!f.required_for.empty()) r_.FailAt(p, "is required for " + f.required_for);
      return false;
    }
    return true;
  }

  const Reader& r_;
  KeyPath prefix_;
};

// Names that begin timeseries.csv's own columns (block_x_m, pivot_x_m,
// support_x_m, control_status, time_s): a robot or tether so named would
// write a column twice.
bool ReservedName(const std::string& name) {
  for (const char* r : {"block", "pivot", "support", "control", "time"})
    if (name == r) return true;
  return false;
}

// Checks of one list item's names and references that the declaration's
// ranges cannot express.
void CheckNames(const Reader& r, Scenario& s) {
  std::map<std::string, int> robot_index;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const std::string& name = s.robots[i].name;
    if (const std::string why = NameProblem(name); !why.empty()) r.FailAt(Item("robots", i, {"name"}), why);
    if (ReservedName(name))
      r.FailAt(Item("robots", i, {"name"}), "'" + name + "' is reserved: timeseries.csv's own columns begin with it (block, pivot, support, control, time)");
    if (!robot_index.emplace(name, static_cast<int>(i)).second)
      r.FailAt(Item("robots", i, {"name"}), "duplicate robot name '" + name + "'");
  }
  std::set<std::string> tether_names;
  std::map<int, std::string> robots_used;   // robot index: the tether on it
  for (std::size_t i = 0; i < s.tethers.size(); ++i) {
    TetherSpec& ts = s.tethers[i];
    if (const std::string why = NameProblem(ts.name); !why.empty()) r.FailAt(Item("tethers", i, {"name"}), why);
    if (ReservedName(ts.name))
      r.FailAt(Item("tethers", i, {"name"}), "'" + ts.name + "' is reserved: timeseries.csv's own columns begin with it (block, pivot, support, control, time)");
    if (!tether_names.insert(ts.name).second)
      r.FailAt(Item("tethers", i, {"name"}), "duplicate tether name '" + ts.name + "'");
    TetherEnd& e = ts.end;
    if (e.type == TetherEndType::kRobot || (e.type == TetherEndType::kWinch && !e.robot.empty())) {
      const KeyPath p = Item("tethers", i, {"end", e.type == TetherEndType::kRobot ? "robot" : "winch_robot"});
      auto it = robot_index.find(e.robot);
      if (it == robot_index.end()) {
        std::string names;
        for (const auto& [n, idx] : robot_index) names += (names.empty() ? "" : ", ") + n;
        r.FailAt(p, "no robot named '" + e.robot + "' (robots: " + (names.empty() ? "none" : names) + ")");
      }
      e.robot_index = it->second;
      if (const auto [at, fresh] = robots_used.emplace(e.robot_index, ts.name); !fresh)
        r.FailAt(p, "robot '" + e.robot + "' already holds tether '" + at->second + "' (one tether per robot)");
    }
    if (e.type == TetherEndType::kWinch) {
      // Keys an end of this type would silently not read, and that look as if they placed the drum.
      if (const KeyPath p = Item("tethers", i, {"end", "robot"}); r.Has(p))
        r.FailAt(p, "is not read by end.type winch: a drum on a robot is end.winch_robot");
      if (const KeyPath p = Item("tethers", i, {"end", "point_m"}); !e.robot.empty() && r.Has(p))
        r.FailAt(p, "is not read for a drum on robot '" + e.robot + "' (end.winch_robot): the drum sits at its hitch");
    }
    if (e.type == TetherEndType::kPath) e.point_m = e.path.front().p_m;
  }
}

// Meshes above this are refused: the checks and the winding numbers take time
// of triangles x vertices, and scene.json carries every triangle.
constexpr std::size_t kMaxMeshTriangles = 20000;

// Reads block.mesh_file (relative to the file that names it), checks each part
// is a closed convex solid, and puts the parts in the body frame: origin at
// the solid's centroid.
void LoadMesh(const ScenarioSource& src, const Reader& r, BlockConfig* b) {
  namespace fs = std::filesystem;
  const KeyPath key = P({"block", "mesh_file"});
  const Origin origin = src.Get(key).origin;
  fs::path file(b->mesh_file);
  std::error_code ec;
  if (file.is_relative() && origin.line > 0) file = fs::path(origin.source).parent_path() / file;
  if (b->mesh_file.empty()) r.FailAt(P({"block", "shape"}), "is mesh, but block.mesh_file is not set");
  if (!fs::exists(file, ec)) r.FailAt(key, "no such file: " + file.string());
  try {
    CheckRegularFile(file.string(), "a mesh file");
  } catch (const InputError& e) {
    r.FailAt(key, e.what());
  }
  if (fs::file_size(file, ec) > kMaxMeshFileBytes)
    r.FailAt(key, file.string() + " is larger than " + std::to_string(kMaxMeshFileBytes >> 20) + " MiB");
  const MeshFileParts m = ReadMeshFile(file.string(), b->mesh_scale);
  if (!m.error.empty()) r.FailAt(key, file.string() + " " + m.error);
  std::size_t triangles = 0;
  for (const Polyhedron& part : m.parts) triangles += part.triangles.size();
  if (triangles > kMaxMeshTriangles)
    r.FailAt(key, file.string() + " has " + std::to_string(triangles) + " triangles; at most " +
                      std::to_string(kMaxMeshTriangles) + " (a convex part needs few: simplify it)");
  std::vector<MassProperties> props;
  for (std::size_t i = 0; i < m.parts.size(); ++i) {
    const Polyhedron& part = m.parts[i];
    const std::string name =
        file.filename().string() + ": " + (m.names[i].empty() ? "part " + std::to_string(i + 1) : "part '" + m.names[i] + "'");
    if (const std::string why = SurfaceProblem(part); !why.empty()) r.FailAt(key, name + " " + why);
    const MassProperties q = PolyhedronMassProperties(part);
    if (!(q.volume_m3 > 0))
      r.FailAt(key, name + " encloses no volume or is inside out (its triangles must run counter-clockwise seen from outside)");
    Eigen::Vector3d lo = part.vertices.front(), hi = lo;
    for (const Eigen::Vector3d& v : part.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const double defect = ConvexityDefect(part);
    if (defect > 1e-6 * (hi - lo).maxCoeff())
      r.FailAt(key, name + " is not convex (a vertex lies " + Fmt(defect) +
                        " m outside a face's plane); split it into convex parts, one mesh (OBJ object) each");
    props.push_back(q);
  }
  const MassProperties all = CombinedMassProperties(props);
  b->mesh_centroid_m = all.centroid;
  b->mesh_parts_B.clear();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Polyhedron& part : m.parts) {
    b->mesh_parts_B.push_back(Transformed(part, Eigen::Matrix3d::Identity(), -all.centroid));
    for (const Eigen::Vector3d& v : b->mesh_parts_B.back().vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  b->size_m = hi - lo;
  b->mesh_file = fs::absolute(file).lexically_normal().string();   // so that the resolved scenario runs from anywhere
}

Scenario Build(const ScenarioSource& src) {
  src.CheckKeys();
  Reader r(src);
  Scenario s{};
  ReadVisitor reader(r);
  VisitScenario(reader, s);
  s.source = src.file();
  if (const std::string why = NameProblem(s.name); !why.empty()) r.FailAt(P({"name"}), why);
  CheckNames(r, s);
  if (s.block.shape == ObjectShape::kMesh) LoadMesh(src, r, &s.block);
  if (const Eigen::Vector3d& I = s.block.inertia_kg_m2; I != Eigen::Vector3d::Zero()) {
    if (I.minCoeff() <= 0) r.FailAt(P({"block", "inertia_kg_m2"}), "must be [0, 0, 0] (from the shape) or all > 0");
    for (int k = 0; k < 3; ++k)
      if (I[k] > (I[(k + 1) % 3] + I[(k + 2) % 3]) * (1.0 + 1e-12))
        r.FailAt(P({"block", "inertia_kg_m2"}), std::string("is no body's inertia: the moment about ") + "xyz"[k] +
                                                    " exceeds the sum of the other two");
  }
  if (s.block.shape == ObjectShape::kCylinder) {
    if (s.block.cylinder_sides % 4 != 0)
      r.FailAt(P({"block", "cylinder_sides"}), "must be a multiple of 4, so that the prism has a vertex at the cylinder's "
                                                "lowest and outermost points along the body axes");
    const int a = static_cast<int>(s.block.cylinder_axis);
    const double d1 = s.block.size_m[(a + 1) % 3], d2 = s.block.size_m[(a + 2) % 3];
    if (std::abs(d1 - d2) > 1e-12 * std::max(d1, d2))
      r.FailAt(P({"block", "size_m"}), "a cylinder along " + std::string("xyz").substr(static_cast<std::size_t>(a), 1) +
                                           " needs its other two extents equal (its diameter); got " + Fmt(d1) + " and " + Fmt(d2) + " m");
  }
  const TetherModel& t = s.tether;
  const ControlConfig& c = s.control;
  if (c.enabled && RollingRadius(s.block, TiltAxis_B(c.tilt_axis)) > 0) {
    const std::string rolls = "a cylinder lying along the tilt's axis rolls as it tilts";
    if (c.x_reference != XReference::kCentre)
      r.FailAt(P({"control", "x_reference"}), "must be centre: " + rolls + ", so its pivot is its moving contact line, "
                                              "no point of the body");
    if (c.sequence != Sequence::kSimultaneous)
      r.FailAt(P({"control", "sequence"}), "must be simultaneous: " + rolls + " and cannot slide first");
  }
  if (s.plan.robot_distance_max_m < s.plan.robot_distance_min_m)
    r.FailAt(P({"plan", "robot_distance_max_m"}), "must be at least plan.robot_distance_min_m (" +
                                                      Fmt(s.plan.robot_distance_min_m) + " m)");
  if (s.robot.track_m <= s.robot.wheel_width_m)
    r.FailAt(P({"robot", "track_m"}), "must exceed robot.wheel_width_m so the wheels do not overlap");
  if (c.max_tension_N <= c.min_tension_N)
    r.FailAt(P({"control", "max_tension_N"}), "must exceed control.min_tension_N");

  // Cross-checks that need several keys.
  const double dt = s.solver.time_step_s;
  if (s.output.rate_hz * dt > 1.0 + 1e-12)
    r.FailAt(P({"output", "rate_hz"}), "must be at most 1 / solver.time_step_s (" + Fmt(1.0 / dt) + " Hz)");
  if (s.output.tether_links && !s.output.timeseries)
    r.FailAt(P({"output", "tether_links"}), "needs output.timeseries: true (tether_links.csv is read row by row beside timeseries.csv)");
  if (c.enabled && c.rate_hz * dt > 1.0 + 1e-12)
    r.FailAt(P({"control", "rate_hz"}), "must be at most 1 / solver.time_step_s (" + Fmt(1.0 / dt) + " Hz)");
  if (s.duration_s / dt > 1e9) r.FailAt(P({"duration_s"}), "needs more than 1e9 steps; lengthen the time step");
  for (std::size_t i = 0; i < s.tethers.size(); ++i) {
    const TetherSpec& ts = s.tethers[i];
    const double link = ts.length_m / t.links;
    if (link < t.radius_m)
      r.FailAt(Item("tethers", i, {"length_m"}),
               "gives links of " + Fmt(link) + " m, shorter than the link radius tether.radius_m = " +
                   Fmt(t.radius_m) + " m; use fewer links or a smaller radius");
    if (t.spring.enabled && t.spring.rest_length_m >= ts.length_m)
      r.FailAt(P({"tether", "spring", "rest_length_m"}), "must be shorter than tether '" + ts.name + "'");
    if (!ObjectContains_B(s.block, ts.block_point_m, 1e-9)) {
      const Eigen::Vector3d half = 0.5 * s.block.size_m;
      const std::string what = s.block.shape == ObjectShape::kBox
                                   ? "the block (half size " + Fmt(half.x()) + ", " + Fmt(half.y()) + ", " + Fmt(half.z()) + " m)"
                               : s.block.shape == ObjectShape::kCylinder
                                   ? "the cylinder inscribed in block.size_m along block.cylinder_axis"
                                   : "the mesh's solid (body frame: origin at its centroid, " + Fmt(s.block.mesh_centroid_m.x()) +
                                         ", " + Fmt(s.block.mesh_centroid_m.y()) + ", " + Fmt(s.block.mesh_centroid_m.z()) +
                                         " m in the file's scaled coordinates)";
      r.FailAt(Item("tethers", i, {"block_point_m"}), "lies outside " + what);
    }
  }
  // The initial tilt turns the block about its body y axis onto the pivot edge.
  if (s.block.angle_rad != 0.0 && c.enabled && c.tilt_axis == TiltAxis::kY)
    r.FailAt(P({"block", "angle_rad"}), "tilts about the body y axis, but control.tilt_axis is y; start upright or use tilt_axis x");
  if (s.block.angle_rad != 0.0 && (s.block.angle_rad < 0) != (PivotSide(s) < 0))
    r.FailAt(P({"block", "angle_rad"}), "rests the block on the other bottom edge than the one the control target tilts about");
  if (s.block.angle_y_rad != 0.0 && s.block.angle_rad != 0.0)
    r.FailAt(P({"block", "angle_y_rad"}), "tilts the block about a second axis; start tilted about one bottom edge only");
  if (s.block.angle_y_rad != 0.0 && c.enabled && c.tilt_axis == TiltAxis::kX)
    r.FailAt(P({"block", "angle_y_rad"}),
             "tilts about the body -x axis onto a y bottom edge, but control.tilt_axis is x; start upright or set "
             "control.tilt_axis y");
  if (s.block.angle_y_rad != 0.0 && (s.block.angle_y_rad < 0) != (PivotSide(s) < 0))
    r.FailAt(P({"block", "angle_y_rad"}), "rests the block on the other bottom edge than the one the control target tilts about");
  if (s.block.body == BlockBody::kMultibody && t.construction == TetherConstruction::kRigidChain)
    r.FailAt(P({"block", "body"}), "multibody needs tether.construction multibody or tree: rigid_chain pins rigid links to a rigid block");
  if (s.block.body == BlockBody::kRigid && t.construction == TetherConstruction::kTree)
    r.FailAt(P({"block", "body"}), "rigid cannot be used with tether.construction tree, whose tethers branch from the block as its multibody base");
  if (s.block.body == BlockBody::kAuto)
    s.block.body = t.construction == TetherConstruction::kRigidChain ? BlockBody::kRigid : BlockBody::kMultibody;
  if (s.solver.force_tolerance_N > 0 &&
      (s.tether.construction == TetherConstruction::kRigidChain || s.solver.type != SolverType::kSequentialImpulse))
    r.FailAt(P({"solver", "force_tolerance_N"}),
             "is read by solver.type sequential_impulse with tether.construction multibody or tree only; set it to 0");
  if (s.tether.construction != TetherConstruction::kRigidChain && s.solver.type == SolverType::kNncg)
    r.FailAt(P({"solver", "type"}), "nncg does not solve btMultiBody chains; use tether.construction rigid_chain or another solver");
  for (std::size_t i = 0; i < s.tethers.size(); ++i) {
    const TetherSpec& ts = s.tethers[i];
    if (ts.end.type != TetherEndType::kWinch) continue;
    const WinchConfig& w = ts.end.winch;
    if (t.construction == TetherConstruction::kRigidChain)
      r.FailAt(Item("tethers", i, {"end", "type"}),
               "winch needs tether.construction multibody or tree: its rope row joins the drum to a multibody chain");
    const double chain = ts.length_m - (t.spring.enabled ? t.spring.rest_length_m : 0.0) - w.reel_in_max_m;
    if (chain < t.links * 2.0 * t.radius_m)
      r.FailAt(Item("tethers", i, {"end", "winch", "reel_in_max_m"}),
               "leaves the chain " + Fmt(chain) + " m of tether " + Fmt(ts.length_m) + " m, less than its " +
                   std::to_string(t.links) + " links of diameter " + Fmt(2.0 * t.radius_m) + " m");
    if (w.reel_in_max_m < w.drum_radius_m)
      r.FailAt(Item("tethers", i, {"end", "winch", "reel_in_max_m"}),
               "is " + Fmt(w.reel_in_max_m) + " m, less than the drum's radius " + Fmt(w.drum_radius_m) +
                   " m: the chain would start inside the drum");
    const double gap =
        (InitialFarAttachment(s, static_cast<int>(i)) - InitialBlockAttachment(s, static_cast<int>(i))).norm();
    // The chain's far end starts on the line to the drum, at least a link (and
    // the spring) away from the block attachment.
    const double room = (t.spring.enabled ? t.spring.rest_length_m : 0.0) + chain / t.links;
    if (w.reel_in_max_m > gap - room)
      r.FailAt(Item("tethers", i, {"end", "winch", "reel_in_max_m"}),
               "is " + Fmt(w.reel_in_max_m) + " m, but the block attachment is " + Fmt(gap) +
                   " m from the drum: the rope must leave at least " + Fmt(room) +
                   " m (a link" + (t.spring.enabled ? " and the spring" : "") + ") for the chain to start on");
  }
  for (std::size_t i = 0; i < s.tethers.size(); ++i) {
    const double chain = s.tethers[i].length_m - (t.spring.enabled ? t.spring.rest_length_m : 0.0);
    const double gap = (InitialFarAttachment(s, static_cast<int>(i)) - InitialBlockAttachment(s, static_cast<int>(i))).norm();
    if (gap > chain * (1.0 + 1e-9)) {
      // Blamed on the tether's length, unless an override moved an end.
      KeyPath blame = Item("tethers", i, {"length_m"});
      for (const KeyPath& p : {P({"block", "size_m"}), P({"block", "x_m"}), P({"block", "z_m"}), P({"block", "angle_rad"}),
                               Item("tethers", i, {"block_point_m"})})
        if (!src.Overridden(blame) && src.Overridden(p)) blame = p;
      const std::string apart = Fmt(gap + s.tethers[i].length_m - chain) + " m apart";
      if (blame.back() == "length_m")
        r.FailAt(blame, "is " + Fmt(s.tethers[i].length_m) + " m, but its ends start " + apart +
                            " (placed by block.*, its block_point_m and its end)");
      r.FailAt(blame, "starts the ends of tether '" + s.tethers[i].name + "' " + apart + ", more than its length " +
                          Fmt(s.tethers[i].length_m) + " m");
    }
  }
  return s;
}

}  // namespace

Scenario LoadScenarioText(const std::string& text, const std::string& source,
                          const std::vector<std::string>& overrides, const std::vector<std::string>& origins) {
  ScenarioSource src(text, source);
  for (std::size_t i = 0; i < overrides.size(); ++i) src.ApplySet(overrides[i], i < origins.size() ? origins[i] : "");
  Scenario s = Build(src);
  return s;
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides,
                      const std::vector<std::string>& origins) {
  if (path.empty()) {
    return LoadScenarioText(std::string(EmbeddedFile(kDefaultScenarioPath)), "<embedded default>", overrides, origins);
  }
  Scenario s = LoadScenarioText(ReadInputFile(path, "a scenario file"), path, overrides, origins);
  if (s.name == "unnamed") s.name = NameFrom(std::filesystem::path(path).stem().string());
  return s;
}

Scenario LoadScenarioNamed(const std::string& path, const std::string& named, const std::vector<std::string>& overrides) {
  Scenario s = LoadScenarioText(ReadInputFile(path, "a scenario file"), named, overrides);
  if (s.name == "unnamed") s.name = NameFrom(std::filesystem::path(named).stem().string());
  return s;
}

const char* ToString(SolverType t) {
  for (const auto& [name, value] : SolverTypeChoices())
    if (value == t) return name;
  return "?";
}

const char* ToString(BlockBody b) {
  for (const auto& [name, value] : BlockBodyChoices())
    if (value == b) return name;
  return "?";
}

const char* ToString(TetherConstruction c) {
  for (const auto& [name, value] : TetherConstructionChoices())
    if (value == c) return name;
  return "?";
}

}  // namespace tethersim
