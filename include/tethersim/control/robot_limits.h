// What a robot can pull on its tether: its traction (wheel-ground friction
// times the robot's weight on its wheels) and its motors (four wheels at the
// torque limit over the wheel radius), the smaller, in N.
#pragma once

#include "tethersim/scenario/scenario.h"

namespace tethersim {

double TractionLimit_N(const RobotModel& robot, double gravity_m_s2);
double MotorLimit_N(const RobotModel& robot);
double MaxPull_N(const RobotModel& robot, double gravity_m_s2);
// Which of the two MaxPull_N is: "traction" or "motor torque".
const char* PullLimitName(const RobotModel& robot, double gravity_m_s2);

// Whether the grasp controller commands a tether's far end: a robot's or a winch's.
bool IsControlledEnd(TetherEndType t);
// What the allocation may ask of a controlled tether [N]: control.traction_use
// times what its robot (MaxPull_N) or its winch (WinchPull_N) can pull, at
// most control.max_tension_N.
double AllocationLimit_N(const Scenario& s, int tether);

}  // namespace tethersim
