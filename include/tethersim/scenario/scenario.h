// A scenario: every number that shapes a run, validated, in SI units.
// Produced once by LoadScenario(); nothing downstream reads YAML.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "tethersim/math/polyhedron.h"

namespace tethersim {

enum class SolverType { kSequentialImpulse, kNncg, kDantzig, kLemke, kPgs };
// kTree: one btMultiBody rooted at the block with each tether a branch.
enum class TetherConstruction { kMultibody, kRigidChain, kTree };
// How Bullet holds the block: a rigid body, or the base of a Featherstone multibody.
// kAuto is resolved by the loader: multibody unless tether.construction is rigid_chain.
enum class BlockBody { kAuto, kRigid, kMultibody };
enum class TetherEndType { kRobot, kFixed, kPath, kForce, kWinch };
enum class WinchMode { kTorque, kSpeed };
enum class WinchTrackerType { kTorque, kSpeed };
enum class DriveMode { kVelocity, kTorque };
enum class TrackerType { kVelocity, kTorque };
enum class XReference { kPivot, kCentre };
// What holding (inside the goal tolerance) holds the block against.
enum class HoldMode { kTarget, kEntry, kGravity };
// The order of a combined rotation and translation.
enum class Sequence { kSimultaneous, kTranslateFirst };
// The body axis a tilt turns the block in: x tilts it in the body's x-z plane
// (about the body y axis, as block_angle_rad: negative tips the top toward -x,
// onto the -x bottom edge); y in the body's y-z plane (negative tips the top
// toward -y, onto the -y bottom edge).
enum class TiltAxis { kX, kY };
// The object's shape: a box of block.size_m, the cylinder inscribed in that
// box along one body axis, or the convex parts of a mesh file.
enum class ObjectShape { kBox, kCylinder, kMesh };
enum class BodyAxis { kX = 0, kY = 1, kZ = 2 };
// The simplex code that solves the tension allocation's linear programme.
enum class LpSolverType { kClp, kGlpk };

struct SolverConfig {
  double time_step_s;   // fixed physics step (> 0)
  int iterations;       // constraint solver iterations per step (at most)
  double residual_threshold;  // stop iterating once the squared residual is below this (0: never)
  double force_tolerance_N;   // stop iterating once no row's impulse changes by more than this x time_step_s (0: never)
  SolverType type;
  bool split_impulse;
  double erp;           // joint error reduction (0..1]
  double contact_erp;   // contact error reduction (0..1]
  double warmstarting_factor;     // share of last step's impulses a contact starts from [0, 1]
  bool articulated_warmstarting;  // multibody rows (pins, multibody contacts) start from last step's impulses too
  double pin_erp;                 // error reduction of the multibody constraints (tethers' end pins) (0, 1]
  bool complete_warmstarting;     // friction and joint rows start from last step's impulses too (sequential_impulse)
  double joint_warmstarting_factor;  // share of last step's impulse a joint row starts from [0, 1]
  bool isotropic_friction;  // a multibody contact's two friction rows take one step (sequential_impulse only)
  bool direct_pins;         // the tethers' end pins solved together exactly in each iteration (sequential_impulse only)
};

struct BlockConfig {
  ObjectShape shape;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // x, y, z extents (a mesh: its bounding box, set by the loader)
  BodyAxis cylinder_axis;  // kCylinder: the body axis the cylinder's axis lies along
  int cylinder_sides;      // kCylinder: faces of the prism that stands for it in support and planning
  std::string mesh_file;   // kMesh: OBJ, STL, PLY...; each mesh (object) in it is one convex part
  double mesh_scale;       // kMesh: the file's coordinates times this are metres
  Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d::Zero();  // principal moments about body x, y, z through the centre of mass; zero: from the shape
  // kMesh, set by the loader: the parts in the body frame, whose origin is the
  // solid's centroid (the centre of mass) and whose axes are the file's; and
  // that centroid in the file's (scaled) coordinates.
  std::vector<Polyhedron> mesh_parts_B;
  Eigen::Vector3d mesh_centroid_m = Eigen::Vector3d::Zero();
  double mass_kg;
  double ground_mu;        // effective block-ground friction coefficient
  double x_m;              // initial x of the centre
  double y_m;              // initial y of the centre
  double z_m;              // initial height of the resting bottom edge above z = 0
  double yaw_rad;          // initial heading about world +z
  double angle_rad;        // initial tilt about the body y axis (after the yaw)
  double angle_y_rad;      // initial tilt about the body -x axis (after the yaw), as control.tilt_axis y's tilt
  double damping_1_s;      // drag on the block, linear and angular (Bullet's damping)
  BlockBody body;          // Bullet body type; its ground friction differs (docs/control.md, "ground friction")
};

struct SpringConfig {
  bool enabled;
  double stiffness_N_m;
  double damping_N_s_m;
  double rest_length_m;
};

// A winch at a tether's far end (end.type winch): a drum at a fixed world
// point whose motor reels the tether in or pays it out. The tether is its
// chain of links and, between the chain's far end and the drum, a straight,
// massless segment whose length the drum sets: it pulls when taut and never
// pushes (docs/winches.md). Angles and torques are the drum's, reel-in positive.
struct WinchConfig {
  double drum_radius_m;          // the tether's radius on the drum: 1 rad reels in this many metres
  double rotor_inertia_kg_m2;    // the drum's and the motor's rotor (through the gearing), about the drum axis
  double max_torque_N_m;         // the motor's torque limit, both ways
  double max_speed_rad_s;        // no-load speed: torque mode's torque falls linearly to 0 at it; speed mode's cap
  double friction_N_m;           // Coulomb friction torque of the drum's bearings and gearing
  double brake_torque_N_m;       // the brake's slipping torque when it is on
  bool brake;                    // the brake is on from the start
  bool ratchet;                  // a pawl: the drum reels in freely and never pays out
  double reel_in_max_m;          // the rope from the chain to the drum centre at the start; reeled in down to drum_radius_m
  WinchMode mode;                // open-loop command: a motor torque or a drum speed
  double torque_N_m;             // torque mode: motor torque, reel-in positive
  double speed_rad_s;            // speed mode: drum speed, reel-in positive (held with up to max_torque_N_m)
  double mount_mass_kg;          // a drum on a robot: its housing's mass, welded to the chassis
};

struct TetherModel {
  TetherConstruction construction;
  int links;
  double mass_kg;          // whole tether
  double radius_m;
  double ground_mu;
  bool collide_with_ground;
  double damping_1_s;          // mass-proportional drag on each link
  double link_inertia_scale;   // multiplies each link's rotational inertia (not its mass)
  // Each link's rotational inertia is raised (never lowered; its three
  // moments by one factor) so that the chain's fastest transverse mode at
  // stable_tension_N turns at most stable_mode_phase_rad per time step (0 N: off).
  double stable_tension_N;
  double stable_mode_phase_rad;
  SpringConfig spring;
  WinchConfig winch;           // the defaults of every winch end (tethers[].end.winch overrides)
};

struct RobotModel {
  Eigen::Vector3d chassis_size_m = Eigen::Vector3d::Zero();
  double chassis_mass_kg;
  double wheel_mass_kg;
  double wheel_radius_m;
  double wheel_width_m;
  double wheelbase_m;
  double track_m;
  double wheel_ground_mu;
  Eigen::Vector3d hitch_m = Eigen::Vector3d::Zero();   // in the robot frame (x forward, z up), from the chassis centre
  double max_wheel_torque_N_m;
  double max_wheel_speed_rad_s;
  double max_wheel_accel_rad_s2;   // wheel speed targets change no faster than this
  double total_mass_kg() const { return chassis_mass_kg + 4.0 * wheel_mass_kg; }
};

// Open-loop drive command, used when control is disabled.
struct DriveConfig {
  DriveMode mode;
  double wheel_speed_rad_s;   // velocity mode: all four wheels (forward positive)
  double wheel_torque_N_m;    // torque mode: all four wheels
};

// Per-robot tension tracker (thesis ch. 3.2, "Robot Controllers").
struct TrackerConfig {
  TrackerType type;
  // velocity tracker: step_m = step_gain_m_N * error, scaled by
  // overshoot_scale when the tension is too high; then v = position_gain * step
  double step_gain_m_N;
  double overshoot_scale;
  double position_gain_1_s;
  // torque tracker: PD on the tension error
  double kp_N_m_N;
  double kd_N_m_s_N;
  double ki_N_m_N_s;           // torque tracker: wheel torque per N s of integrated tension error
  double integral_limit_N;     // torque tracker: the integral term's pull is kept within +- this
  double integral_speed_m_s;   // torque tracker: the integral grows only while |forward speed| is below this (0: always)
  double feedforward;          // torque tracker: fraction of t_des r_wheel / 4 added per wheel
  double speed_damping_N_s_m;  // torque tracker: pull reduced by this x the robot's forward speed
  double tension_tolerance_N;  // inside it the robot stops adjusting
  double error_filter_s;       // time constant of the tension low-pass filter
  // steering (skid steer): the robot turns to keep its tether in line behind it
  double steer_gain_1_s;       // velocity tracker: wheel speed difference [rad/s] per rad of heading error, x wheel radius / half track
  double steer_kp_N_m_rad;     // torque tracker: wheel torque difference per rad of heading error
  double steer_kd_N_m_s_rad;   // torque tracker: the same per rad/s of turning rate (minus)
};

// The tension tracker of every winch the grasp controller commands
// (docs/winches.md). Torque: the drum's torque is the desired tension times
// the drum's radius (a direct force source, the report's ideal) plus PI on
// the error; speed: the drum reels in at a speed proportional to the error.
struct WinchTrackerConfig {
  WinchTrackerType type;
  double kp;                  // torque: extra pull per N of tension error [N/N]
  double ki_1_s;              // torque: extra pull per N s of integrated error
  double integral_limit_N;    // torque: the integral's pull stays within +- this
  double speed_gain_rad_s_N;  // speed: drum speed (reel-in) per N of tension error
  double max_accel_rad_s2;    // speed: the commanded drum speed changes no faster than this
  double error_filter_s;      // low-pass time constant on the measured tension
};

struct RobotSpec {
  std::string name;
  double x_m;
  double y_m;
  double heading_rad;   // about world +z; 0 faces +x
  DriveConfig drive;
  TrackerConfig tracker;
};

struct Waypoint {
  double t_s;
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();
};

struct TetherEnd {
  TetherEndType type;
  std::string robot;            // kRobot: the robot at the end; kWinch: the robot the drum is on ("" fixed)
  int robot_index = -1;         // resolved index into Scenario::robots; -1: the end is on no robot
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();      // kFixed: world point; kWinch on no robot: the drum's centre
  std::vector<Waypoint> path;   // kPath: world points, linear in time, held after the last
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();      // kForce: world force on the far end
  double ramp_s;                // kForce: linear ramp from zero over this time
  WinchConfig winch;            // kWinch: its drum (at point_m, or at the robot's hitch)
};

struct TetherSpec {
  std::string name;
  double length_m;
  Eigen::Vector3d block_point_m = Eigen::Vector3d::Zero();   // attachment in the block frame (origin at the centre)
  TetherEnd end;
};

struct SensorConfig {
  double noise_std_N;
};

// What a run keeps of itself (config/run.yaml, output:).
struct OutputConfig {
  double rate_hz;       // rows per simulated second: every n-th physics step sampled, not averaged
  bool timeseries;      // write timeseries.csv (false: the summary only)
  bool tether_links;    // write tether_links.csv, at rate_hz
  bool compress;        // the CSVs gzip-compressed (timeseries.csv.gz, ...)
};

struct LimitsConfig {
  double max_speed_m_s;
  double max_stretch;
  double max_distance_m;
};

// One target pose of the block, relative to its start: the reference point
// moved by (dx, dy) on the ground, the yaw turned, the block tilted about its
// pivot edge (control.tilt_axis), and held this long before the next.
struct PoseTarget {
  double dx_m = 0.0;
  double dy_m = 0.0;
  double yaw_rad = 0.0;
  double tilt_rad = 0.0;
  double hold_s = 0.0;
};

// A robot carrying a winch (end.winch_robot) held where it started.
struct StationKeepingConfig {
  double gain_1_s;         // forward speed per m of displacement along the heading (0: robots[].drive instead)
  double steer_gain_1_s;   // turning rate per rad of heading error
};

// The grasp controller (thesis ch. 3.2 and Example 4, made spatial).
// Repositioning (control.reposition): each velocity-tracked robot drives
// around its tether's attachment so that its tether keeps the bearing it had
// at the start in the object's yaw frame (docs/control.md, "Repositioning").
// Torque-tracked robots keep their places.
struct RepositionConfig {
  bool enabled;
  double bearing_gain_1_s;        // tangential speed [m/s] per m of horizontal tether and rad of bearing error
  double deadband_rad;            // bearing errors within this ask for no motion
  double max_speed_m_s;           // the tangential speed asked is at most this
  double max_heading_offset_rad;  // the heading may leave the tether's line by up to this
  double tension_band_N;          // the tangential motion fades out as the tension exceeds its desired value (plus tolerance) by this
  double max_lag_rad;             // the turn asked of the object fades to none as a bearing error grows to this (0: no limit)
  double heading_speed_m_s;       // below this radial speed a robot turns fully toward its tangential motion
};

struct ControlConfig {
  bool enabled;
  double rate_hz;
  double target_angle_rad;     // tilt about the pivot edge, as block_angle_rad
  double target_dx_m;          // translation of the reference point from its start
  double target_dy_m;
  double target_yaw_rad;       // turn about world +z from the start (not wrapped: 2 pi is a full turn)
  double max_turn_step_rad;    // a target further round than this is steered toward this much at a time
  TiltAxis tilt_axis;
  std::vector<PoseTarget> path;  // waypoints; empty: the one target above
  XReference x_reference;
  double accel_time_s;         // T in alpha = 4 dtheta / T^2
  double tip_stiffness_ratio;  // on an edge: the rule's stiffness about it is at least this x gravity's tipping stiffness
  double tip_guard_rad;        // the tip guard: the support held within this of the balance angle; analyze's bring-back
                               // from this beyond a tolerance reaching past it; the stiffness in full within it (0: off)
  double angle_tolerance_rad;
  double x_tolerance_m;
  double min_tension_N;        // infeasible (pushing) tensions are clamped to this
  double pretension_N;         // until every tether has carried this, all are asked for it alone
  HoldMode hold;               // target: the rule toward the target; entry: toward where holding began; gravity: the thesis
  Sequence sequence;           // translate_first: slide at translate_angle_rad, then rotate
  double translate_angle_rad;  // the tilt held while sliding first (as block_angle_rad)
  double state_filter_s;       // low-pass on the block's rates (damping) and the tethers' directions
  double pivot_friction_use;   // not sliding: fraction of block.ground_mu the allocation may rely on (0: frictionless)
  double settle_fraction;      // holding begins once both errors are within this fraction of the tolerances
  double settle_hold_s;        // converged: inside both tolerances for at least this long before the run ends
  double stop_after_settled_s; // the run ends once the block has been inside both tolerances this long (0: never early)
  double max_angle_rate_rad_s; // caps the rule's angle error so damping alone limits the rate to this (0: no cap)
  double max_x_speed_m_s;      // the same for x
  double integral_window_rad;  // the integrals grow only while the angle error is within this
  double integral_window_m;    // and the x error within this
  bool track_block_end;        // trackers use the block-end sensor instead of the mean of both ends
  double max_tension_N;
  double traction_use;         // a robot's tether is asked for at most this x what its wheels can pull
  int friction_facets;         // generators of the linearised friction cone at each ground contact
  double contact_gap_m;        // ground contacts up to this gap count as support
  double smooth_weight;        // allocation objective: weight of sum |t - t_last| against sum t
  LpSolverType lp_solver;      // the allocation's simplex code
  double residual_force_weight;   // allocation objective: weight of the unmet force [1/N]
  double residual_moment_weight;  // and of the unmet moment [1/(N m)]
  double stall_window_s;       // progress is judged over this window (0: off)
  double stall_progress;       // the scaled pose error must fall by this fraction over the window
  bool refuse_infeasible;      // refuse a run whose target motion the tethers cannot produce
  double friction_feedforward; // translating: pivot slides with friction this x block.ground_mu (0: frictionless)
  double angle_damping_N_m_s_rad;   // tau -= this x angular rate (0: thesis rule)
  double x_damping_N_s_m;           // F_x -= this x the reference point's x velocity (0: thesis rule)
  double angle_integral_N_m_rad_s;  // integral gain on the angle error, added to tau (0: thesis rule)
  double x_integral_N_m_s;          // integral gain on the x error, added to F_x (0: thesis rule)
  double integral_torque_limit_N_m; // anti-windup bound on the integral torque
  double integral_force_limit_N;    // anti-windup bound on the integral force
  TrackerConfig tracker;            // the default tracker of every robot (robots[].tracker overrides it)
  WinchTrackerConfig winch_tracker; // the tracker of every winch
  StationKeepingConfig winch_robot_hold;   // every robot that carries a winch
  RepositionConfig reposition;      // robots drive around the object as it turns
};

// `tethersim plan-attachments`: the candidates it tries for where the robots'
// tethers attach to the object and where the robots start (docs/planning.md).
struct PlanConfig {
  bool before_run;                // `run` plans first and runs the plan (a sweep over tasks)
  int robots;                     // robots to place (0: as many as the scenario's robot-end tethers)
  double surface_spacing_m;       // candidate attachment points about this far apart on the surface
  double min_height_m;            // attachments at least this high above the ground at the start
  int azimuths;                   // robot directions tried around each attachment, evenly spaced
  double robot_distance_min_m;    // horizontal distance from an attachment to its robot's hitch
  double robot_distance_max_m;
  int robot_distance_steps;       // distances tried from min to max
  double clearance_m;             // between a robot's footprint and the object's, and between robots
  double tether_clearance_m;      // a tether's line keeps this far from the object's surface
  double tether_departure_rad;    // and leaves every face near its attachment at least this steeply
  double slack;                   // tether length: the straight distance x (1 + slack)
  int restarts;                   // random starting sets besides the evenly spaced one
  int rounds;                     // passes of the search at most
  double neighbour_spacings;      // pair moves: attachments within this many grid spacings are neighbours
  int path_samples;               // poses inside each leg of the task a set is also scored at
  LpSolverType lp_solver;         // the simplex code the search scores sets with
  double moment_arm_m;            // a moment counts as a force at this arm (0: the object's half diagonal)
};

struct Scenario {
  std::string name;
  std::string description;     // free text
  std::string source;          // file it came from, or "<embedded default>"
  double duration_s;
  std::uint64_t seed;
  double gravity_m_s2;
  bool ground_enabled;
  SolverConfig solver;
  BlockConfig block;
  TetherModel tether;
  RobotModel robot;
  std::vector<RobotSpec> robots;
  std::vector<TetherSpec> tethers;
  SensorConfig sensor;
  OutputConfig output;
  LimitsConfig limits;
  ControlConfig control;
  PlanConfig plan;
};

const char* ToString(SolverType t);
const char* ToString(TetherConstruction c);
const char* ToString(BlockBody b);

}  // namespace tethersim
