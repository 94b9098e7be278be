#include "tethersim/scenario/scenario_loader.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "scenario/yaml_layers.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/embedded_config.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/input_file.h"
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
      Located e{l.node[static_cast<std::size_t>(i)], l.origin};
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
      const YAML::Node w = l.node[i];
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

SolverType ParseSolver(const std::string& s) {
  if (s == "nncg") return SolverType::kNncg;
  if (s == "dantzig") return SolverType::kDantzig;
  if (s == "lemke") return SolverType::kLemke;
  if (s == "pgs") return SolverType::kPgs;
  return SolverType::kSequentialImpulse;
}

TrackerConfig ReadTracker(const Reader& r, std::size_t i) {
  auto k = [&](const char* key) { return Item("robots", i, {"tracker", key}); };
  TrackerConfig t;
  t.type = r.Choice(k("type")) == "torque" ? TrackerType::kTorque : TrackerType::kVelocity;
  t.step_gain_m_N = r.Number(k("step_gain_m_N"));
  t.overshoot_scale = r.Number(k("overshoot_scale"));
  t.position_gain_1_s = r.Number(k("position_gain_1_s"));
  t.kp_N_m_N = r.Number(k("kp_N_m_N"));
  t.kd_N_m_s_N = r.Number(k("kd_N_m_s_N"));
  t.ki_N_m_N_s = r.Number(k("ki_N_m_N_s"));
  t.integral_limit_N = r.Number(k("integral_limit_N"));
  t.feedforward = r.Number(k("feedforward"));
  t.speed_damping_N_s_m = r.Number(k("speed_damping_N_s_m"));
  t.tension_tolerance_N = r.Number(k("tension_tolerance_N"));
  t.error_filter_s = r.Number(k("error_filter_s"));
  t.steer_gain_1_s = r.Number(k("steer_gain_1_s"));
  t.steer_kp_N_m_rad = r.Number(k("steer_kp_N_m_rad"));
  t.steer_kd_N_m_s_rad = r.Number(k("steer_kd_N_m_s_rad"));
  return t;
}

Scenario Build(const ScenarioSource& src) {
  src.CheckKeys();
  Reader r(src);
  Scenario s;
  s.name = r.String(P({"name"}));
  if (const std::string why = NameProblem(s.name); !why.empty()) r.FailAt(P({"name"}), why);
  s.source = src.file();
  s.duration_s = r.Number(P({"duration_s"}));
  s.seed = r.Unsigned(P({"seed"}));
  s.gravity_m_s2 = r.Number(P({"gravity_m_s2"}));
  s.ground_enabled = r.Bool(P({"ground", "enabled"}));

  s.solver.time_step_s = r.Number(P({"solver", "time_step_s"}));
  s.solver.iterations = r.Integer(P({"solver", "iterations"}));
  s.solver.residual_threshold = r.Number(P({"solver", "residual_threshold"}));
  s.solver.type = ParseSolver(r.Choice(P({"solver", "type"})));
  s.solver.split_impulse = r.Bool(P({"solver", "split_impulse"}));
  s.solver.warmstarting_factor = r.Number(P({"solver", "warmstarting_factor"}));
  s.solver.articulated_warmstarting = r.Bool(P({"solver", "articulated_warmstarting"}));
  s.solver.erp = r.Number(P({"solver", "erp"}));
  s.solver.contact_erp = r.Number(P({"solver", "contact_erp"}));

  s.block.size_m = r.Vec3(P({"block", "size_m"}), true);
  s.block.mass_kg = r.Number(P({"block", "mass_kg"}));
  s.block.ground_mu = r.Number(P({"block", "ground_mu"}));
  s.block.x_m = r.Number(P({"block", "x_m"}));
  s.block.y_m = r.Number(P({"block", "y_m"}));
  s.block.yaw_rad = r.Number(P({"block", "yaw_rad"}));
  s.block.z_m = r.Number(P({"block", "z_m"}));
  s.block.angle_rad = r.Number(P({"block", "angle_rad"}));
  s.block.damping_1_s = r.Number(P({"block", "damping_1_s"}));

  auto& t = s.tether;
  const std::string construction = r.Choice(P({"tether", "construction"}));
  t.construction = construction == "rigid_chain" ? TetherConstruction::kRigidChain
                   : construction == "tree"      ? TetherConstruction::kTree
                                                 : TetherConstruction::kMultibody;
  t.links = r.Integer(P({"tether", "links"}));
  t.mass_kg = r.Number(P({"tether", "mass_kg"}));
  t.radius_m = r.Number(P({"tether", "radius_m"}));
  t.ground_mu = r.Number(P({"tether", "ground_mu"}));
  t.collide_with_ground = r.Bool(P({"tether", "collide_with_ground"}));
  t.damping_1_s = r.Number(P({"tether", "damping_1_s"}));
  t.link_inertia_scale = r.Number(P({"tether", "link_inertia_scale"}));
  t.spring.enabled = r.Bool(P({"tether", "spring", "enabled"}));
  t.spring.stiffness_N_m = r.Number(P({"tether", "spring", "stiffness_N_m"}));
  t.spring.damping_N_s_m = r.Number(P({"tether", "spring", "damping_N_s_m"}));
  t.spring.rest_length_m = r.Number(P({"tether", "spring", "rest_length_m"}));

  auto& m = s.robot;
  m.chassis_size_m = r.Vec3(P({"robot", "chassis_size_m"}), true);
  m.chassis_mass_kg = r.Number(P({"robot", "chassis_mass_kg"}));
  m.wheel_mass_kg = r.Number(P({"robot", "wheel_mass_kg"}));
  m.wheel_radius_m = r.Number(P({"robot", "wheel_radius_m"}));
  m.wheel_width_m = r.Number(P({"robot", "wheel_width_m"}));
  m.wheelbase_m = r.Number(P({"robot", "wheelbase_m"}));
  m.track_m = r.Number(P({"robot", "track_m"}));
  m.wheel_ground_mu = r.Number(P({"robot", "wheel_ground_mu"}));
  m.hitch_m = r.Vec3(P({"robot", "hitch_m"}));
  m.max_wheel_torque_N_m = r.Number(P({"robot", "max_wheel_torque_N_m"}));
  m.max_wheel_speed_rad_s = r.Number(P({"robot", "max_wheel_speed_rad_s"}));
  m.max_wheel_accel_rad_s2 = r.Number(P({"robot", "max_wheel_accel_rad_s2"}));
  if (m.track_m <= m.wheel_width_m)
    r.FailAt(P({"robot", "track_m"}), "must exceed robot.wheel_width_m so the wheels do not overlap");

  std::map<std::string, int> robot_index;
  for (std::size_t i = 0; i < r.ListSize(P({"robots"})); ++i) {
    RobotSpec rs;
    rs.name = r.String(Item("robots", i, {"name"}));
    if (const std::string why = NameProblem(rs.name); !why.empty()) r.FailAt(Item("robots", i, {"name"}), why);
    if (!robot_index.emplace(rs.name, static_cast<int>(i)).second)
      r.FailAt(Item("robots", i, {"name"}), "duplicate robot name '" + rs.name + "'");
    rs.x_m = r.Number(Item("robots", i, {"x_m"}));
    rs.y_m = r.Number(Item("robots", i, {"y_m"}));
    rs.heading_rad = r.Number(Item("robots", i, {"heading_rad"}));
    rs.drive.mode = r.Choice(Item("robots", i, {"drive", "mode"})) == "torque" ? DriveMode::kTorque
                                                                                : DriveMode::kVelocity;
    rs.drive.wheel_speed_rad_s = r.Number(Item("robots", i, {"drive", "wheel_speed_rad_s"}));
    rs.drive.wheel_torque_N_m = r.Number(Item("robots", i, {"drive", "wheel_torque_N_m"}));
    rs.tracker = ReadTracker(r, i);
    s.robots.push_back(rs);
  }

  std::set<std::string> tether_names;
  std::set<int> robots_used;
  for (std::size_t i = 0; i < r.ListSize(P({"tethers"})); ++i) {
    TetherSpec ts;
    ts.name = r.String(Item("tethers", i, {"name"}));
    if (const std::string why = NameProblem(ts.name); !why.empty()) r.FailAt(Item("tethers", i, {"name"}), why);
    if (!tether_names.insert(ts.name).second)
      r.FailAt(Item("tethers", i, {"name"}), "duplicate tether name '" + ts.name + "'");
    ts.length_m = r.Number(Item("tethers", i, {"length_m"}));
    ts.block_point_m = r.Vec3(Item("tethers", i, {"block_point_m"}));
    const std::string type = r.Choice(Item("tethers", i, {"end", "type"}));
    TetherEnd& e = ts.end;
    e.point_m.setZero();
    e.force_N.setZero();
    e.ramp_s = r.Number(Item("tethers", i, {"end", "ramp_s"}));
    auto need = [&](const char* key) {
      KeyPath p = Item("tethers", i, {"end", key});
      if (!r.Has(p)) r.FailAt(p, std::string("is required for end.type ") + type);
      return p;
    };
    if (type == "robot") {
      e.type = TetherEndType::kRobot;
      KeyPath p = need("robot");
      e.robot = r.String(p);
      auto it = robot_index.find(e.robot);
      if (it == robot_index.end()) {
        std::string names;
        for (const auto& [n, idx] : robot_index) names += (names.empty() ? "" : ", ") + n;
        r.FailAt(p, "no robot named '" + e.robot + "' (robots: " + (names.empty() ? "none" : names) + ")");
      }
      e.robot_index = it->second;
      if (!robots_used.insert(e.robot_index).second)
        r.FailAt(p, "robot '" + e.robot + "' already holds another tether (one tether per robot)");
    } else if (type == "fixed") {
      e.type = TetherEndType::kFixed;
      e.point_m = r.Vec3(need("point_m"));
    } else if (type == "path") {
      e.type = TetherEndType::kPath;
      e.path = r.Waypoints(need("path"));
      e.point_m = e.path.front().p_m;
    } else {
      e.type = TetherEndType::kForce;
      e.force_N = r.Vec3(need("force_N"));
      e.point_m = r.Vec3(need("point_m"));
    }
    s.tethers.push_back(ts);
  }

  s.sensor.noise_std_N = r.Number(P({"sensor", "noise_std_N"}));
  s.output.rate_hz = r.Number(P({"output", "rate_hz"}));
  s.output.tether_links = r.Bool(P({"output", "tether_links"}));
  s.limits.max_speed_m_s = r.Number(P({"limits", "max_speed_m_s"}));
  s.limits.max_stretch = r.Number(P({"limits", "max_stretch"}));
  s.limits.max_distance_m = r.Number(P({"limits", "max_distance_m"}));

  auto& c = s.control;
  c.enabled = r.Bool(P({"control", "enabled"}));
  c.rate_hz = r.Number(P({"control", "rate_hz"}));
  c.target_angle_rad = r.Number(P({"control", "target_angle_rad"}));
  c.target_dx_m = r.Number(P({"control", "target_dx_m"}));
  c.target_dy_m = r.Number(P({"control", "target_dy_m"}));
  c.target_yaw_rad = r.Number(P({"control", "target_yaw_rad"}));
  c.tilt_axis = r.Choice(P({"control", "tilt_axis"})) == "y" ? TiltAxis::kY : TiltAxis::kX;
  for (std::size_t i = 0; i < r.ListSize(P({"control", "path"})); ++i) {
    auto k = [&](const char* key) { return KeyPath{"control", "path", std::to_string(i), key}; };
    PoseTarget w;
    w.dx_m = r.Number(k("dx_m"));
    w.dy_m = r.Number(k("dy_m"));
    w.yaw_rad = r.Number(k("yaw_rad"));
    w.tilt_rad = r.Number(k("tilt_rad"));
    w.hold_s = r.Number(k("hold_s"));
    c.path.push_back(w);
  }
  c.x_reference = r.Choice(P({"control", "x_reference"})) == "centre" ? XReference::kCentre : XReference::kPivot;
  c.accel_time_s = r.Number(P({"control", "accel_time_s"}));
  c.angle_tolerance_rad = r.Number(P({"control", "angle_tolerance_rad"}));
  c.x_tolerance_m = r.Number(P({"control", "x_tolerance_m"}));
  c.min_tension_N = r.Number(P({"control", "min_tension_N"}));
  c.pretension_N = r.Number(P({"control", "pretension_N"}));
  {
    const std::string h = r.Choice(P({"control", "hold"}));
    c.hold = h == "gravity" ? HoldMode::kGravity : (h == "entry" ? HoldMode::kEntry : HoldMode::kTarget);
  }
  c.sequence = r.Choice(P({"control", "sequence"})) == "simultaneous" ? Sequence::kSimultaneous
                                                                       : Sequence::kTranslateFirst;
  c.translate_angle_rad = r.Number(P({"control", "translate_angle_rad"}));
  c.settle_fraction = r.Number(P({"control", "settle_fraction"}));
  c.stop_after_settled_s = r.Number(P({"control", "stop_after_settled_s"}));
  c.pivot_friction_use = r.Number(P({"control", "pivot_friction_use"}));
  c.state_filter_s = r.Number(P({"control", "state_filter_s"}));
  c.max_angle_rate_rad_s = r.Number(P({"control", "max_angle_rate_rad_s"}));
  c.max_x_speed_m_s = r.Number(P({"control", "max_x_speed_m_s"}));
  c.integral_window_rad = r.Number(P({"control", "integral_window_rad"}));
  c.integral_window_m = r.Number(P({"control", "integral_window_m"}));
  c.track_block_end = r.Choice(P({"control", "measured_tension"})) == "block_end";
  c.max_tension_N = r.Number(P({"control", "max_tension_N"}));
  c.traction_use = r.Number(P({"control", "traction_use"}));
  c.friction_facets = r.Integer(P({"control", "friction_facets"}));
  c.contact_gap_m = r.Number(P({"control", "contact_gap_m"}));
  c.smooth_weight = r.Number(P({"control", "smooth_weight"}));
  c.residual_force_weight = r.Number(P({"control", "residual_force_weight"}));
  c.residual_moment_weight = r.Number(P({"control", "residual_moment_weight"}));
  c.stall_window_s = r.Number(P({"control", "stall_window_s"}));
  c.stall_progress = r.Number(P({"control", "stall_progress"}));
  c.refuse_infeasible = r.Bool(P({"control", "refuse_infeasible"}));
  c.friction_feedforward = r.Number(P({"control", "friction_feedforward"}));
  c.angle_damping_N_m_s_rad = r.Number(P({"control", "angle_damping_N_m_s_rad"}));
  c.x_damping_N_s_m = r.Number(P({"control", "x_damping_N_s_m"}));
  c.angle_integral_N_m_rad_s = r.Number(P({"control", "angle_integral_N_m_rad_s"}));
  c.x_integral_N_m_s = r.Number(P({"control", "x_integral_N_m_s"}));
  c.integral_torque_limit_N_m = r.Number(P({"control", "integral_torque_limit_N_m"}));
  c.integral_force_limit_N = r.Number(P({"control", "integral_force_limit_N"}));
  if (c.max_tension_N <= c.min_tension_N)
    r.FailAt(P({"control", "max_tension_N"}), "must exceed control.min_tension_N");

  // Cross-checks that need several keys.
  const double dt = s.solver.time_step_s;
  if (s.output.rate_hz * dt > 1.0 + 1e-12)
    r.FailAt(P({"output", "rate_hz"}), "must be at most 1 / solver.time_step_s (" + Fmt(1.0 / dt) + " Hz)");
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
    const Eigen::Vector3d half = 0.5 * s.block.size_m;
    if ((ts.block_point_m.cwiseAbs() - half).maxCoeff() > 1e-9)
      r.FailAt(Item("tethers", i, {"block_point_m"}), "lies outside the block (half size " + Fmt(half.x()) +
                                                          ", " + Fmt(half.y()) + ", " + Fmt(half.z()) + " m)");
  }
  // The initial tilt turns the block about its body y axis onto the pivot edge.
  if (s.block.angle_rad != 0.0 && c.enabled && c.tilt_axis == TiltAxis::kY)
    r.FailAt(P({"block", "angle_rad"}), "tilts about the body y axis, but control.tilt_axis is y; start upright or use tilt_axis x");
  if (s.block.angle_rad != 0.0 && (s.block.angle_rad < 0) != (PivotSide(s) < 0))
    r.FailAt(P({"block", "angle_rad"}), "rests the block on the other bottom edge than the one the control target tilts about");
  if (s.tether.construction != TetherConstruction::kRigidChain && s.solver.type == SolverType::kNncg)
    r.FailAt(P({"solver", "type"}), "nncg does not solve btMultiBody chains; use tether.construction rigid_chain or another solver");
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

const char* ToString(SolverType t) {
  switch (t) {
    case SolverType::kSequentialImpulse: return "sequential_impulse";
    case SolverType::kNncg: return "nncg";
    case SolverType::kDantzig: return "dantzig";
    case SolverType::kLemke: return "lemke";
    case SolverType::kPgs: return "pgs";
  }
  return "?";
}

const char* ToString(TetherConstruction c) {
  switch (c) {
    case TetherConstruction::kMultibody: return "multibody";
    case TetherConstruction::kRigidChain: return "rigid_chain";
    case TetherConstruction::kTree: return "tree";
  }
  return "?";
}

}  // namespace tethersim
