#include "tethersim/control/controller_bank.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tethersim {

std::vector<bool> Repositions(const Scenario& s) {
  std::vector<bool> moves;
  for (const TetherSpec& t : s.tethers)
    if (t.end.type == TetherEndType::kRobot) moves.push_back(EndRepositions(s, t.end));
  return moves;
}

long ControlEvery(const Scenario& s) {
  return std::max<long>(1, std::lround(1.0 / (s.control.rate_hz * s.solver.time_step_s)));
}

ControllerBank::ControllerBank(const Scenario& s)
    : repositioner_(s.control.reposition, Repositions(s)),
      desired_by_tether_(s.tethers.size(), 0.0),
      override_by_tether_(s.tethers.size()),
      command_by_robot_(s.robots.size(), 0.0),
      track_block_end_(s.control.track_block_end) {
  every_ = ControlEvery(s);
  const double control_dt = every_ * s.solver.time_step_s;
  for (std::size_t i = 0; i < s.tethers.size(); ++i) {
    const TetherEnd& e = s.tethers[i].end;
    if (e.type == TetherEndType::kRobot) {
      tethers_.push_back(static_cast<int>(i));
      robots_.push_back(e.robot_index);
      trackers_.emplace_back(s.robots[static_cast<std::size_t>(e.robot_index)].tracker, s.robot, s.control.reposition,
                             control_dt);
    } else if (e.type == TetherEndType::kWinch) {
      tethers_.push_back(static_cast<int>(i));
      robots_.push_back(-1);
      winch_trackers_.emplace_back(s.control.winch_tracker, e.winch, control_dt);
      if (e.robot_index >= 0 && s.control.winch_robot_hold.gain_1_s > 0) {
        const RobotSpec& r = s.robots[static_cast<std::size_t>(e.robot_index)];
        keepers_.emplace_back(e.robot_index, StationKeeper(s.control.winch_robot_hold, s.robot,
                                                           Eigen::Vector2d(r.x_m, r.y_m), r.heading_rad));
      }
    }
  }
  bearing_.resize(trackers_.size());
  grasp_ = std::make_unique<GraspController>(s, tethers_, control_dt);
  last_.desired_N = Eigen::VectorXd::Zero(static_cast<int>(tethers_.size()));
}

std::vector<RobotCommand> ControllerBank::Update(double t_s, const BlockState& block,
                                                 const std::vector<GroundContact>& contacts,
                                                 const std::vector<TetherReading>& readings,
                                                 const std::vector<RobotState>& robots) {
  // Repositioning first, so that the object turns no faster than its robots
  // follow. It acts once the tethers are taut (when their bearings mean
  // something) and while the object is not held at its target (a robot
  // moving around a held object would drag it).
  const double object_yaw_rad = TwistAboutZ(block.R_WB);
  std::fill(bearing_.begin(), bearing_.end(), BearingCommand{});
  if (repositioner_.enabled() && last_.engaged && !last_.holding) {
    repositioner_.BeginRound();
    std::size_t k = 0;
    for (std::size_t i = 0; i < tethers_.size(); ++i) {
      if (robots_[i] < 0) continue;
      const TetherReading& r = readings[static_cast<std::size_t>(tethers_[i])];
      bearing_[k] = repositioner_.Update(static_cast<int>(k), object_yaw_rad, r.p_block_attach_m,
                                         robots.at(static_cast<std::size_t>(robots_[i])).p_hitch_m);
      ++k;
    }
    grasp_->SetTurnShare(repositioner_.TurnShare());
  } else {
    grasp_->SetTurnShare(1.0);
  }
  last_ = grasp_->Update(t_s, block, contacts, readings);
  std::vector<RobotCommand> out;
  winch_commands_.clear();
  std::size_t robot_k = 0, winch_k = 0;
  for (std::size_t k = 0; k < tethers_.size(); ++k) {
    const int t = tethers_[k];
    const std::optional<double>& o = override_by_tether_[static_cast<std::size_t>(t)];
    const double desired = o ? *o : last_.desired_N(static_cast<int>(k));
    desired_by_tether_[static_cast<std::size_t>(t)] = desired;
    const TetherReading& r = readings[static_cast<std::size_t>(t)];
    const double measured = track_block_end_ ? r.block_end_N : r.tension_N;
    if (robots_[k] < 0) {
      WinchCommand c = winch_trackers_[winch_k++].Update(desired, measured);
      c.tether = t;
      winch_commands_.push_back(c);
      continue;
    }
    const RobotState& robot = robots.at(static_cast<std::size_t>(robots_[k]));
    TrackerInput in;
    in.desired_N = desired;
    in.measured_N = measured;
    in.speed_m_s = robot.forward_speed_m_s;
    in.heading_error_rad = TetherHeadingError(robot.heading_rad, r.p_block_attach_m.x(), r.p_block_attach_m.y(),
                                              robot.p_hitch_m.x(), robot.p_hitch_m.y());
    in.yaw_rate_rad_s = robot.yaw_rate_rad_s;
    const BearingCommand& b = bearing_[robot_k];
    in.tangential_m_s = b.tangential_m_s;
    in.reach_m = b.reach_m;
    const WheelCommand w = trackers_[robot_k++].Update(in);
    command_by_robot_[static_cast<std::size_t>(robots_[k])] = w.value;
    out.push_back({robots_[k], w});
  }
  for (const auto& [robot, keeper] : keepers_) {
    const WheelCommand w = keeper.Update(robots.at(static_cast<std::size_t>(robot)));
    command_by_robot_[static_cast<std::size_t>(robot)] = w.value;
    out.push_back({robot, w});
  }
  return out;
}

int ControllerBank::TetherOfRobot(int robot) const {
  for (std::size_t k = 0; k < robots_.size(); ++k)
    if (robots_[k] == robot) return tethers_[k];
  return -1;
}

bool ControllerBank::Keeps(int robot) const {
  for (const auto& k : keepers_)
    if (k.first == robot) return true;
  return false;
}

void ControllerBank::OverrideDesired(int tether, std::optional<double> desired_N) {
  if (std::find(tethers_.begin(), tethers_.end(), tether) == tethers_.end())
    throw std::invalid_argument("tether " + std::to_string(tether) + " is not held by a robot's or a winch's tension tracker");
  override_by_tether_.at(static_cast<std::size_t>(tether)) = desired_N;
}

double ControllerBank::desired_N(int tether) const { return desired_by_tether_.at(static_cast<std::size_t>(tether)); }
double ControllerBank::command(int robot) const { return command_by_robot_.at(static_cast<std::size_t>(robot)); }

}  // namespace tethersim
