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

PullLimit RobotPullLimit(const RobotModel& robot, double gravity_m_s2) {
  return TractionLimit_N(robot, gravity_m_s2) <= MotorLimit_N(robot) ? PullLimit::kTraction : PullLimit::kMotorTorque;
}

const char* PullLimitName(const RobotModel& robot, double gravity_m_s2) {
  return PullLimitText(RobotPullLimit(robot, gravity_m_s2));
}

bool IsControlledEnd(TetherEndType t) { return t == TetherEndType::kRobot || t == TetherEndType::kWinch; }

double AllocationLimit_N(const Scenario& s, int tether) {
  const TetherEnd& e = s.tethers.at(static_cast<std::size_t>(tether)).end;
  return std::min(s.control.max_tension_N, s.control.traction_use * EndPull_N(s, e));
}

RobotModel CarryingWinch(const RobotModel& robot, const WinchConfig& winch) {
  RobotModel m = robot;
  m.chassis_mass_kg += winch.mount_mass_kg;
  return m;
}

double EndPull_N(const Scenario& s, const TetherEnd& e) {
  if (e.type != TetherEndType::kWinch) return MaxPull_N(s.robot, s.gravity_m_s2);
  if (e.robot_index < 0) return WinchPull_N(e.winch);
  return std::min(WinchPull_N(e.winch), MaxPull_N(CarryingWinch(s.robot, e.winch), s.gravity_m_s2));
}

PullLimit EndPullLimit(const Scenario& s, const TetherEnd& e) {
  if (e.type != TetherEndType::kWinch) return RobotPullLimit(s.robot, s.gravity_m_s2);
  const RobotModel carrier = CarryingWinch(s.robot, e.winch);
  if (e.robot_index >= 0 && MaxPull_N(carrier, s.gravity_m_s2) < WinchPull_N(e.winch))
    return RobotPullLimit(carrier, s.gravity_m_s2);
  return PullLimit::kWinchTorque;
}

const char* PullLimitText(PullLimit l) {
  switch (l) {
    case PullLimit::kTraction: return "traction";
    case PullLimit::kMotorTorque: return "motor torque";
    case PullLimit::kWinchTorque: return "winch torque";
  }
  return "";
}

}  // namespace tethersim
