#include "tethersim/control/robot_limits.h"

#include <algorithm>

#include "tethersim/control/winch_tracker.h"

namespace tethersim {

double TractionLimit_N(const RobotModel& robot, double gravity_m_s2) {
  return robot.wheel_ground_mu * robot.total_mass_kg() * gravity_m_s2;
}

double MotorLimit_N(const RobotModel& robot) { return 4.0 * robot.max_wheel_torque_N_m / robot.wheel_radius_m; }

double MaxPull_N(const RobotModel& robot, double gravity_m_s2) {
  return std::min(TractionLimit_N(robot, gravity_m_s2), MotorLimit_N(robot));
}

const char* PullLimitName(const RobotModel& robot, double gravity_m_s2) {
  return TractionLimit_N(robot, gravity_m_s2) <= MotorLimit_N(robot) ? "traction" : "motor torque";
}

bool IsControlledEnd(TetherEndType t) { return t == TetherEndType::kRobot || t == TetherEndType::kWinch; }

double AllocationLimit_N(const Scenario& s, int tether) {
  const TetherEnd& e = s.tethers.at(static_cast<std::size_t>(tether)).end;
  const double pull = e.type == TetherEndType::kWinch ? WinchPull_N(e.winch) : MaxPull_N(s.robot, s.gravity_m_s2);
  return std::min(s.control.max_tension_N, s.control.traction_use * pull);
}

}  // namespace tethersim
