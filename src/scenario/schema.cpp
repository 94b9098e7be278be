#include "tethersim/scenario/schema.h"

#include <limits>
#include <sstream>

#include "scenario/yaml_layers.h"

namespace tethersim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

KeyInfo Num(std::string path, std::string unit, double min, double max, std::string desc,
            bool min_open = false, std::string fallback = "config") {
  KeyInfo k{std::move(path), ValueKind::kNumber, std::move(unit), min, max, min_open, false, {},
            std::move(fallback), std::move(desc)};
  return k;
}
KeyInfo Pos(std::string path, std::string unit, std::string desc, std::string fallback = "config") {
  return Num(std::move(path), std::move(unit), 0.0, kInf, std::move(desc), true, std::move(fallback));
}
KeyInfo NonNeg(std::string path, std::string unit, std::string desc, std::string fallback = "config") {
  return Num(std::move(path), std::move(unit), 0.0, kInf, std::move(desc), false, std::move(fallback));
}
KeyInfo Int(std::string path, double min, double max, std::string desc, std::string fallback = "config") {
  KeyInfo k{std::move(path), ValueKind::kInteger, "", min, max, false, false, {}, std::move(fallback),
            std::move(desc)};
  return k;
}
KeyInfo Bool(std::string path, std::string desc, std::string fallback = "config") {
  return KeyInfo{std::move(path), ValueKind::kBool, "", 0, 0, false, false, {}, std::move(fallback),
                 std::move(desc)};
}
KeyInfo Str(std::string path, std::string desc, std::string fallback) {
  return KeyInfo{std::move(path), ValueKind::kString, "", 0, 0, false, false, {}, std::move(fallback),
                 std::move(desc)};
}
KeyInfo Choice(std::string path, std::vector<std::string> choices, std::string desc,
               std::string fallback = "config") {
  return KeyInfo{std::move(path), ValueKind::kChoice, "", 0, 0, false, false, std::move(choices),
                 std::move(fallback), std::move(desc)};
}
KeyInfo Vec3(std::string path, std::string unit, std::string desc, std::string fallback = "config") {
  return KeyInfo{std::move(path), ValueKind::kVec3, std::move(unit), -kInf, kInf, false, false, {},
                 std::move(fallback), std::move(desc)};
}
KeyInfo List(std::string path, std::string desc) {
  return KeyInfo{std::move(path), ValueKind::kList, "", 0, 0, false, false, {}, "=[]",
                 std::move(desc)};
}

std::vector<KeyInfo> BuildSchema() {
  const std::string tr = "config:control.tracker.";
  std::vector<KeyInfo> s = {
      Str("name", "scenario name, written to summary.json", "=unnamed"),
      Str("description", "free text", "=''"),
      Pos("duration_s", "s", "simulated time of a run"),
      Int("seed", 0, 9.007199254740992e15, "seed of the sensor noise generator"),
      Pos("gravity_m_s2", "m/s^2", "gravity along world -z"),
      Bool("ground.enabled", "an infinite ground plane at z = 0"),

      Num("solver.time_step_s", "s", 1e-6, 0.1, "fixed physics time step", false),
      Int("solver.iterations", 1, 10000, "constraint solver iterations per step"),
      NonNeg("solver.residual_threshold", "(m/s)^2",
             "the solver stops early once its squared velocity residual is below this (0: always all iterations)"),
      Choice("solver.type", {"sequential_impulse", "nncg", "dantzig", "lemke", "pgs"},
             "Bullet constraint solver; dantzig, lemke, pgs are the MLCP solvers"),
      Bool("solver.split_impulse", "split-impulse position correction"),
      Num("solver.warmstarting_factor", "", 0.0, 1.0,
          "share of the last step's impulse each contact starts from (Bullet's default 0.85)", false),
      Bool("solver.articulated_warmstarting",
           "multibody rows (tether pins, multibody contacts) start from the last step's impulses too, at "
           "warmstarting_factor"),
      Num("solver.erp", "", 0.0, 1.0, "joint error reduction parameter", true),
      Num("solver.contact_erp", "", 0.0, 1.0, "contact error reduction parameter", true),

      Vec3("block.size_m", "m", "block extents x (pulling direction), y (depth), z (height); each > 0"),
      Pos("block.mass_kg", "kg", "block mass"),
      NonNeg("block.ground_mu", "", "effective block-ground friction coefficient"),
      Num("block.x_m", "m", -1e3, 1e3, "initial x of the block's centre"),
      Num("block.y_m", "m", -1e3, 1e3, "initial y of the block's centre"),
      Num("block.yaw_rad", "rad", -3.2, 3.2, "initial heading of the block about world +z"),
      Num("block.z_m", "m", 0.0, 1e3, "initial height of the resting bottom edge (0: on the ground)"),
      Num("block.angle_rad", "rad", -1.5707963267948966, 1.5707963267948966,
          "initial tilt about the body y axis after the yaw (negative tips the top toward -x), resting on the bottom edge"),

      Num("block.damping_1_s", "1/s", 0.0, 1.0e3, "drag on the block, linear and angular (0: none)"),
      Choice("tether.construction", {"multibody", "rigid_chain", "tree"},
             "multibody: Featherstone chain of spherical joints per tether, pinned at both ends; rigid_chain: "
             "rigid bodies joined by point-to-point constraints; tree: one Featherstone tree rooted at the block, "
             "each tether a branch, pinned at its far end only"),
      Int("tether.links", 1, 1000, "rigid links per tether"),
      Pos("tether.mass_kg", "kg", "mass of one whole tether"),
      Pos("tether.radius_m", "m", "collision radius of a link"),
      NonNeg("tether.ground_mu", "", "effective tether-ground friction coefficient"),
      Bool("tether.collide_with_ground", "tether links collide with the ground"),
      Num("tether.damping_1_s", "1/s", 0.0, 1.0e3, "mass-proportional drag on each link (air and internal losses)"),
      Num("tether.link_inertia_scale", "", 1.0, 1.0e6,
          "multiplies each link's rotational inertia, not its mass: light tethers need it to be stable at a "
          "1 ms step (docs/tether-construction.md); statics are unchanged"),
      Bool("tether.spring.enabled", "a stiff spring in series at the block end (thesis set-up 2)"),
      Pos("tether.spring.stiffness_N_m", "N/m", "spring stiffness"),
      NonNeg("tether.spring.damping_N_s_m", "N s/m", "spring damping"),
      Pos("tether.spring.rest_length_m", "m", "spring rest length, taken from the tether's length"),

      Vec3("robot.chassis_size_m", "m", "chassis length (forward), width, height; each > 0"),
      Pos("robot.chassis_mass_kg", "kg", "chassis mass"),
      Pos("robot.wheel_mass_kg", "kg", "mass of each of the four wheels"),
      Pos("robot.wheel_radius_m", "m", "wheel radius"),
      Pos("robot.wheel_width_m", "m", "wheel width"),
      Pos("robot.wheelbase_m", "m", "front to rear axle distance"),
      Pos("robot.track_m", "m", "left to right wheel centre distance"),
      NonNeg("robot.wheel_ground_mu", "", "effective wheel-ground friction coefficient"),
      Vec3("robot.hitch_m", "m", "tether attachment in the robot frame (x forward, z up) from the chassis centre"),
      Pos("robot.max_wheel_torque_N_m", "N m", "torque limit of each wheel motor"),
      Pos("robot.max_wheel_speed_rad_s", "rad/s", "speed limit of each wheel"),
      Pos("robot.max_wheel_accel_rad_s2", "rad/s^2", "wheel speed targets change no faster than this"),

      List("robots", "the robots; each item has the keys robots[].*"),
      Str("robots[].name", "unique robot name", "required"),
      Num("robots[].x_m", "m", -1e3, 1e3, "initial x of the chassis centre", false, "required"),
      Num("robots[].y_m", "m", -1e3, 1e3, "initial y of the chassis centre", false, "=0"),
      Num("robots[].heading_rad", "rad", -10, 10, "initial heading about +z; 0 faces +x", false, "=0"),
      Choice("robots[].drive.mode", {"velocity", "torque"},
             "open-loop drive when control is off: wheel speed targets or wheel torques", "=velocity"),
      Num("robots[].drive.wheel_speed_rad_s", "rad/s", -1e3, 1e3, "velocity mode: all wheels, forward positive",
          false, "=0"),
      Num("robots[].drive.wheel_torque_N_m", "N m", -1e3, 1e3, "torque mode: all wheels, forward positive",
          false, "=0"),
      Choice("robots[].tracker.type", {"velocity", "torque"}, "tension tracker of this robot", tr + "type"),
      NonNeg("robots[].tracker.step_gain_m_N", "m/N", "velocity tracker: step = gain x tension error",
             tr + "step_gain_m_N"),
      NonNeg("robots[].tracker.overshoot_scale", "", "velocity tracker: step scale when tension is too high",
             tr + "overshoot_scale"),
      NonNeg("robots[].tracker.position_gain_1_s", "1/s", "velocity tracker: speed = gain x step",
             tr + "position_gain_1_s"),
      NonNeg("robots[].tracker.kp_N_m_N", "N m/N", "torque tracker: wheel torque per N of tension error",
             tr + "kp_N_m_N"),
      NonNeg("robots[].tracker.kd_N_m_s_N", "N m s/N", "torque tracker: wheel torque per N/s of error rate",
             tr + "kd_N_m_s_N"),
      NonNeg("robots[].tracker.ki_N_m_N_s", "N m/(N s)",
             "torque tracker: wheel torque per N s of tension error integrated outside the tolerance (removes the "
             "steady-state shortfall the robot's own losses leave)",
             tr + "ki_N_m_N_s"),
      NonNeg("robots[].tracker.integral_limit_N", "N", "torque tracker: the integral term's pull stays within +- this",
             tr + "integral_limit_N"),
      NonNeg("robots[].tracker.feedforward", "", "torque tracker: fraction of the holding torque t_des r / 4 fed forward",
             tr + "feedforward"),
      NonNeg("robots[].tracker.speed_damping_N_s_m", "N s/m",
             "torque tracker: pull reduced by this x the robot's own forward speed (from its wheels)", tr + "speed_damping_N_s_m"),
      NonNeg("robots[].tracker.tension_tolerance_N", "N", "the robot stops adjusting inside this error",
             tr + "tension_tolerance_N"),
      NonNeg("robots[].tracker.error_filter_s", "s", "time constant of the measured-tension low-pass filter",
             tr + "error_filter_s"),
      NonNeg("robots[].tracker.steer_gain_1_s", "1/s",
             "velocity tracker: turn rate asked per rad of heading error, so the robot keeps its tether in line behind it",
             tr + "steer_gain_1_s"),
      NonNeg("robots[].tracker.steer_kp_N_m_rad", "N m/rad", "torque tracker: left-right wheel torque difference per rad of heading error",
             tr + "steer_kp_N_m_rad"),
      NonNeg("robots[].tracker.steer_kd_N_m_s_rad", "N m s/rad", "torque tracker: minus this x the robot's turning rate",
             tr + "steer_kd_N_m_s_rad"),

      List("tethers", "the tethers; each item has the keys tethers[].*"),
      Str("tethers[].name", "unique tether name, used in CSV columns", "required"),
      Pos("tethers[].length_m", "m", "nominal length", "required"),
      Vec3("tethers[].block_point_m", "m", "attachment in the block frame, origin at the block centre",
           "required"),
      Choice("tethers[].end.type", {"robot", "fixed", "path", "force"},
             "far end: a robot's hitch, a fixed world point, a world point moved along a path, or a "
             "prescribed force",
             "required"),
      Str("tethers[].end.robot", "end.type robot: the robot's name", ""),
      Vec3("tethers[].end.point_m", "m", "end.type fixed: world point; force: initial far-end position", ""),
      KeyInfo{"tethers[].end.path", ValueKind::kWaypoints, "s, m", 0, 0, false, false, {}, "",
              "end.type path: list of [t_s, x_m, y_m, z_m], linear between, held after the last"},
      Vec3("tethers[].end.force_N", "N", "end.type force: world force on the far end", ""),
      NonNeg("tethers[].end.ramp_s", "s", "end.type force: linear ramp from zero over this time", "=0"),

      NonNeg("sensor.noise_std_N", "N", "Gaussian noise added to each end sensor reading"),
      Pos("output.rate_hz", "Hz", "timeseries.csv rows per simulated second"),
      Bool("output.tether_links", "also write tether_links.csv with link joint positions"),
      Pos("limits.max_speed_m_s", "m/s", "a body faster than this stops the run (exit 3)"),
      Pos("limits.max_stretch", "", "a tether stretched past this fraction stops the run (exit 3)"),
      Pos("limits.max_distance_m", "m", "a body farther than this from the origin stops the run (exit 3)"),

      Bool("control.enabled", "run the grasp controller; robots attached to tethers track its tensions"),
      Pos("control.rate_hz", "Hz", "grasp controller rate"),
      Num("control.target_angle_rad", "rad", -1.5, 1.5,
          "target tilt about the pivot edge (control.tilt_axis; as block_angle_rad: negative tips the top toward -x or -y)"),
      Num("control.target_dx_m", "m", -1e3, 1e3, "target translation of the reference point along world x"),
      Num("control.target_dy_m", "m", -1e3, 1e3, "target translation of the reference point along world y"),
      Num("control.target_yaw_rad", "rad", -3.2, 3.2, "target turn of the block about world +z from its start"),
      Choice("control.tilt_axis", {"x", "y"},
             "the body axis a tilt turns the block in: x in the body x-z plane onto the -x or +x bottom edge (the thesis), y in the y-z plane onto the -y or +y edge; the edge's sign is the tilt's (0: -x or -y)"),
      List("control.path", "waypoints, each a target relative to the start with the keys control.path[].*; the last is the final target (empty: control.target_*)"),
      Num("control.path[].dx_m", "m", -1e3, 1e3, "waypoint: translation of the reference point along world x", false, "=0"),
      Num("control.path[].dy_m", "m", -1e3, 1e3, "waypoint: translation along world y", false, "=0"),
      Num("control.path[].yaw_rad", "rad", -3.2, 3.2, "waypoint: turn about world +z from the start", false, "=0"),
      Num("control.path[].tilt_rad", "rad", -1.5, 1.5, "waypoint: tilt about the pivot edge", false, "=0"),
      Num("control.path[].hold_s", "s", 0.0, 1e6, "waypoint: held inside the tolerances this long before the next", false, "=0"),
      Choice("control.x_reference", {"pivot", "centre"},
             "the point whose x is controlled: the pivot edge or the block centre"),
      Pos("control.accel_time_s", "s", "T in alpha = 4 dtheta / T^2 and a = 4 dx / T^2"),
      Pos("control.angle_tolerance_rad", "rad", "goal tolerance on the angle"),
      Pos("control.x_tolerance_m", "m", "goal tolerance on x"),
      NonNeg("control.min_tension_N", "N", "tensions below this (pushing) are clamped to it"),
      NonNeg("control.pretension_N", "N",
             "take-up: until every tether has measured this once, each is asked for this only (0: off)"),
      Choice("control.hold", {"target", "entry", "gravity"},
             "inside the tolerance: target keeps the rule (stiffness, damping, integral) toward the target; entry the same toward the pose where holding began; gravity only balances gravity (the thesis)"),
      Choice("control.sequence", {"translate_first", "simultaneous"},
             "a rotation with a translation: translate_first slides the block at control.translate_angle_rad and rotates once x is reached; simultaneous does both at once (the thesis)"),
      Num("control.translate_angle_rad", "rad", -1.5, 1.5,
          "translate_first: the tilt held while sliding (as block_angle_rad; the thesis's -0.08 rad lifts the base onto its pivot edge)"),
      NonNeg("control.state_filter_s", "s",
             "time constant of the low-pass on the block's angular rate and x speed (the damping terms) and on the tethers' measured directions (0: none)"),
      Num("control.pivot_friction_use", "", 0.0, 1.0,
          "not sliding: the allocation may rely on this fraction of block.ground_mu at the pivot and asks for the least total tension (0: the frictionless pivot of Example 4, the thesis)"),
      NonNeg("control.stop_after_settled_s", "s",
             "end the run once the block has been inside both tolerances for this long (converged and held; 0: run to duration_s)"),
      Num("control.settle_fraction", "", 0.01, 1.0,
          "holding begins once both errors are within this fraction of their tolerances, and ends when either leaves its tolerance (1: no hysteresis, the thesis)"),
      NonNeg("control.max_angle_rate_rad_s", "rad/s",
             "caps the angle error the rule sees at the value whose stiffness torque equals angle damping x this rate (0: no cap, the thesis)"),
      NonNeg("control.max_x_speed_m_s", "m/s", "the same cap for x, with the x damping (0: no cap)"),
      NonNeg("control.integral_window_rad", "rad", "the integrals grow only while the angle error is within this"),
      NonNeg("control.integral_window_m", "m", "and the x error within this"),
      Choice("control.measured_tension", {"mean", "block_end"},
             "what the trackers compare with the desired tension: the mean of the two end sensors (the thesis) or the block-end sensor"),
      Pos("control.max_tension_N", "N", "tensions above this are clamped to it"),
      Num("control.traction_use", "", 0.0, 1.0,
          "a robot's tether is asked for at most this fraction of what its wheels can pull (wheel-ground mu x robot weight, and the motors' torque over the wheel radius)", true),
      Int("control.friction_facets", 3, 64, "generators of the linearised friction cone at each ground contact"),
      Pos("control.contact_gap_m", "m", "ground contact points up to this gap count as the block's support; points closer than this are one"),
      NonNeg("control.smooth_weight", "", "allocation objective: weight of the sum of |t - t_last| against the total tension (0: least total tension alone)"),
      Pos("control.residual_force_weight", "1/N", "allocation objective: weight of an unmet force against the total tension"),
      Pos("control.residual_moment_weight", "1/(N m)", "allocation objective: weight of an unmet moment against the total tension"),
      NonNeg("control.stall_window_s", "s", "a pose error (in tolerances) that has not fallen over this window while not holding is reported as a stall (0: off)"),
      Num("control.stall_progress", "", 0.0, 1.0, "the fraction the scaled pose error must fall by over the stall window", true),
      Bool("control.refuse_infeasible", "refuse a run up front (exit 2) when the tethers cannot produce the target's motion from the start (tethersim analyze)"),
      NonNeg("control.friction_feedforward", "",
             "while translating, model the pivot as sliding with friction this x block.ground_mu (0: frictionless, the thesis)"),
      NonNeg("control.angle_damping_N_m_s_rad", "N m s/rad", "tau -= this x the block's angular rate (0: the thesis's rule)"),
      NonNeg("control.x_damping_N_s_m", "N s/m", "F_x -= this x the reference point's x velocity (0: the thesis's rule)"),
      NonNeg("control.angle_integral_N_m_rad_s", "N m/(rad s)",
             "integral of the angle error added to tau, grown inside the integral windows (0: the thesis's rule alone)"),
      NonNeg("control.x_integral_N_m_s", "N/(m s)", "integral of the x error added to F_x, grown inside the integral windows (0: the thesis's rule)"),
      NonNeg("control.integral_torque_limit_N_m", "N m", "bound on the integral torque (anti-windup)"),
      NonNeg("control.integral_force_limit_N", "N", "bound on the integral force (anti-windup)"),
      Choice("control.tracker.type", {"velocity", "torque"}, "default tension tracker"),
      NonNeg("control.tracker.step_gain_m_N", "m/N", "default velocity tracker step gain"),
      NonNeg("control.tracker.overshoot_scale", "", "default velocity tracker overshoot scale"),
      NonNeg("control.tracker.position_gain_1_s", "1/s", "default velocity tracker position gain"),
      NonNeg("control.tracker.kp_N_m_N", "N m/N", "default torque tracker proportional gain"),
      NonNeg("control.tracker.kd_N_m_s_N", "N m s/N", "default torque tracker derivative gain"),
      NonNeg("control.tracker.ki_N_m_N_s", "N m/(N s)", "default torque tracker integral gain"),
      NonNeg("control.tracker.integral_limit_N", "N", "default torque tracker integral limit"),
      NonNeg("control.tracker.feedforward", "", "default torque tracker feedforward fraction"),
      NonNeg("control.tracker.speed_damping_N_s_m", "N s/m", "default torque tracker speed damping"),
      NonNeg("control.tracker.tension_tolerance_N", "N", "default tension tolerance"),
      NonNeg("control.tracker.error_filter_s", "s", "default tension filter time constant"),
      NonNeg("control.tracker.steer_gain_1_s", "1/s", "default velocity tracker steering gain"),
      NonNeg("control.tracker.steer_kp_N_m_rad", "N m/rad", "default torque tracker steering gain"),
      NonNeg("control.tracker.steer_kd_N_m_s_rad", "N m s/rad", "default torque tracker steering damping"),
  };
  for (KeyInfo& k : s)
    if (k.fallback == "config") k.fallback = "config:" + k.path;
  return s;
}

std::string KindName(const KeyInfo& k) {
  switch (k.kind) {
    case ValueKind::kNumber: return "number";
    case ValueKind::kInteger: return "integer";
    case ValueKind::kBool: return "bool";
    case ValueKind::kString: return "string";
    case ValueKind::kChoice: {
      std::string s;
      for (const auto& c : k.choices) s += (s.empty() ? "" : " \\| ") + c;
      return s;
    }
    case ValueKind::kVec3: return "[x, y, z]";
    case ValueKind::kWaypoints: return "[[t, x, y, z], ...]";
    case ValueKind::kList: return "list";
  }
  return "";
}

std::string RangeText(const KeyInfo& k) {
  if (k.kind != ValueKind::kNumber && k.kind != ValueKind::kInteger) return "";
  std::ostringstream os;
  os.precision(10);
  const bool has_min = k.min > -1e299, has_max = k.max < 1e299 && k.max != kInf;
  if (has_min && has_max) {
    os << (k.min_open ? "(" : "[") << k.min << ", " << k.max << (k.max_open ? ")" : "]");
  } else if (has_min) {
    os << (k.min_open ? "> " : ">= ") << k.min;
  } else if (has_max) {
    os << "<= " << k.max;
  }
  return os.str();
}

}  // namespace

const std::vector<KeyInfo>& Schema() {
  static const std::vector<KeyInfo> schema = BuildSchema();
  return schema;
}

const KeyInfo* FindKey(const std::string& pattern_path) {
  for (const KeyInfo& k : Schema())
    if (k.path == pattern_path) return &k;
  return nullptr;
}

bool IsKnownPath(const std::string& pattern_path) {
  for (const KeyInfo& k : Schema()) {
    if (k.path == pattern_path) return true;
    if (k.path.size() > pattern_path.size() && k.path.compare(0, pattern_path.size(), pattern_path) == 0 &&
        (k.path[pattern_path.size()] == '.' || k.path[pattern_path.size()] == '['))
      return true;
  }
  return false;
}

std::string SchemaMarkdown() {
  std::ostringstream os;
  os << "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
  for (const KeyInfo& k : Schema()) {
    std::string def;
    if (k.fallback.rfind("config:", 0) == 0) {
      def = ConfigDefaultText(k.fallback.substr(7));
      if (k.fallback.substr(7) != k.path) def += " (from `" + k.fallback.substr(7) + "`)";
    } else if (k.fallback.rfind("=", 0) == 0) {
      def = k.fallback.substr(1);
    } else if (k.fallback == "required") {
      def = "required";
    } else {
      def = "none";
    }
    os << "| `" << k.path << "` | " << KindName(k) << " | " << k.unit << " | " << def << " | "
       << RangeText(k) << " | " << k.description << " |\n";
  }
  return os.str();
}

}  // namespace tethersim
