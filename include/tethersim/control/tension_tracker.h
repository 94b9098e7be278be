// One robot's tension tracker (thesis ch. 3.2, "Robot Controllers"): from its
// own tether's desired and measured tension to wheel commands, left and right
// (skid steering: it turns to keep its tether in line behind it). Each robot
// has its own and knows nothing of the others. Forward (away from the block)
// raises the tension. Tensions in N; commands wheel speeds (rad/s) or wheel
// torques (N m); headings about world +z (rad).
#pragma once

#include "tethersim/scenario/scenario.h"

namespace tethersim {

struct WheelCommand {
  bool torque = false;   // false: wheel speed targets [rad/s]; true: wheel torques [N m]
  double value = 0.0;    // the forward part (both sides)
  double left = 0.0;     // value minus the steering part
  double right = 0.0;    // value plus the steering part
};

// What a tracker reads of its own robot.
struct TrackerInput {
  double desired_N = 0.0;
  double measured_N = 0.0;
  double speed_m_s = 0.0;          // the robot's forward speed
  double heading_error_rad = 0.0;  // the heading that points away along its tether, minus its heading (wrapped)
  double yaw_rate_rad_s = 0.0;
  // Repositioning (control/repositioner.h; velocity trackers): the speed
  // asked around the attachment (counter-clockwise positive) and the
  // horizontal distance to it. Zero: the tracker alone.
  double tangential_m_s = 0.0;
  double reach_m = 0.0;
};

class TensionTracker {
 public:
  // reposition: how a velocity tracker turns toward a tangential motion.
  TensionTracker(const TrackerConfig& cfg, const RobotModel& robot, const RepositionConfig& reposition, double dt_s);

  // Called at the control rate.
  WheelCommand Update(const TrackerInput& in);

  double filtered_N() const { return filtered_; }

 private:
  TrackerConfig cfg_;
  double wheel_radius_m_, half_track_m_, max_speed_, max_torque_;
  double max_heading_offset_rad_, heading_speed_m_s_, tension_band_N_;
  double dt_s_;
  bool started_ = false;
  double filtered_ = 0.0;
  double integral_N_s_ = 0.0;   // torque tracker: integrated tension error
};

// The heading that points from the block attachment to the hitch, minus the
// robot's heading, wrapped to [-pi, pi].
double TetherHeadingError(double heading_rad, double attach_x, double attach_y, double hitch_x, double hitch_y);

}  // namespace tethersim
