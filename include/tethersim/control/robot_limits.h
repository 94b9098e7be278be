// What a robot can pull on its tether: its traction (wheel-ground friction
// times the robot's weight on its wheels) and its motors (four wheels at the
// torque limit over the wheel radius), the smaller, in N.
#pragma once

#include "tethersim/scenario/scenario.h"

namespace tethersim {

double TractionLimit_N(const RobotModel& robot, double gravity_m_s2);
double MotorLimit_N(const RobotModel& robot);
double MaxPull_N(const RobotModel& robot, double gravity_m_s2);

// Which limit a pull meets, and its name ("traction", "motor torque", "winch torque").
enum class PullLimit { kTraction, kMotorTorque, kWinchTorque };
const char* PullLimitText(PullLimit l);
// Which of the two MaxPull_N is: traction or motor torque (and its name).
PullLimit RobotPullLimit(const RobotModel& robot, double gravity_m_s2);
const char* PullLimitName(const RobotModel& robot, double gravity_m_s2);

// Whether the grasp controller commands a tether's far end: a robot's or a winch's.
bool IsControlledEnd(TetherEndType t);
// The robot model with a winch's housing on its chassis.
RobotModel CarryingWinch(const RobotModel& robot, const WinchConfig& winch);
// What a controlled end can pull [N]: its robot (MaxPull_N), its winch
// (WinchPull_N), or for a winch on a robot the smaller of the winch and the
// robot carrying it, which must hold the pull with its wheels.
double EndPull_N(const Scenario& s, const TetherEnd& e);
// Which limit EndPull_N is.
PullLimit EndPullLimit(const Scenario& s, const TetherEnd& e);
// What the allocation may ask of a controlled tether [N]: control.traction_use
// times EndPull_N, at most control.max_tension_N.
double AllocationLimit_N(const Scenario& s, int tether);

}  // namespace tethersim
