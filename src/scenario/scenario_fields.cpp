#include "tethersim/scenario/scenario_fields.h"

#include <limits>

namespace tethersim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Declares keys to a visitor. A fallback of "config" means the key of the same
// path in config/*.yaml (the one source of defaults); "=<yaml>" a literal
// (list items only: config/ has no items); "required"; or "" (optional).
class Keys {
 public:
  explicit Keys(FieldVisitor& v) : v_(v) {}

  // The next key is used only if `active`; when used and absent it is
  // required "for " + why.
  Keys& Only(bool active, std::string why) {
    active_ = active;
    why_ = std::move(why);
    return *this;
  }

  void Num(double& x, std::string path, std::string unit, double min, double max, std::string desc,
           bool min_open = false, std::string fallback = "config") {
    KeyInfo k{std::move(path), ValueKind::kNumber, std::move(unit), min, max, min_open, false, {},
              std::move(fallback), std::move(desc)};
    v_.Number(Take(std::move(k)), x);
  }
  void Pos(double& x, std::string path, std::string unit, std::string desc, std::string fallback = "config") {
    Num(x, std::move(path), std::move(unit), 0.0, kInf, std::move(desc), true, std::move(fallback));
  }
  void NonNeg(double& x, std::string path, std::string unit, std::string desc, std::string fallback = "config") {
    Num(x, std::move(path), std::move(unit), 0.0, kInf, std::move(desc), false, std::move(fallback));
  }
  void Int(int& x, std::string path, double min, double max, std::string desc) {
    v_.Integer(Take(IntInfo(std::move(path), min, max, std::move(desc))), x);
  }
  void Unsigned(std::uint64_t& x, std::string path, double min, double max, std::string desc) {
    v_.Unsigned(Take(IntInfo(std::move(path), min, max, std::move(desc))), x);
  }
  void Bool(bool& x, std::string path, std::string desc, std::string fallback = "config") {
    v_.Bool(Take(KeyInfo{std::move(path), ValueKind::kBool, "", 0, 0, false, false, {}, std::move(fallback),
                         std::move(desc)}),
            x);
  }
  void Str(std::string& x, std::string path, std::string desc, std::string fallback) {
    v_.String(Take(KeyInfo{std::move(path), ValueKind::kString, "", 0, 0, false, false, {}, std::move(fallback),
                           std::move(desc)}),
              x);
  }
  template <class E>
  void Choice(E& x, std::string path, const ChoiceTable<E>& table, std::string desc, std::string fallback = "config") {
    KeyInfo k{std::move(path), ValueKind::kChoice, "", 0, 0, false, false, {}, std::move(fallback), std::move(desc)};
    int index = 0;
    for (std::size_t i = 0; i < table.size(); ++i) {
      k.choices.emplace_back(table[i].first);
      if (table[i].second == x) index = static_cast<int>(i);
    }
    v_.Choice(Take(std::move(k)), index);
    x = table[static_cast<std::size_t>(index)].second;
  }
  void Vec3(Eigen::Vector3d& x, std::string path, std::string unit, std::string desc, std::string fallback = "config",
            bool positive = false) {
    KeyInfo k{std::move(path), ValueKind::kVec3, std::move(unit), -kInf, kInf, false, false, {}, std::move(fallback),
              std::move(desc)};
    k.positive = positive;
    v_.Vec3(Take(std::move(k)), x);
  }
  void Waypoints(std::vector<Waypoint>& x, std::string path, std::string unit, std::string desc) {
    v_.Waypoints(Take(KeyInfo{std::move(path), ValueKind::kWaypoints, std::move(unit), 0, 0, false, false, {}, "",
                              std::move(desc)}),
                 x);
  }
  template <class T, class F>
  void List(std::vector<T>& items, std::string path, std::string desc, F visit_item) {
    std::size_t n = items.size();
    const Field f =
        Take(KeyInfo{std::move(path), ValueKind::kList, "", 0, 0, false, false, {}, "=[]", std::move(desc)});
    v_.List(f, n, [&](std::size_t i) {
      if (items.size() <= i) items.resize(i + 1);
      visit_item(items[i]);
    });
    items.resize(n);
  }

 private:
  static KeyInfo IntInfo(std::string path, double min, double max, std::string desc) {
    return KeyInfo{std::move(path), ValueKind::kInteger, "", min, max, false, false, {}, "config", std::move(desc)};
  }
  Field Take(KeyInfo k) {
    Field f{std::move(k), active_, std::move(why_)};
    active_ = true;
    why_.clear();
    return f;
  }

  FieldVisitor& v_;
  bool active_ = true;
  std::string why_;
};

const ChoiceTable<TrackerType>& TrackerTypes() {
  static const ChoiceTable<TrackerType> t = {{"velocity", TrackerType::kVelocity}, {"torque", TrackerType::kTorque}};
  return t;
}

// A tension tracker's gains: control.tracker (the default of every robot) or
// robots[].tracker (fallback: the same key of control.tracker).
void VisitTracker(Keys& k, TrackerConfig& t, const std::string& at, bool per_robot) {
  auto fb = [&](const char* key) { return per_robot ? "config:control.tracker." + std::string(key) : "config"; };
  auto path = [&](const char* key) { return at + key; };
  k.Choice(t.type, path("type"), TrackerTypes(), "tension tracker: wheel speed steps (the thesis) or wheel torques",
           fb("type"));
  k.NonNeg(t.step_gain_m_N, path("step_gain_m_N"), "m/N", "velocity tracker: step = gain x tension error",
           fb("step_gain_m_N"));
  k.NonNeg(t.overshoot_scale, path("overshoot_scale"), "", "velocity tracker: step scale when tension is too high",
           fb("overshoot_scale"));
  k.NonNeg(t.position_gain_1_s, path("position_gain_1_s"), "1/s", "velocity tracker: speed = gain x step",
           fb("position_gain_1_s"));
  k.NonNeg(t.kp_N_m_N, path("kp_N_m_N"), "N m/N", "torque tracker: wheel torque per N of tension error", fb("kp_N_m_N"));
  k.NonNeg(t.kd_N_m_s_N, path("kd_N_m_s_N"), "N m s/N", "torque tracker: wheel torque per N/s of error rate",
           fb("kd_N_m_s_N"));
  k.NonNeg(t.ki_N_m_N_s, path("ki_N_m_N_s"), "N m/(N s)",
           "torque tracker: wheel torque per N s of tension error integrated outside the tolerance (removes the "
           "steady-state shortfall the robot's own losses leave)",
           fb("ki_N_m_N_s"));
  k.NonNeg(t.integral_limit_N, path("integral_limit_N"), "N", "torque tracker: the integral term's pull stays within +- this",
           fb("integral_limit_N"));
  k.NonNeg(t.integral_speed_m_s, path("integral_speed_m_s"), "m/s",
           "torque tracker: the integral grows only while the robot's forward speed is below this, so that it makes up "
           "what a standing robot falls short by and does not wind up while the robot moves (0: at any speed)",
           fb("integral_speed_m_s"));
  k.NonNeg(t.feedforward, path("feedforward"), "", "torque tracker: fraction of the holding torque t_des r / 4 fed forward",
           fb("feedforward"));
  k.NonNeg(t.speed_damping_N_s_m, path("speed_damping_N_s_m"), "N s/m",
           "torque tracker: pull reduced by this x the robot's own forward speed (from its wheels)",
           fb("speed_damping_N_s_m"));
  k.NonNeg(t.tension_tolerance_N, path("tension_tolerance_N"), "N", "the robot stops adjusting inside this error",
           fb("tension_tolerance_N"));
  k.NonNeg(t.error_filter_s, path("error_filter_s"), "s", "time constant of the measured-tension low-pass filter",
           fb("error_filter_s"));
  k.NonNeg(t.steer_gain_1_s, path("steer_gain_1_s"), "1/s",
           "velocity tracker: turn rate asked per rad of heading error, so the robot keeps its tether in line behind it",
           fb("steer_gain_1_s"));
  k.NonNeg(t.steer_kp_N_m_rad, path("steer_kp_N_m_rad"), "N m/rad",
           "torque tracker: left-right wheel torque difference per rad of heading error", fb("steer_kp_N_m_rad"));
  k.NonNeg(t.steer_kd_N_m_s_rad, path("steer_kd_N_m_s_rad"), "N m s/rad", "torque tracker: minus this x the robot's turning rate",
           fb("steer_kd_N_m_s_rad"));
}

// A winch's drum and motor: tether.winch (the default of every winch end) or
// tethers[].end.winch (fallback: the same key of tether.winch). `only` says
// whether the keys are in use (an end of another type does not read them).
void VisitWinch(Keys& k, WinchConfig& w, const std::string& at, bool per_tether, bool only, const std::string& why) {
  static const ChoiceTable<WinchMode> modes = {{"torque", WinchMode::kTorque}, {"speed", WinchMode::kSpeed}};
  auto fb = [&](const char* key) { return per_tether ? "config:tether.winch." + std::string(key) : "config"; };
  auto path = [&](const char* key) { return at + key; };
  k.Only(only, why).Pos(w.drum_radius_m, path("drum_radius_m"), "m", "the tether's radius on the drum: one radian reels in this many metres",
        fb("drum_radius_m"));
  k.Only(only, why).Pos(w.rotor_inertia_kg_m2, path("rotor_inertia_kg_m2"), "kg m^2",
        "the drum's and the motor rotor's inertia about the drum axis (the rotor's through the gearing)",
        fb("rotor_inertia_kg_m2"));
  k.Only(only, why).NonNeg(w.max_torque_N_m, path("max_torque_N_m"), "N m", "the motor's torque limit, both ways", fb("max_torque_N_m"));
  k.Only(only, why).Pos(w.max_speed_rad_s, path("max_speed_rad_s"), "rad/s",
        "the motor's no-load drum speed: in torque mode its torque falls linearly from max_torque_N_m at rest to 0 "
        "at this speed; in speed mode the fastest it is asked to turn (held with up to max_torque_N_m)",
        fb("max_speed_rad_s"));
  k.Only(only, why).NonNeg(w.friction_N_m, path("friction_N_m"), "N m", "Coulomb friction torque of the drum's bearings and gearing",
           fb("friction_N_m"));
  k.Only(only, why).NonNeg(w.brake_torque_N_m, path("brake_torque_N_m"), "N m", "the brake's slipping torque while it is on",
           fb("brake_torque_N_m"));
  k.Only(only, why).Bool(w.brake, path("brake"), "the brake is on from the start", fb("brake"));
  k.Only(only, why).Bool(w.ratchet, path("ratchet"), "a pawl: the drum reels in freely and never pays out", fb("ratchet"));
  k.Only(only, why).NonNeg(w.reel_in_max_m, path("reel_in_max_m"), "m",
           "the straight rope from the chain's far end to the drum's centre at the start, taken from the tether's "
           "length; the drum reels in until the chain's end reaches its rim (at least drum_radius_m)",
           fb("reel_in_max_m"));
  k.Only(only, why).Choice(w.mode, path("mode"), modes, "open-loop command: a motor torque or a drum speed", fb("mode"));
  k.Only(only, why).Num(w.torque_N_m, path("torque_N_m"), "N m", -1e3, 1e3, "torque mode: the motor's torque, reel-in positive (clamped to its limits)",
        false, fb("torque_N_m"));
  k.Only(only, why).Num(w.speed_rad_s, path("speed_rad_s"), "rad/s", -1e4, 1e4,
        "speed mode: the drum's speed, reel-in positive, held with up to max_torque_N_m", false, fb("speed_rad_s"));
  k.Only(only, why).Pos(w.mount_mass_kg, path("mount_mass_kg"), "kg",
           "a drum on a robot (end.winch_robot): the mass of its housing, drum and motor, welded to the chassis at the "
           "hitch (the robot carries it: it adds to its weight and so its traction)",
           fb("mount_mass_kg"));
}

void VisitRobot(Keys& k, RobotSpec& r) {
  static const ChoiceTable<DriveMode> drive_modes = {{"velocity", DriveMode::kVelocity}, {"torque", DriveMode::kTorque}};
  k.Str(r.name, "name", "unique robot name", "required");
  k.Num(r.x_m, "x_m", "m", -1e3, 1e3, "initial x of the chassis centre", false, "required");
  k.Num(r.y_m, "y_m", "m", -1e3, 1e3, "initial y of the chassis centre", false, "=0");
  k.Num(r.heading_rad, "heading_rad", "rad", -10, 10, "initial heading about +z; 0 faces +x", false, "=0");
  k.Choice(r.drive.mode, "drive.mode", drive_modes, "open-loop drive when control is off: wheel speed targets or wheel torques",
           "=velocity");
  k.Num(r.drive.wheel_speed_rad_s, "drive.wheel_speed_rad_s", "rad/s", -1e3, 1e3,
        "velocity mode: all wheels, forward positive", false, "=0");
  k.Num(r.drive.wheel_torque_N_m, "drive.wheel_torque_N_m", "N m", -1e3, 1e3, "torque mode: all wheels, forward positive",
        false, "=0");
  VisitTracker(k, r.tracker, "tracker.", true);
}

void VisitTether(Keys& k, TetherSpec& t) {
  static const ChoiceTable<TetherEndType> end_types = {{"robot", TetherEndType::kRobot},
                                                       {"fixed", TetherEndType::kFixed},
                                                       {"path", TetherEndType::kPath},
                                                       {"force", TetherEndType::kForce},
                                                       {"winch", TetherEndType::kWinch}};
  TetherEnd& e = t.end;
  k.Str(t.name, "name", "unique tether name, used in CSV columns", "required");
  k.Pos(t.length_m, "length_m", "m", "nominal length", "required");
  k.Vec3(t.block_point_m, "block_point_m", "m", "attachment in the block frame, origin at the block centre", "required");
  k.Choice(e.type, "end.type", end_types,
           "far end: a robot's hitch, a fixed world point, a world point moved along a path, a prescribed force, or a "
           "winch's drum (at a fixed world point or mounted on a robot)",
           "required");
  std::string why = "end.type ";
  for (const auto& [name, value] : end_types)
    if (value == e.type) why += name;
  k.Only(e.type == TetherEndType::kRobot, why).Str(e.robot, "end.robot", "end.type robot: the robot's name", "");
  k.Only(e.type == TetherEndType::kWinch, "")
      .Str(e.robot, "end.winch_robot",
           "end.type winch: the robot the drum is mounted on, centred at its hitch (end.point_m is then not read); "
           "absent: the drum stands at end.point_m",
           "");
  const bool fixed_drum = e.type == TetherEndType::kWinch && e.robot.empty();
  k.Only(e.type == TetherEndType::kFixed || e.type == TetherEndType::kForce || fixed_drum,
         fixed_drum ? why + " without end.winch_robot" : why)
      .Vec3(e.point_m, "end.point_m", "m",
            "end.type fixed: world point; force: initial far-end position; winch (without end.winch_robot): the "
            "drum's centre", "");
  k.Only(e.type == TetherEndType::kPath, why)
      .Waypoints(e.path, "end.path", "s, m", "end.type path: list of [t_s, x_m, y_m, z_m], linear between, held after the last");
  k.Only(e.type == TetherEndType::kForce, why).Vec3(e.force_N, "end.force_N", "N", "end.type force: world force on the far end", "");
  k.NonNeg(e.ramp_s, "end.ramp_s", "s", "end.type force: linear ramp from zero over this time", "=0");
  VisitWinch(k, e.winch, "end.winch.", true, e.type == TetherEndType::kWinch, why);
}

void VisitWaypoint(Keys& k, PoseTarget& w) {
  k.Num(w.dx_m, "dx_m", "m", -1e3, 1e3, "waypoint: translation of the reference point along world x", false, "=0");
  k.Num(w.dy_m, "dy_m", "m", -1e3, 1e3, "waypoint: translation along world y", false, "=0");
  k.Num(w.yaw_rad, "yaw_rad", "rad", -100.0, 100.0, "waypoint: turn about world +z from the start (not wrapped: 6.283 is a full turn)", false, "=0");
  k.Num(w.tilt_rad, "tilt_rad", "rad", -3.1, 3.1, "waypoint: tilt about the pivot edge (beyond +-pi/2: a body that rolls)", false, "=0");
  k.Num(w.hold_s, "hold_s", "s", 0.0, 1e6, "waypoint: held inside the tolerances this long before the next", false, "=0");
}

void VisitControl(Keys& k, ControlConfig& c) {
  static const ChoiceTable<TiltAxis> tilt_axes = {{"x", TiltAxis::kX}, {"y", TiltAxis::kY}};
  static const ChoiceTable<XReference> references = {{"pivot", XReference::kPivot}, {"centre", XReference::kCentre}};
  static const ChoiceTable<HoldMode> holds = {{"target", HoldMode::kTarget}, {"entry", HoldMode::kEntry},
                                              {"gravity", HoldMode::kGravity}};
  static const ChoiceTable<Sequence> sequences = {{"translate_first", Sequence::kTranslateFirst},
                                                  {"simultaneous", Sequence::kSimultaneous}};
  static const ChoiceTable<bool> measured = {{"mean", false}, {"block_end", true}};
  k.Bool(c.enabled, "control.enabled", "run the grasp controller; robots attached to tethers track its tensions");
  k.Pos(c.rate_hz, "control.rate_hz", "Hz", "grasp controller rate");
  k.Num(c.target_angle_rad, "control.target_angle_rad", "rad", -3.1, 3.1,
        "target tilt about the pivot edge (control.tilt_axis; as block_angle_rad: negative tips the top toward -x or -y); "
        "beyond +-pi/2 only a body that rolls (a lying cylinder) gets there");
  k.Num(c.target_dx_m, "control.target_dx_m", "m", -1e3, 1e3, "target translation of the reference point along world x");
  k.Num(c.target_dy_m, "control.target_dy_m", "m", -1e3, 1e3, "target translation of the reference point along world y");
  k.Num(c.target_yaw_rad, "control.target_yaw_rad", "rad", -100.0, 100.0, "target turn of the block about world +z from its start (not wrapped: 6.283 is a full turn)");
  k.Choice(c.tilt_axis, "control.tilt_axis", tilt_axes,
           "the body axis a tilt turns the block in: x in the body x-z plane onto the -x or +x bottom edge (the thesis), y in "
           "the y-z plane onto the -y or +y edge; the edge's sign is the tilt's (0: -x or -y)");
  k.List(c.path, "control.path",
         "waypoints, each a target relative to the start with the keys control.path[].*; the last is the final target "
         "(empty: control.target_*)",
         [&](PoseTarget& w) { VisitWaypoint(k, w); });
  k.Num(c.max_turn_step_rad, "control.max_turn_step_rad", "rad", 0.1, 3.0,
        "a target (or waypoint) whose turn about z lies further round than this is steered toward this much at a time, "
        "following the object's turn unwrapped, so that turns of half a revolution or more (2 pi: a full one) are made "
        "the way they are asked");
  k.Choice(c.x_reference, "control.x_reference", references,
           "the point whose x is controlled: the pivot edge or the block centre");
  k.Pos(c.accel_time_s, "control.accel_time_s", "s", "T in alpha = 4 dtheta / T^2 and a = 4 dx / T^2");
  k.NonNeg(c.tip_stiffness_ratio, "control.tip_stiffness_ratio", "",
           "the tip guard's stiffness: on an edge near the balance angle (in full within control.tip_guard_rad of it, "
           "fading to none at twice that) the rule's stiffness about the edge (4 I / T^2) is raised to at least this x "
           "gravity's tipping stiffness there (m g x the centre of mass's height over the edge) (0: the rule alone)");
  k.NonNeg(c.tip_guard_rad, "control.tip_guard_rad", "rad",
           "the tip guard: while the block is on an edge within this angle of its balance angle, a slide or turn of the "
           "support the tethers cannot pay for without a residual is not asked (the support is held, the tilt balanced); "
           "and analyze asks the tethers of a tilt whose angle tolerance reaches past the balance angle to bring the block "
           "back from this far beyond the tolerance's far edge (0: no guard; docs/control.md)");
  k.Pos(c.angle_tolerance_rad, "control.angle_tolerance_rad", "rad", "goal tolerance on the angle");
  k.Pos(c.x_tolerance_m, "control.x_tolerance_m", "m", "goal tolerance on x");
  k.NonNeg(c.min_tension_N, "control.min_tension_N", "N", "tensions below this (pushing) are clamped to it");
  k.NonNeg(c.pretension_N, "control.pretension_N", "N",
           "take-up: until every tether has measured this once, each is asked for this only (0: off)");
  k.Choice(c.hold, "control.hold", holds,
           "inside the tolerance: target keeps the rule (stiffness, damping, integral) toward the target; entry the same "
           "toward the pose where holding began; gravity only balances gravity (the thesis)");
  k.Choice(c.sequence, "control.sequence", sequences,
           "a rotation with a translation: translate_first slides the block at control.translate_angle_rad and rotates "
           "once x is reached; simultaneous does both at once (the thesis)");
  k.Num(c.translate_angle_rad, "control.translate_angle_rad", "rad", -1.5, 1.5,
        "translate_first: the tilt held while sliding (as block_angle_rad; the thesis's -0.08 rad lifts the base onto its "
        "pivot edge)");
  k.NonNeg(c.state_filter_s, "control.state_filter_s", "s",
           "time constant of the low-pass on the block's angular rate and x speed (the damping terms) and on the tethers' "
           "measured directions (0: none)");
  k.Num(c.pivot_friction_use, "control.pivot_friction_use", "", 0.0, 1.0,
        "not sliding: the allocation may rely on this fraction of block.ground_mu at the pivot and asks for the least total "
        "tension (0: the frictionless pivot of Example 4, the thesis)");
  k.NonNeg(c.settle_hold_s, "control.settle_hold_s", "s",
           "a run has converged when the block entered both tolerances of the final target at settle_time_s and stayed "
           "inside them to the end, at least this long");
  k.NonNeg(c.stop_after_settled_s, "control.stop_after_settled_s", "s",
           "end the run once the block has been inside both tolerances for this long (converged and held; 0: run to "
           "duration_s)");
  k.Num(c.settle_fraction, "control.settle_fraction", "", 0.01, 1.0,
        "holding begins once both errors are within this fraction of their tolerances, and ends when either leaves its "
        "tolerance (1: no hysteresis, the thesis)");
  k.NonNeg(c.max_angle_rate_rad_s, "control.max_angle_rate_rad_s", "rad/s",
           "caps the angle error the rule sees at the value whose stiffness torque equals angle damping x this rate (0: no "
           "cap, the thesis)");
  k.NonNeg(c.max_x_speed_m_s, "control.max_x_speed_m_s", "m/s", "the same cap for x, with the x damping (0: no cap)");
  k.NonNeg(c.integral_window_rad, "control.integral_window_rad", "rad", "the integrals grow only while the angle error is within this");
  k.NonNeg(c.integral_window_m, "control.integral_window_m", "m", "and the x error within this");
  k.Choice(c.track_block_end, "control.measured_tension", measured,
           "what the trackers compare with the desired tension: the mean of the two end sensors (the thesis) or the "
           "block-end sensor");
  k.Pos(c.max_tension_N, "control.max_tension_N", "N", "tensions above this are clamped to it");
  k.Num(c.traction_use, "control.traction_use", "", 0.0, 1.0,
        "a robot's tether is asked for at most this fraction of what its wheels can pull (wheel-ground mu x robot weight, "
        "and the motors' torque over the wheel radius)",
        true);
  k.Int(c.friction_facets, "control.friction_facets", 3, 64, "generators of the linearised friction cone at each ground contact");
  k.Pos(c.contact_gap_m, "control.contact_gap_m", "m",
        "ground contact points up to this gap count as the block's support; points closer than this are one");
  static const ChoiceTable<LpSolverType> lp_solvers = {{"clp", LpSolverType::kClp}, {"glpk", LpSolverType::kGlpk}};
  k.Choice(c.lp_solver, "control.lp_solver", lp_solvers,
           "the simplex code that solves the tension allocation: COIN-OR CLP or GLPK (docs/control.md compares them)");
  k.NonNeg(c.smooth_weight, "control.smooth_weight", "",
           "allocation objective: weight of the sum of |t - t_last| against the total tension (0: least total tension alone)");
  k.Pos(c.residual_force_weight, "control.residual_force_weight", "1/N", "allocation objective: weight of an unmet force against the total tension");
  k.Pos(c.residual_moment_weight, "control.residual_moment_weight", "1/(N m)",
        "allocation objective: weight of an unmet moment against the total tension");
  k.NonNeg(c.stall_window_s, "control.stall_window_s", "s",
           "a pose error (in units of the band to enter: the tolerances at the last waypoint, settle_fraction of them "
           "before) that has not fallen over this window while outside that band and not holding is a stall (0: off)");
  k.Num(c.stall_progress, "control.stall_progress", "", 0.0, 1.0,
        "the fraction the scaled pose error must fall by over the stall window", true);
  k.Bool(c.refuse_infeasible, "control.refuse_infeasible",
         "refuse a run up front (exit 2) when the tethers cannot produce the target's motion from the start (tethersim analyze)");
  k.NonNeg(c.friction_feedforward, "control.friction_feedforward", "",
           "while translating, model the pivot as sliding with friction this x block.ground_mu (0: frictionless, the thesis)");
  k.NonNeg(c.angle_damping_N_m_s_rad, "control.angle_damping_N_m_s_rad", "N m s/rad",
           "tau -= this x the block's angular rate (0: the thesis's rule)");
  k.NonNeg(c.x_damping_N_s_m, "control.x_damping_N_s_m", "N s/m",
           "F_x -= this x the reference point's x velocity (0: the thesis's rule)");
  k.NonNeg(c.angle_integral_N_m_rad_s, "control.angle_integral_N_m_rad_s", "N m/(rad s)",
           "integral of the angle error added to tau, grown inside the integral windows (0: the thesis's rule alone)");
  k.NonNeg(c.x_integral_N_m_s, "control.x_integral_N_m_s", "N/(m s)",
           "integral of the x error added to F_x, grown inside the integral windows (0: the thesis's rule)");
  k.NonNeg(c.integral_torque_limit_N_m, "control.integral_torque_limit_N_m", "N m", "bound on the integral torque (anti-windup)");
  k.NonNeg(c.integral_force_limit_N, "control.integral_force_limit_N", "N", "bound on the integral force (anti-windup)");
  VisitTracker(k, c.tracker, "control.tracker.", false);
  static const ChoiceTable<WinchTrackerType> winch_trackers = {{"torque", WinchTrackerType::kTorque},
                                                               {"speed", WinchTrackerType::kSpeed}};
  WinchTrackerConfig& wt = c.winch_tracker;
  k.Choice(wt.type, "control.winch_tracker.type", winch_trackers,
           "winch tension tracker: the drum torque (desired tension x drum radius, plus PI on the error) or the drum "
           "speed (proportional to the error)");
  k.NonNeg(wt.kp, "control.winch_tracker.kp", "N/N", "torque: extra pull per N of tension error");
  k.NonNeg(wt.ki_1_s, "control.winch_tracker.ki_1_s", "1/s", "torque: extra pull per N s of integrated tension error");
  k.NonNeg(wt.integral_limit_N, "control.winch_tracker.integral_limit_N", "N", "torque: the integral's pull stays within +- this");
  k.NonNeg(wt.speed_gain_rad_s_N, "control.winch_tracker.speed_gain_rad_s_N", "rad/(s N)",
           "speed: drum speed, reel-in, per N of tension error");
  k.Pos(wt.max_accel_rad_s2, "control.winch_tracker.max_accel_rad_s2", "rad/s^2",
        "speed: the commanded drum speed changes no faster than this (as robot.max_wheel_accel_rad_s2)");
  k.NonNeg(wt.error_filter_s, "control.winch_tracker.error_filter_s", "s", "low-pass time constant on the measured tension");
  k.NonNeg(c.winch_robot_hold.gain_1_s, "control.winch_robot_hold.gain_1_s", "1/s",
           "a robot carrying a winch (end.winch_robot) drives back to where it started: forward speed = this x its "
           "displacement along its heading (0: it keeps robots[].drive)");
  k.NonNeg(c.winch_robot_hold.steer_gain_1_s, "control.winch_robot_hold.steer_gain_1_s", "1/s",
           "and turns back to its starting heading: turning rate = this x the heading error");
  RepositionConfig& rp = c.reposition;
  k.Bool(rp.enabled, "control.reposition.enabled",
         "each velocity-tracked robot drives around its tether's attachment to keep the bearing its tether had at the start "
         "in the object's yaw frame, so that the team's geometry relative to the object is kept through any turn or slide "
         "(torque-tracked robots keep their places, and analyze judges them there)");
  k.NonNeg(rp.bearing_gain_1_s, "control.reposition.bearing_gain_1_s", "1/s",
           "tangential speed asked of a robot per m of its horizontal tether length and rad of bearing error beyond the "
           "dead band");
  k.NonNeg(rp.deadband_rad, "control.reposition.deadband_rad", "rad", "bearing errors within this ask for no motion");
  k.NonNeg(rp.max_speed_m_s, "control.reposition.max_speed_m_s", "m/s", "the tangential speed asked is at most this");
  k.Num(rp.max_heading_offset_rad, "control.reposition.max_heading_offset_rad", "rad", 0.0, 3.0,
        "a robot heads along its desired velocity (radial from the tension, tangential from the "
        "bearing), leaving its tether's line by at most this");
  k.Pos(rp.tension_band_N, "control.reposition.tension_band_N", "N",
        "tracking the tension comes first: the tangential motion fades linearly to none as the measured tension rises "
        "from its desired value plus the tracker's tolerance by this much (a robot moving around the object must not drag it)");
  k.NonNeg(rp.max_lag_rad, "control.reposition.max_lag_rad", "rad",
           "the object turns no faster than its robots can follow: the yaw error the wrench rule sees is scaled by "
           "1 - (the largest bearing error beyond the dead band) / (this - the dead band), so no further turn is asked "
           "while a robot lags its station by this much (0: no limit)");
  k.Pos(rp.heading_speed_m_s, "control.reposition.heading_speed_m_s", "m/s",
        "the heading offset is atan2(tangential speed, radial speed + this): a robot that need not "
        "move along its tether turns toward its tangential motion, fully once that is faster than this");
}

}  // namespace

const ChoiceTable<SolverType>& SolverTypeChoices() {
  static const ChoiceTable<SolverType> t = {{"sequential_impulse", SolverType::kSequentialImpulse},
                                            {"nncg", SolverType::kNncg},
                                            {"dantzig", SolverType::kDantzig},
                                            {"lemke", SolverType::kLemke},
                                            {"pgs", SolverType::kPgs}};
  return t;
}

const ChoiceTable<TetherConstruction>& TetherConstructionChoices() {
  static const ChoiceTable<TetherConstruction> t = {{"multibody", TetherConstruction::kMultibody},
                                                    {"rigid_chain", TetherConstruction::kRigidChain},
                                                    {"tree", TetherConstruction::kTree}};
  return t;
}

const ChoiceTable<BlockBody>& BlockBodyChoices() {
  static const ChoiceTable<BlockBody> t = {{"auto", BlockBody::kAuto}, {"rigid", BlockBody::kRigid}, {"multibody", BlockBody::kMultibody}};
  return t;
}

const ChoiceTable<ObjectShape>& ObjectShapeChoices() {
  static const ChoiceTable<ObjectShape> t = {{"box", ObjectShape::kBox}, {"cylinder", ObjectShape::kCylinder}, {"mesh", ObjectShape::kMesh}};
  return t;
}

const ChoiceTable<BodyAxis>& BodyAxisChoices() {
  static const ChoiceTable<BodyAxis> t = {{"x", BodyAxis::kX}, {"y", BodyAxis::kY}, {"z", BodyAxis::kZ}};
  return t;
}

void VisitScenario(FieldVisitor& v, Scenario& s) {
  Keys k(v);
  k.Str(s.name, "name", "scenario name, written to summary.json", "=unnamed");
  k.Str(s.description, "description", "free text", "=''");
  k.Pos(s.duration_s, "duration_s", "s", "simulated time of a run");
  k.Unsigned(s.seed, "seed", 0, 9.007199254740992e15, "seed of the sensor noise generator");
  k.Pos(s.gravity_m_s2, "gravity_m_s2", "m/s^2", "gravity along world -z");
  k.Bool(s.ground_enabled, "ground.enabled", "an infinite ground plane at z = 0");

  SolverConfig& so = s.solver;
  k.Num(so.time_step_s, "solver.time_step_s", "s", 1e-6, 0.1, "fixed physics time step");
  k.Int(so.iterations, "solver.iterations", 1, 10000,
        "constraint solver iterations per step; with direct_pins the tethers' pins are exact in each, and the "
        "iterations are the contacts' and joints': 10 hold the tethers and static friction, 50 solve out a body's "
        "redundant ground contacts and a winch's rows to 1e-6 (docs/tether-construction.md, direct pins)");
  k.NonNeg(so.residual_threshold, "solver.residual_threshold", "(m/s)^2",
           "the solver stops early once its squared velocity residual is below this (0: always all iterations)");
  k.NonNeg(so.force_tolerance_N, "solver.force_tolerance_N", "N",
           "the iterative solver (sequential_impulse, multibody world) stops a step's iterations once no row's impulse "
           "changed in the last one by more than this times time_step_s (N m for a joint's angular rows; 0: always all "
           "iterations); without every row warm-started from its whole last impulse (complete and articulated warm "
           "starting, both factors 1) what it leaves undone leaks and held bodies creep; 1e-4 is the measured value "
           "(docs/tether-construction.md, the early exit)");
  k.Choice(so.type, "solver.type", SolverTypeChoices(), "Bullet constraint solver; dantzig, lemke, pgs are the MLCP solvers");
  k.Bool(so.split_impulse, "solver.split_impulse", "split-impulse position correction");
  k.Num(so.warmstarting_factor, "solver.warmstarting_factor", "", 0.0, 1.0,
        "share of the last step's impulse each contact starts from, and with articulated or complete warm starting "
        "each pin and friction row (Bullet's own default is 0.85, with which held bodies creep)");
  k.Bool(so.articulated_warmstarting, "solver.articulated_warmstarting",
         "multibody rows (tether pins, multibody contacts) start from the last step's impulses too, at warmstarting_factor "
         "(Bullet's own warm start misses a pin's rigid end, a robot's chassis; this applies it there too); with the "
         "iterative solvers (sequential_impulse, nncg) in a multibody world (not rigid_chain) only");
  k.Bool(so.complete_warmstarting, "solver.complete_warmstarting",
         "every friction row (at warmstarting_factor) and every joint row, the robots' wheel hinges (at "
         "joint_warmstarting_factor), starts from the last step's impulse too (Bullet 3.24 starts them from zero, so "
         "that held bodies creep; with articulated warm starting and warmstarting_factor 1 they stop, "
         "docs/tether-construction.md, static friction); with the iterative solvers (sequential_impulse, nncg) in a "
         "multibody world (not rigid_chain) only");
  k.Num(so.joint_warmstarting_factor, "solver.joint_warmstarting_factor", "", 0.0, 1.0,
        "with complete_warmstarting, the share of the last step's impulse each joint row starts from; below 1 the "
        "internal stress among a robot's redundant wheel hinges dies away, but what it drops leaks: at 10 "
        "iterations 0.8 lets standing robots creep 9 um/s (docs/tether-construction.md)");
  k.Bool(so.isotropic_friction, "solver.isotropic_friction",
         "the two friction rows of each multibody contact (a multibody block, tether links) take one step size, so that "
         "sliding friction opposes the slip in every direction; Bullet's own rows take a step each, which turns a body "
         "sliding obliquely to the world's axes (docs/control.md, ground friction); with solver.type sequential_impulse "
         "and a multibody world (not rigid_chain) only: the MLCP solvers and rigid bodies keep Bullet's rows");
  k.Bool(so.direct_pins, "solver.direct_pins",
         "the tethers' end pins (and winch welds) are solved together and exactly in each iteration, against the other "
         "rows' current impulses (a dense LDL^T factorisation of their coupling, once per step), instead of row by row, "
         "so that the few iterations the contacts and joints need leave no pin error; read by solver.type "
         "sequential_impulse with tether.construction multibody or tree (the MLCP solvers solve every row directly "
         "already; rigid_chain is Bullet's own solver) (docs/tether-construction.md, direct pins)");
  k.Num(so.erp, "solver.erp", "", 0.0, 1.0, "error reduction of Bullet's typed joints: the robots' wheel hinges and the rigid_chain links", true);
  k.Num(so.pin_erp, "solver.pin_erp", "", 0.0, 1.0,
        "error reduction of the multibody constraints, the tethers' end pins (multibody and tree constructions, "
        "iterative solvers sequential_impulse and nncg; the MLCP solvers use solver.erp); solved directly "
        "(direct_pins) they ring at 0.2 in one paper scene at 10 iterations; iterated row by row (direct_pins "
        "false) and warm-started from the whole last impulse they ring above about 0.02: set 0.02 there "
        "(docs/tether-construction.md)",
        true);
  k.Num(so.contact_erp, "solver.contact_erp", "", 0.0, 1.0, "contact error reduction parameter", true);

  BlockConfig& b = s.block;
  k.Choice(b.shape, "block.shape", ObjectShapeChoices(),
           "box: of block.size_m; cylinder: the one inscribed in block.size_m along block.cylinder_axis (the other two "
           "extents are its diameter); mesh: the solid in block.mesh_file, each mesh in it a convex part");
  const std::string not_mesh = "block.shape box or cylinder";
  k.Only(b.shape != ObjectShape::kMesh, not_mesh)
      .Vec3(b.size_m, "block.size_m", "m", "block extents x (pulling direction), y (depth), z (height); each > 0", "config", true);
  k.Pos(b.mass_kg, "block.mass_kg", "kg", "block mass");
  k.NonNeg(b.ground_mu, "block.ground_mu", "", "effective block-ground friction coefficient");
  k.Num(b.x_m, "block.x_m", "m", -1e3, 1e3, "initial x of the block's centre");
  k.Num(b.y_m, "block.y_m", "m", -1e3, 1e3, "initial y of the block's centre");
  k.Num(b.yaw_rad, "block.yaw_rad", "rad", -3.2, 3.2, "initial heading of the block about world +z");
  k.Num(b.z_m, "block.z_m", "m", 0.0, 1e3, "initial height of the resting bottom edge (0: on the ground)");
  k.Num(b.angle_rad, "block.angle_rad", "rad", -1.5707963267948966, 1.5707963267948966,
        "initial tilt about the body y axis after the yaw (negative tips the top toward -x), resting on the bottom edge");
  k.Num(b.angle_y_rad, "block.angle_y_rad", "rad", -1.5707963267948966, 1.5707963267948966,
        "initial tilt about the body -x axis after the yaw, as control.tilt_axis y's tilt (negative tips the top toward "
        "-y), resting on that bottom edge");
  k.Num(b.damping_1_s, "block.damping_1_s", "1/s", 0.0, 1.0e3, "drag on the block, linear and angular (0: none)");
  k.Choice(b.body, "block.body", BlockBodyChoices(),
           "multibody: the base of a Featherstone multibody, whose ground friction is isotropic (a cone, with "
           "solver.isotropic_friction); rigid: a Bullet rigid body, whose ground friction is not: pulled obliquely to the "
           "world axes it broke away up to 11 % late and turned (docs/control.md, ground friction); auto: multibody with "
           "tether.construction multibody or tree, rigid with rigid_chain");
  k.Choice(b.cylinder_axis, "block.cylinder_axis", BodyAxisChoices(),
           "shape cylinder: the body axis along the cylinder's axis: z stands it on its base, x or y lays it on its side "
           "(y rolls it along x when it tilts about y, tilt_axis x)");
  k.Int(b.cylinder_sides, "block.cylinder_sides", 8, 1024,
        "shape cylinder: a multiple of 4: faces of the prism inscribed in the cylinder that stands for it where the controller plans on "
        "vertices (its support at the start, the feasibility check, the drawings); the physics uses the true cylinder");
  k.Str(b.mesh_file, "block.mesh_file",
        "shape mesh: the mesh file (OBJ, STL, PLY, OFF...), relative to the file that names it (a scenario or sweep "
        "file; from --set: to the working directory), read alone (no material or buffer files beside it); each mesh in it (an OBJ "
        "object or group) is a closed convex part, and the parts do not overlap; the body frame's origin is the solid's "
        "centroid, its axes the file's",
        "config");
  k.Vec3(b.inertia_kg_m2, "block.inertia_kg_m2", "kg m^2",
         "the inertia about the centre of mass, as its moments about the body's x, y and z axes (no products of "
         "inertia): [0, 0, 0] computes it from the shape and block.mass_kg (a mesh's with its products); else each > 0 "
         "and each at most the sum of the other two");
  k.Pos(b.mesh_scale, "block.mesh_scale", "", "shape mesh: the file's coordinates times this are metres (0.001 for millimetres)");

  TetherModel& t = s.tether;
  k.Choice(t.construction, "tether.construction", TetherConstructionChoices(),
           "multibody: Featherstone chain of spherical joints per tether, pinned at both ends; rigid_chain: rigid bodies "
           "joined by point-to-point constraints; tree: one Featherstone tree rooted at the block, each tether a branch, "
           "pinned at its far end only");
  k.Int(t.links, "tether.links", 1, 1000, "rigid links per tether");
  k.Pos(t.mass_kg, "tether.mass_kg", "kg", "mass of one whole tether");
  k.Pos(t.radius_m, "tether.radius_m", "m", "collision radius of a link");
  k.NonNeg(t.ground_mu, "tether.ground_mu", "", "effective tether-ground friction coefficient");
  k.Bool(t.collide_with_ground, "tether.collide_with_ground", "tether links collide with the ground");
  k.Num(t.damping_1_s, "tether.damping_1_s", "1/s", 0.0, 1.0e3, "mass-proportional drag on each link (air and internal losses)");
  k.Num(t.link_inertia_scale, "tether.link_inertia_scale", "", 1.0, 1.0e6,
        "multiplies each link's rotational inertia, not its mass (statics are unchanged); the floor of "
        "stable_tension_N raises a light or short link's further, to what the time step needs "
        "(docs/tether-construction.md)");
  k.NonNeg(t.stable_tension_N, "tether.stable_tension_N", "N",
           "the tension at which each link is kept stable at the time step: the chain's fastest transverse mode under "
           "tension T (neighbouring links turning against each other) turns omega dt = dt sqrt(T l / I) per step (l a "
           "link's length, I its transverse rotational inertia), and a light or short link's moments are raised, never "
           "lowered, until that is at most stable_mode_phase_rad at this T (the mass and every static force unchanged; "
           "docs/tether-construction.md, light and long tethers); 0: off, the links' own inertia times "
           "link_inertia_scale");
  k.Num(t.stable_mode_phase_rad, "tether.stable_mode_phase_rad", "rad", 1.0e-3, 2.0,
        "the largest turn of a link's fastest transverse mode per time step at stable_tension_N");
  k.Bool(t.spring.enabled, "tether.spring.enabled", "a stiff spring in series at the block end (thesis set-up 2)");
  k.Pos(t.spring.stiffness_N_m, "tether.spring.stiffness_N_m", "N/m", "spring stiffness");
  k.NonNeg(t.spring.damping_N_s_m, "tether.spring.damping_N_s_m", "N s/m", "spring damping");
  k.Pos(t.spring.rest_length_m, "tether.spring.rest_length_m", "m", "spring rest length, taken from the tether's length");
  VisitWinch(k, t.winch, "tether.winch.", false, true, "");

  RobotModel& m = s.robot;
  k.Vec3(m.chassis_size_m, "robot.chassis_size_m", "m", "chassis length (forward), width, height; each > 0", "config", true);
  k.Pos(m.chassis_mass_kg, "robot.chassis_mass_kg", "kg", "chassis mass");
  k.Pos(m.wheel_mass_kg, "robot.wheel_mass_kg", "kg", "mass of each of the four wheels");
  k.Pos(m.wheel_radius_m, "robot.wheel_radius_m", "m", "wheel radius");
  k.Pos(m.wheel_width_m, "robot.wheel_width_m", "m", "wheel width");
  k.Pos(m.wheelbase_m, "robot.wheelbase_m", "m", "front to rear axle distance");
  k.Pos(m.track_m, "robot.track_m", "m", "left to right wheel centre distance");
  k.NonNeg(m.wheel_ground_mu, "robot.wheel_ground_mu", "", "effective wheel-ground friction coefficient");
  k.Vec3(m.hitch_m, "robot.hitch_m", "m", "tether attachment in the robot frame (x forward, z up) from the chassis centre");
  k.Pos(m.max_wheel_torque_N_m, "robot.max_wheel_torque_N_m", "N m", "torque limit of each wheel motor");
  k.Pos(m.max_wheel_speed_rad_s, "robot.max_wheel_speed_rad_s", "rad/s", "speed limit of each wheel");
  k.Pos(m.max_wheel_accel_rad_s2, "robot.max_wheel_accel_rad_s2", "rad/s^2", "wheel speed targets change no faster than this");

  k.List(s.robots, "robots", "the robots; each item has the keys robots[].*", [&](RobotSpec& r) { VisitRobot(k, r); });
  k.List(s.tethers, "tethers", "the tethers; each item has the keys tethers[].*", [&](TetherSpec& ts) { VisitTether(k, ts); });

  k.NonNeg(s.sensor.noise_std_N, "sensor.noise_std_N", "N", "Gaussian noise added to each end sensor reading");
  k.Pos(s.output.rate_hz, "output.rate_hz", "Hz",
        "timeseries.csv (and tether_links.csv) rows per simulated second: every n-th physics step is sampled, not averaged");
  k.Bool(s.output.timeseries, "output.timeseries",
         "write timeseries.csv; false keeps the summary only (summary.json, scene.json, resolved_scenario.yaml)");
  k.Bool(s.output.tether_links, "output.tether_links", "also write tether_links.csv with link joint positions");
  k.Bool(s.output.compress, "output.compress",
         "write the CSVs gzip-compressed: timeseries.csv.gz, tether_links.csv.gz (the same bytes inside)");
  k.Pos(s.limits.max_speed_m_s, "limits.max_speed_m_s", "m/s", "a body faster than this stops the run (exit 3)");
  k.Pos(s.limits.max_stretch, "limits.max_stretch", "", "a tether stretched past this fraction stops the run (exit 3)");
  k.Pos(s.limits.max_distance_m, "limits.max_distance_m", "m", "a body farther than this from the origin stops the run (exit 3)");

  VisitControl(k, s.control);

  PlanConfig& p = s.plan;
  k.Bool(p.before_run, "plan.before_run",
         "tethersim run plans the robots' attachments and starts first (as plan-attachments) and runs the plan, so "
         "that a sweep can vary the task itself; no feasible set: exit 4 and nothing written. The run folder's "
         "resolved_scenario.yaml is the plan, with this false");
  k.Int(p.robots, "plan.robots", 0, 64,
        "plan-attachments: robots to place, each with one tether (0: as many as the scenario's tethers with a robot end)");
  k.Pos(p.surface_spacing_m, "plan.surface_spacing_m", "m",
        "plan-attachments: candidate attachment points lie on a grid of about this spacing on each face of the object");
  k.NonNeg(p.min_height_m, "plan.min_height_m", "m",
           "plan-attachments: candidate attachments are at least this high above the object's lowest point at the start");
  k.Int(p.azimuths, "plan.azimuths", 1, 360,
        "plan-attachments: robot directions tried around each attachment, evenly spaced from the block's yaw (block.yaw_rad)");
  k.Pos(p.robot_distance_min_m, "plan.robot_distance_min_m", "m",
        "plan-attachments: the least horizontal distance from an attachment to its robot's hitch");
  k.Pos(p.robot_distance_max_m, "plan.robot_distance_max_m", "m",
        "plan-attachments: the greatest (at least plan.robot_distance_min_m)");
  k.Int(p.robot_distance_steps, "plan.robot_distance_steps", 1, 100,
        "plan-attachments: distances tried, evenly from the least to the greatest (1: the least)");
  k.NonNeg(p.clearance_m, "plan.clearance_m", "m",
           "plan-attachments: the gap kept between a robot's footprint (its bounding circle) and the object's, and "
           "between two robots'");
  k.NonNeg(p.tether_clearance_m, "plan.tether_clearance_m", "m",
           "plan-attachments: a tether's straight line keeps this plus tether.radius_m from the object's surface, past the "
           "cone of plan.tether_departure_rad at its attachment");
  k.Num(p.tether_departure_rad, "plan.tether_departure_rad", "rad", 0.0, 1.5707963267948966,
        "plan-attachments: near its attachment a tether's line leaves every face at least this steeply (a point at distance "
        "d keeps d sin(this) from the object, up to plan.tether_clearance_m plus the tether's radius)");
  k.Num(p.slack, "plan.slack", "", 0.0, 1.0, "plan-attachments: each tether's length is its straight distance x (1 + this)");
  k.Int(p.restarts, "plan.restarts", 0, 1000,
        "plan-attachments: random starting sets (from seed) searched besides the evenly spaced one");
  k.Int(p.rounds, "plan.rounds", 1, 1000, "plan-attachments: passes over the robots at most, per starting set");
  k.NonNeg(p.neighbour_spacings, "plan.neighbour_spacings", "",
           "plan-attachments: a pair of robots moves together to attachments within this many plan.surface_spacing_m of "
           "their own (and one step of direction and distance; 0: pair moves change direction and distance only)");
  {
    static const ChoiceTable<LpSolverType> lp_solvers = {{"clp", LpSolverType::kClp}, {"glpk", LpSolverType::kGlpk}};
    k.Choice(p.lp_solver, "plan.lp_solver", lp_solvers,
             "plan-attachments: the simplex code that scores the search's candidate sets (glpk: about twice as fast on "
             "these small programmes, docs/planning.md); the plan it prints and writes is scored with control.lp_solver");
  }
  k.Int(p.path_samples, "plan.path_samples", 0, 100,
        "plan-attachments: poses evenly inside each leg of the task (linear in the reference point's position, yaw and "
        "tilt; the robots moved with the reference point, not turned) at which a set is scored as at the start, and its "
        "tethers' lines must clear the object (0: the start and the target only)");
  k.NonNeg(p.moment_arm_m, "plan.moment_arm_m", "m",
           "plan-attachments: margins are compared as forces, a moment's divided by this arm (0: half the diagonal of the "
           "object's bounding box)");
}

}  // namespace tethersim
