#include "tethersim/app/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tethersim/app/output_columns.h"
#include "tethersim/control/controller_bank.h"
#include "tethersim/control/object_estimate.h"
#include "tethersim/control/pose_target.h"
#include "tethersim/scenario/initial_pose.h"

namespace tethersim {

// Scores the block's pose against the final target at each control step:
// converged means inside both tolerances from the settle time to the end,
// and for at least control.settle_hold_s.
class ControlScorer {
 public:
  ControlScorer(const Scenario& s, const BlockState& start)
      : cfg_(s.control), ref_B_(ReferencePoint_B(s)), yaw_(s.block.yaw_rad) {
    const Eigen::Vector3d p0 = start.p_WB_m + start.R_WB * ref_B_;
    target_ = ControlTargets(cfg_, s.block.yaw_rad, p0.head<2>()).back();
    const Eigen::Matrix3d R0 = start.R_WB.toRotationMatrix();
    YawUnwrapper first(s.block.yaw_rad);
    start_ = ComputePoseError(NearerTarget(target_, first.Update(R0), cfg_.max_turn_step_rad), R0, p0, cfg_.tilt_axis);
  }

  void Add(double t, const BlockState& b, ControlMetrics* m) {
    const Eigen::Matrix3d R = b.R_WB.toRotationMatrix();
    // The error toward the target the way it lies (a full turn is not none).
    const PoseError e = ComputePoseError(NearerTarget(target_, yaw_.Update(R), cfg_.max_turn_step_rad), R,
                                         b.p_WB_m + R * ref_B_, cfg_.tilt_axis);
    const bool inside = e.rotation_W.norm() <= cfg_.angle_tolerance_rad && e.position_xy.norm() <= cfg_.x_tolerance_m;
    if (inside && !was_inside_) entered_ = t;
    was_inside_ = inside;
    // Overshoot: how far past the target, in the direction of travel.
    if (std::abs(start_.tilt_rad) > 1e-12)
      m->angle_overshoot_rad = std::max(m->angle_overshoot_rad, -e.tilt_rad * (start_.tilt_rad > 0 ? 1 : -1));
    if (std::abs(start_.position_xy.x()) > 1e-12)
      m->x_overshoot_m = std::max(m->x_overshoot_m, -e.position_xy.x() * (start_.position_xy.x() > 0 ? 1 : -1));
    m->final_angle_error_rad = e.tilt_rad;
    m->final_x_error_m = e.position_xy.x();
    for (int k = 0; k < 3; ++k) m->final_rotation_error_rad[k] = e.rotation_W(k);
    for (int k = 0; k < 2; ++k) m->final_position_error_m[k] = e.position_xy(k);
    m->final_yaw_error_rad = e.yaw_rad;
    // Converged: entered for good and held at least settle_hold_s (half a
    // control step of slack for the samples' spacing).
    m->converged = inside && t - entered_ >= cfg_.settle_hold_s - 0.5 / cfg_.rate_hz;
    m->settle_time_s = m->converged ? entered_ : -1.0;
  }

 private:
  ControlConfig cfg_;
  Eigen::Vector3d ref_B_;
  TargetPose target_;
  PoseError start_;
  YawUnwrapper yaw_;
  bool was_inside_ = false;
  double entered_ = 0.0;
};

Simulation::Simulation(const Scenario& s)
    : scenario_(s),
      world_(s),
      pivot_B_(PivotPoint_B(s)),
      control_every_(ControlEvery(s)),
      external_(s.robots.size()),
      winch_external_(s.tethers.size(), false),
      readings_(s.tethers.size()),
      robots_(s.robots.size()) {
  if (s.control.enabled) control_ = std::make_unique<ControllerBank>(s);
  scorer_ = std::make_unique<ControlScorer>(s, world_.Block());
  metrics_.tethers.resize(s.tethers.size());
  for (std::size_t i = 0; i < s.tethers.size(); ++i) metrics_.tethers[i].name = s.tethers[i].name;
  metrics_.control.enabled = control_ != nullptr;
  columns_ = TimeseriesColumns(s);
}

Simulation::~Simulation() = default;

std::vector<std::string> Simulation::link_columns() const { return LinkColumns(scenario_); }

void Simulation::Sample(std::vector<double>* row) const {
  row->clear();
  const BlockState b = world_.Block();
  const Eigen::Vector3d pivot = b.p_WB_m + b.R_WB * pivot_B_;
  const SupportSet support = GroundSupport(world_.BlockGroundContacts(), scenario_.control.contact_gap_m);
  *row = {world_.time_s(), b.p_WB_m.x(),   b.p_WB_m.y(),  b.p_WB_m.z(),   b.angle_rad,      b.v_WB_m_s.x(),
          b.v_WB_m_s.z(),  b.w_WB_rad_s.y(), pivot.x(),   pivot.y(),      b.roll_rad,       b.pitch_rad,
          b.yaw_rad,       b.R_WB.w(),     b.R_WB.x(),    b.R_WB.y(),     b.R_WB.z(),       b.v_WB_m_s.y(),
          b.w_WB_rad_s.x(), b.w_WB_rad_s.z(), static_cast<double>(support.type),
          static_cast<double>(support.p_W.size()), support.centroid_W.x(), support.centroid_W.y()};
  for (int i = 0; i < world_.num_tethers(); ++i) {
    const TetherReading& r = world_.Tether(i);
    row->insert(row->end(), {r.tension_N, r.block_end_N, r.far_end_N, std::atan2(r.u_block.z(), r.u_block.x()),
                             r.stretch});
    if (control_) row->push_back(control_->desired_N(i));
    if (scenario_.tethers[static_cast<std::size_t>(i)].end.type == TetherEndType::kWinch)
      row->insert(row->end(), {r.winch_length_m, r.winch_speed_m_s, r.winch_torque_N_m});
  }
  for (int i = 0; i < world_.num_robots(); ++i) {
    const RobotState r = world_.Robot(i);
    double tq = 0;
    for (double w : r.wheel_torque_N_m) tq += w / 4.0;
    row->insert(row->end(), {r.p_m.x(), r.p_m.y(), r.heading_rad, r.forward_speed_m_s, tq});
    if (control_) row->push_back(CommandColumn(i));
  }
  if (control_) {
    const GraspCommand& g = control_->last();
    row->insert(row->end(), {g.holding ? 1.0 : 0.0, static_cast<double>(g.status), g.residual_N, g.residual_N_m,
                             static_cast<double>(g.waypoint), g.stalled ? 1.0 : 0.0});
  }
}

void Simulation::SampleLinks(std::vector<double>* row) const {
  row->clear();
  row->push_back(world_.time_s());
  for (int i = 0; i < world_.num_tethers(); ++i)
    for (const Eigen::Vector3d& p : world_.TetherPoints(i)) row->insert(row->end(), {p.x(), p.y(), p.z()});
}

// The timeseries' command column of a robot: the built-in tracker's forward
// command, or the mean of the left and right commands sent from outside when
// they are of the column's kind (NaN when they are not: torques under a
// velocity tracker's rad/s column, or speeds under a torque tracker's).
double Simulation::CommandColumn(int robot) const {
  const External& x = external_.at(static_cast<std::size_t>(robot));
  if (!x.on) return control_->command(robot);
  const bool torque_column = TorqueCommanded(scenario_, robot);
  return x.torque == torque_column ? 0.5 * (x.left + x.right) : std::numeric_limits<double>::quiet_NaN();
}

bool Simulation::Step(const ControlHook& after_control) {
  if (world_.fault()) return false;
  if (in_hook_) throw std::logic_error("a simulation cannot be stepped from inside its own controller");
  const long step = world_.steps();
  ControlMetrics& cm = metrics_.control;
  if (control_ && control_->Due(step)) {
    const BlockState b = world_.Block();
    for (int i = 0; i < world_.num_tethers(); ++i) readings_[static_cast<std::size_t>(i)] = world_.Tether(i);
    for (int i = 0; i < world_.num_robots(); ++i) robots_[static_cast<std::size_t>(i)] = world_.Robot(i);
    for (const RobotCommand& c : control_->Update(world_.time_s(), b, world_.BlockGroundContacts(), readings_, robots_)) {
      if (external_[static_cast<std::size_t>(c.robot)].on) continue;
      if (c.wheel.torque) {
        world_.CommandWheelTorques(c.robot, c.wheel.left, c.wheel.right);
      } else {
        world_.CommandWheelSpeeds(c.robot, c.wheel.left, c.wheel.right);
      }
    }
    for (const WinchCommand& c : control_->winch_commands()) {
      if (winch_external_[static_cast<std::size_t>(c.tether)]) continue;
      if (c.torque) {
        world_.CommandWinchTorque(c.tether, c.value);
      } else {
        world_.CommandWinchSpeed(c.tether, c.value);
      }
    }
    const GraspCommand& g = control_->last();
    if (g.status == GraspStatus::kMet) ++cm.ok_steps;
    if (g.status == GraspStatus::kOutOfReach) ++cm.infeasible_steps;
    if (g.status == GraspStatus::kWithinReach) ++cm.within_reach_steps;
    if (g.status == GraspStatus::kFailed) ++cm.failed_steps;
    if (g.support_held) ++cm.support_held_steps;
    cm.max_residual_N = std::max(cm.max_residual_N, g.residual_N);
    cm.max_residual_N_m = std::max(cm.max_residual_N_m, g.residual_N_m);
    for (const int t : control_->tethers())
      metrics_.tethers[static_cast<std::size_t>(t)].tracking_error_N.Add(
          readings_[static_cast<std::size_t>(t)].tension_N - control_->desired_N(t));
  }
  if (after_control && step % control_every_ == 0) {
    in_hook_ = true;
    try {
      after_control();
    } catch (...) {
      in_hook_ = false;
      throw;
    }
    in_hook_ = false;
  }
  world_.Step();
  if (world_.fault()) return false;
  if (world_.solver_iterations() > 0) metrics_.solver_iterations.Add(world_.solver_iterations());
  for (int i = 0; i < world_.num_tethers(); ++i) {
    const TetherReading& r = world_.Tether(i);
    TetherMetrics& m = metrics_.tethers[static_cast<std::size_t>(i)];
    m.tension_N.Add(r.tension_N);
    m.block_end_N.Add(r.block_end_N);
    m.far_end_N.Add(r.far_end_N);
    m.stretch.Add(r.stretch);
    m.final_tension_N = r.tension_N;
  }
  if (control_ && control_->Due(step + 1)) {
    scorer_->Add(world_.time_s(), world_.Block(), &cm);
    for (int i = 0; i < world_.num_robots(); ++i)
      for (double w : world_.Robot(i).wheel_torque_N_m) cm.max_wheel_torque_N_m = std::max(cm.max_wheel_torque_N_m, std::abs(w));
  }
  return true;
}

bool Simulation::Settled() const {
  const ControlMetrics& cm = metrics_.control;
  const double hold_s = scenario_.control.stop_after_settled_s;
  return control_ && hold_s > 0 && cm.converged && world_.time_s() - cm.settle_time_s >= hold_s - 0.5 * world_.time_step_s();
}

RunResult Simulation::Run(const RowSink& rows, const RowSink& links, const Progress& progress, long end_step,
                          const ControlHook& after_control) {
  const double dt = world_.time_step_s();
  const long total = end_step >= 0 ? end_step : std::lround(scenario_.duration_s / dt);
  const long every = OutputEvery(scenario_);
  std::vector<double> row;
  auto emit = [&]() {
    if (rows) {
      Sample(&row);
      rows(row);
    }
    if (links) {
      SampleLinks(&row);
      links(row);
    }
  };
  emit();
  while (world_.steps() < total) {
    if (!Step(after_control)) break;
    const long n = world_.steps();
    const bool settled = Settled();
    if (n % every == 0 || settled) emit();
    if (settled) break;
    if (progress && n % 1000 == 0) progress(world_.time_s(), n);
  }
  return Result();
}

RunResult Simulation::Result() const {
  RunResult res;
  res.metrics = metrics_;
  if (control_) {
    ControlMetrics& cm = res.metrics.control;
    const GraspController& g = control_->grasp();
    cm.waypoint_reached_s = g.mode().state().reached_s;
    cm.stall_s = g.progress().first_stall_s();
    cm.stall_reason = g.progress().reason();
    cm.stalled_steps = g.progress().stalled_steps();
  }
  res.fault = world_.fault();
  res.steps = world_.steps();
  res.sim_s = world_.time_s();
  res.final_block = world_.Block();
  return res;
}

void Simulation::CommandWheelSpeeds(int robot, double left_rad_s, double right_rad_s) {
  world_.CommandWheelSpeeds(robot, left_rad_s, right_rad_s);
  external_.at(static_cast<std::size_t>(robot)) = {true, false, left_rad_s, right_rad_s};
}

void Simulation::CommandWheelTorques(int robot, double left_N_m, double right_N_m) {
  world_.CommandWheelTorques(robot, left_N_m, right_N_m);
  external_.at(static_cast<std::size_t>(robot)) = {true, true, left_N_m, right_N_m};
}

void Simulation::CommandWinchTorque(int tether, double torque_N_m) {
  world_.CommandWinchTorque(tether, torque_N_m);
  winch_external_.at(static_cast<std::size_t>(tether)) = true;
}

void Simulation::CommandWinchSpeed(int tether, double speed_rad_s) {
  world_.CommandWinchSpeed(tether, speed_rad_s);
  winch_external_.at(static_cast<std::size_t>(tether)) = true;
}

void Simulation::CommandDesiredTension(int tether, double desired_N) {
  if (!control_) throw std::invalid_argument("control.enabled is false: no tension tracker follows a desired tension");
  if (tether < 0 || tether >= world_.num_tethers()) throw std::out_of_range("no tether " + std::to_string(tether));
  if (!std::isfinite(desired_N)) throw std::invalid_argument("the desired tension must be finite");
  control_->OverrideDesired(tether, desired_N);
  const auto& ts = control_->tethers();
  const auto k = static_cast<std::size_t>(std::find(ts.begin(), ts.end(), tether) - ts.begin());
  if (const int robot = control_->robots()[k]; robot >= 0) {
    external_.at(static_cast<std::size_t>(robot)).on = false;
  } else {
    winch_external_.at(static_cast<std::size_t>(tether)) = false;   // back on its tracker
  }
}

void Simulation::UseBuiltin(int robot, bool on) {
  External& x = external_.at(static_cast<std::size_t>(robot));
  const int tether = TetherOfRobot(robot);
  if (!on) {
    if (x.on) return;
    // Its last command stays on: its tracker's or station keeper's, or its drive.
    const bool builtin = tether >= 0 || (control_ && control_->Keeps(robot));
    const bool torque = builtin ? TorqueCommanded(scenario_, robot)
                                : scenario_.robots[static_cast<std::size_t>(robot)].drive.mode == DriveMode::kTorque;
    const double value = builtin ? control_->command(robot) : 0.0;
    x = {true, torque, value, value};
    return;
  }
  x.on = false;
  if (tether >= 0) {
    control_->OverrideDesired(tether, std::nullopt);
  } else {
    ApplyScenarioDrive(robot);
  }
}

bool Simulation::UsesBuiltin(int robot) const { return !external_.at(static_cast<std::size_t>(robot)).on; }

void Simulation::ApplyScenarioDrive(int robot) {
  const DriveConfig& d = scenario_.robots.at(static_cast<std::size_t>(robot)).drive;
  if (d.mode == DriveMode::kTorque) {
    world_.CommandWheelTorques(robot, d.wheel_torque_N_m, d.wheel_torque_N_m);
  } else {
    world_.CommandWheelSpeeds(robot, d.wheel_speed_rad_s, d.wheel_speed_rad_s);
  }
}

double Simulation::desired_N(int tether) const {
  if (tether < 0 || tether >= world_.num_tethers()) throw std::out_of_range("no tether " + std::to_string(tether));
  return control_ ? control_->desired_N(tether) : 0.0;
}

int Simulation::TetherOfRobot(int robot) const {
  if (robot < 0 || robot >= world_.num_robots()) throw std::out_of_range("no robot " + std::to_string(robot));
  return control_ ? control_->TetherOfRobot(robot) : -1;
}

}  // namespace tethersim
