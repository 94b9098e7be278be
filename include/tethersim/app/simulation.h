// One run of a scenario: the world, the built-in controllers, the metrics,
// advanced a physics step at a time (Step) or to the end (Run), with the
// samples written at the output rate. Robots can be driven from outside
// (wheel speed or torque targets, desired tensions for their trackers).
// Time in s (one step is solver.time_step_s), world frame, SI units.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tethersim/app/run_metrics.h"
#include "tethersim/scenario/scenario.h"
#include "tethersim/world/world.h"

namespace tethersim {

class ControllerBank;
class ControlScorer;

struct RunResult {
  long steps = 0;
  double sim_s = 0.0;
  double wall_s = 0.0;
  std::optional<Fault> fault;
  BlockState final_block;
  RunMetrics metrics;
};

class Simulation {
 public:
  explicit Simulation(const Scenario& s);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Columns of a timeseries row, with units in their names.
  const std::vector<std::string>& columns() const { return columns_; }
  // Columns of a tether_links.csv row.
  std::vector<std::string> link_columns() const;

  using RowSink = std::function<void(const std::vector<double>&)>;
  using Progress = std::function<void(double sim_s, long steps)>;
  // Called at the control rate, after the built-in controllers' commands and
  // before the physics step: an outside controller's turn.
  using ControlHook = std::function<void()>;

  // One physics step: when the control rate is due, the built-in controllers
  // (for the robots they drive) and then after_control; the physics; the
  // metrics. Returns false, and does nothing, once a limit has been broken
  // (fault()).
  bool Step(const ControlHook& after_control = {});

  // Runs from the current step to end_step (-1: the end of duration_s), or
  // until a limit is broken or the block has settled
  // (control.stop_after_settled_s). rows and links (either may be empty)
  // receive a sample now and then at the output rate; progress is called
  // about every 1000 steps; after_control as in Step.
  RunResult Run(const RowSink& rows, const RowSink& links, const Progress& progress, long end_step = -1,
                const ControlHook& after_control = {});

  // The result so far: steps, time, final block pose, metrics, fault.
  RunResult Result() const;
  // Whether the block has been inside both tolerances for control.stop_after_settled_s (> 0).
  bool Settled() const;
  // The current timeseries row (as columns()) and tether_links row.
  void Sample(std::vector<double>* row) const;
  void SampleLinks(std::vector<double>* row) const;

  // Commands from outside. Wheel targets (rad/s) or torques (N m), left and
  // right, forward positive, clamped to the robot model's limits, held until
  // replaced; the robot leaves its built-in tracker until UseBuiltin.
  void CommandWheelSpeeds(int robot, double left_rad_s, double right_rad_s);
  void CommandWheelTorques(int robot, double left_N_m, double right_N_m);
  // The desired tension [N] of a controlled tether's tracker in place of the
  // grasp controller's (the tracker keeps driving its robot, or takes its
  // winch back from outside commands). Throws
  // std::invalid_argument without control or for a tether no tracker holds.
  void CommandDesiredTension(int tether, double desired_N);
  // on: the robot back on its built-in tracker (or, without control, its
  // scenario drive) with the grasp controller's desired tension; off: its
  // wheels hold their last command until one comes from outside.
  void UseBuiltin(int robot, bool on);
  bool UsesBuiltin(int robot) const;
  // A winch end's motor torque [N m] or drum speed [rad/s] (reel-in positive,
  // clamped to its limits), held until replaced: the winch leaves its
  // built-in tracker until CommandDesiredTension. Throws std::invalid_argument
  // for a tether whose far end is not a winch or a value that is not finite.
  void CommandWinchTorque(int tether, double torque_N_m);
  void CommandWinchSpeed(int tether, double speed_rad_s);

  // The desired tension [N] each tether's tracker follows (0 without control
  // or for a tether it does not command).
  double desired_N(int tether) const;
  // The controlled tether a robot holds, or -1 (always -1 without control).
  int TetherOfRobot(int robot) const;
  // Physics steps between control updates (control.rate_hz).
  long control_every() const { return control_every_; }

  const Scenario& scenario() const { return scenario_; }
  const World& world() const { return world_; }
  World& world() { return world_; }
  const std::optional<Fault>& fault() const { return world_.fault(); }

 private:
  // A robot's wheels commanded from outside: what was last sent, for the timeseries.
  struct External {
    bool on = false;
    bool torque = false;
    double left = 0.0, right = 0.0;
  };
  void ApplyScenarioDrive(int robot);
  double CommandColumn(int robot) const;

  const Scenario scenario_;
  World world_;
  Eigen::Vector3d pivot_B_;   // the pivot edge's midpoint, block frame
  std::unique_ptr<ControllerBank> control_;
  std::unique_ptr<ControlScorer> scorer_;
  std::vector<std::string> columns_;
  long control_every_;
  RunMetrics metrics_;
  std::vector<External> external_;   // per robot
  std::vector<bool> winch_external_;  // per tether: its winch commanded from outside
  std::vector<TetherReading> readings_;
  std::vector<RobotState> robots_;
  bool in_hook_ = false;       // inside after_control: Step refuses to recurse
};

}  // namespace tethersim
