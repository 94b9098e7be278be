#include "tethersim/app/output_columns.h"

#include <algorithm>
#include <cmath>

namespace tethersim {

bool TorqueCommanded(const Scenario& s, int robot) {
  for (const TetherSpec& t : s.tethers)
    if (t.end.type == TetherEndType::kRobot && t.end.robot_index == robot)
      return s.robots[static_cast<std::size_t>(robot)].tracker.type == TrackerType::kTorque;
  return false;
}

std::vector<std::string> TimeseriesColumns(const Scenario& s) {
  const bool control = s.control.enabled;
  std::vector<std::string> c = {
      "time_s",         "block_x_m",       "block_y_m",     "block_z_m",           "block_angle_rad",
      "block_vx_m_s",   "block_vz_m_s",    "block_omega_y_rad_s", "pivot_x_m",     "pivot_y_m",
      "block_roll_rad", "block_pitch_rad", "block_yaw_rad", "block_qw",            "block_qx",
      "block_qy",       "block_qz",        "block_vy_m_s",  "block_omega_x_rad_s", "block_omega_z_rad_s",
      "support_type",   "support_points",  "support_x_m",   "support_y_m"};
  for (const TetherSpec& t : s.tethers) {
    for (const char* k : {"_tension_N", "_block_end_N", "_far_end_N", "_angle_rad", "_stretch"}) c.push_back(t.name + k);
    if (control) c.push_back(t.name + "_desired_N");
    if (t.end.type == TetherEndType::kWinch)
      for (const char* k : {"_winch_length_m", "_winch_speed_m_s", "_winch_torque_N_m"}) c.push_back(t.name + k);
  }
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const std::string& name = s.robots[i].name;
    for (const char* k : {"_x_m", "_y_m", "_heading_rad", "_speed_m_s", "_wheel_torque_N_m"}) c.push_back(name + k);
    if (control) c.push_back(name + (TorqueCommanded(s, static_cast<int>(i)) ? "_command_N_m" : "_command_rad_s"));
  }
  if (control)
    for (const char* k : {"control_holding", "control_status", "control_residual_N", "control_residual_N_m",
                          "control_waypoint", "control_stalled"})
      c.push_back(k);
  return c;
}

std::vector<std::string> LinkColumns(const Scenario& s) {
  std::vector<std::string> c = {"time_s"};
  for (const TetherSpec& t : s.tethers)
    for (int k = 0; k <= s.tether.links; ++k)
      for (const char* a : {"_x_m", "_y_m", "_z_m"}) c.push_back(t.name + "_p" + std::to_string(k) + a);
  return c;
}

long OutputEvery(const Scenario& s) {
  return std::max<long>(1, std::lround(1.0 / (s.output.rate_hz * s.solver.time_step_s)));
}

long OutputRows(const Scenario& s) {
  return std::lround(s.duration_s / s.solver.time_step_s) / OutputEvery(s) + 1;
}

}  // namespace tethersim
