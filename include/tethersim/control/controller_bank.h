// Everything that controls a run: the grasp controller, one tension tracker
// per robot that holds a tether and one per winch, and a station keeper per
// robot that carries a winch, updated at the control rate (control.rate_hz,
// Hz). Reads the world's plain state (world frame, SI) and gives wheel and
// drum commands (rad/s or N m).
#pragma once

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "tethersim/control/grasp_controller.h"
#include "tethersim/control/repositioner.h"
#include "tethersim/control/station_keeping.h"
#include "tethersim/control/tension_tracker.h"
#include "tethersim/control/winch_tracker.h"
#include "tethersim/scenario/scenario.h"
#include "tethersim/state/sim_state.h"

namespace tethersim {

struct RobotCommand {
  int robot;
  WheelCommand wheel;
};

// Physics steps between control updates: control.rate_hz over
// 1 / solver.time_step_s, rounded, at least 1.
long ControlEvery(const Scenario& s);

// Which of the scenario's robot-end tethers (in order) have a robot that
// repositions under control.reposition: the velocity-tracked ones.
std::vector<bool> Repositions(const Scenario& s);

class ControllerBank {
 public:
  explicit ControllerBank(const Scenario& s);

  // Whether the controllers act at this step number (the control rate).
  bool Due(long step) const { return step % every_ == 0; }
  // New commands from the current state; robots: every scenario robot's
  // state (each tracker reads only its own robot's). The robots' commands:
  // their trackers', then the winch carriers' station keepers'.
  std::vector<RobotCommand> Update(double t_s, const BlockState& block, const std::vector<GroundContact>& contacts,
                                   const std::vector<TetherReading>& readings, const std::vector<RobotState>& robots);

  // The winches' commands of the last Update, one per winch-end tether.
  const std::vector<WinchCommand>& winch_commands() const { return winch_commands_; }
  const GraspCommand& last() const { return last_; }
  const GraspController& grasp() const { return *grasp_; }
  // desired tension of each scenario tether (0 for those it does not command)
  double desired_N(int tether) const;
  double command(int robot) const;   // last forward wheel command of each robot
  const std::vector<int>& tethers() const { return tethers_; }
  // The scenario robot index holding each controlled tether (as tethers();
  // -1 for a winch's).
  const std::vector<int>& robots() const { return robots_; }
  // The controlled tether a robot holds, or -1.
  int TetherOfRobot(int robot) const;
  // Whether a station keeper drives the robot (it carries a winch).
  bool Keeps(int robot) const;
  // A desired tension [N] for a controlled tether's tracker that replaces the
  // grasp controller's from the next update (nullopt: the grasp
  // controller's again). The grasp controller still runs; desired_N() then
  // reports the override. Throws std::invalid_argument for a tether no
  // robot's or winch's tracker controls.
  void OverrideDesired(int tether, std::optional<double> desired_N);

 private:
  std::vector<int> tethers_;       // controlled tethers
  std::vector<int> robots_;        // their robots (-1: a winch)
  std::vector<TensionTracker> trackers_;          // the robots', in the order of tethers_
  std::vector<WinchTracker> winch_trackers_;      // the winches', in the order of tethers_
  std::vector<WinchCommand> winch_commands_;
  std::vector<std::pair<int, StationKeeper>> keepers_;   // robots carrying a winch
  Repositioner repositioner_;                     // over the robots' trackers, in their order
  std::vector<BearingCommand> bearing_;           // its last commands, per robot tracker
  std::unique_ptr<GraspController> grasp_;
  GraspCommand last_;
  std::vector<double> desired_by_tether_;
  std::vector<std::optional<double>> override_by_tether_;
  std::vector<double> command_by_robot_;
  long every_;
  bool track_block_end_;
};

}  // namespace tethersim
