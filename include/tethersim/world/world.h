// The physical world of a scenario: ground, block, tethers with an end force
// sensor at each end, and wheeled robots. The only door to Bullet; everything
// it returns is plain data. Advance with Step(). World frame W (x along the
// report's pull, z up, the ground at z = 0); SI units (m, kg, s, N, N m, rad).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "tethersim/scenario/scenario.h"
#include "tethersim/state/sim_state.h"

namespace tethersim {

class BulletScene;

class World {
 public:
  explicit World(const Scenario& scenario);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Advances one time step (scenario.solver.time_step_s) and reads the sensors.
  void Step();

  double time_s() const;
  long steps() const;
  double time_step_s() const;
  // Iterations the constraint solver ran in the last step, the most of the
  // step's solves (Bullet solves batches of simulation islands apart):
  // solver.iterations, or fewer where solver.force_tolerance_N or
  // solver.residual_threshold ended them early. 0 before the first step and
  // where they are not counted (the MLCP solvers, rigid_chain).
  int solver_iterations() const;

  BlockState Block() const;
  // The block's contact points with the ground (the physics' manifold) after
  // the last step; empty before the first.
  std::vector<GroundContact> BlockGroundContacts() const;
  int num_tethers() const;
  int num_robots() const;
  // Sensor read-outs after the last step (zero before the first).
  const TetherReading& Tether(int i) const;
  RobotState Robot(int i) const;
  // Joint positions of tether i from the block end to the far end (links + 1 points).
  std::vector<Eigen::Vector3d> TetherPoints(int i) const;

  // Commands hold until replaced. Speeds and torques are clamped to the robot
  // model's limits; forward is positive.
  void CommandWheelSpeeds(int robot, double left_rad_s, double right_rad_s);
  void CommandWheelTorques(int robot, double left_N_m, double right_N_m);
  // A force end's force (world frame, N, no ramp) or a fixed or path end's
  // anchor (world point, m, held), from the next step on. Throw
  // std::invalid_argument for a tether whose far end is of another type.
  void CommandFarEndForce(int tether, const Eigen::Vector3d& f_N);
  void CommandFarEndPoint(int tether, const Eigen::Vector3d& p_m);
  // A winch end's motor torque [N m] or drum speed [rad/s] (reel-in positive,
  // clamped to its limits) and its brake, from the next step on. Throw
  // std::invalid_argument for a tether whose far end is not a winch or a
  // value that is not finite.
  void CommandWinchTorque(int tether, double torque_N_m);
  void CommandWinchSpeed(int tether, double speed_rad_s);
  void CommandWinchBrake(int tether, bool on);

  // The first limit the current state breaks, if any (checked by Step()).
  const std::optional<Fault>& fault() const;

 private:
  std::unique_ptr<BulletScene> scene_;
};

}  // namespace tethersim
