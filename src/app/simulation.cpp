#include "tethersim/app/simulation.h"

#include <algorithm>
#include <cmath>

#include "tethersim/control/controller_bank.h"
#include "tethersim/control/object_estimate.h"
#include "tethersim/control/pose_target.h"
#include "tethersim/scenario/initial_pose.h"

namespace tethersim {
namespace {

// Scores the block's pose against the final target at each control step:
// converged means inside both tolerances from the settle time to the end.
class ControlScorer {
 public:
  ControlScorer(const Scenario& s, const BlockState& start)
      : cfg_(s.control), ref_B_(ReferencePoint_B(s)) {
    const Eigen::Vector3d p0 = start.p_WB_m + start.R_WB * ref_B_;
    target_ = ControlTargets(cfg_, s.block.yaw_rad, p0.head<2>()).back();
    start_ = ComputePoseError(target_, start.R_WB.toRotationMatrix(), p0, cfg_.tilt_axis);
  }

  void Add(double t, const BlockState& b, ControlMetrics* m) {
    const Eigen::Matrix3d R = b.R_WB.toRotationMatrix();
    const PoseError e = ComputePoseError(target_, R, b.p_WB_m + R * ref_B_, cfg_.tilt_axis);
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
    m->converged = inside;
    m->settle_time_s = inside ? entered_ : -1.0;
  }

 private:
  ControlConfig cfg_;
  Eigen::Vector3d ref_B_;
  TargetPose target_;
  PoseError start_;
  bool was_inside_ = false;
  double entered_ = 0.0;
};

}  // namespace

Simulation::Simulation(const Scenario& s) : scenario_(s), world_(s), pivot_B_(PivotPoint_B(s)) {
  if (s.control.enabled) control_ = std::make_unique<ControllerBank>(s);
  columns_ = {"time_s",        "block_x_m",      "block_y_m",           "block_z_m",     "block_angle_rad",
              "block_vx_m_s",  "block_vz_m_s",   "block_omega_y_rad_s", "pivot_x_m",     "pivot_y_m",
              "block_roll_rad", "block_pitch_rad", "block_yaw_rad",     "block_qw",      "block_qx",
              "block_qy",      "block_qz",       "block_vy_m_s",        "block_omega_x_rad_s", "block_omega_z_rad_s",
              "support_type",  "support_points", "support_x_m",         "support_y_m"};
  for (const TetherSpec& t : s.tethers) {
    for (const char* c : {"_tension_N", "_block_end_N", "_far_end_N", "_angle_rad", "_stretch"})
      columns_.push_back(t.name + c);
    if (control_) columns_.push_back(t.name + "_desired_N");
  }
  for (const RobotSpec& r : s.robots) {
    for (const char* c : {"_x_m", "_y_m", "_heading_rad", "_speed_m_s", "_wheel_torque_N_m"})
      columns_.push_back(r.name + c);
    if (control_)
      columns_.push_back(r.name + (r.tracker.type == TrackerType::kTorque ? "_command_N_m" : "_command_rad_s"));
  }
  if (control_) {
    for (const char* c : {"control_holding", "control_status", "control_residual_N", "control_residual_N_m",
                          "control_waypoint", "control_stalled"})
      columns_.push_back(c);
  }
}

Simulation::~Simulation() = default;

std::vector<std::string> Simulation::link_columns() const {
  std::vector<std::string> c = {"time_s"};
  for (const TetherSpec& t : scenario_.tethers)
    for (int k = 0; k <= scenario_.tether.links; ++k)
      for (const char* a : {"_x_m", "_y_m", "_z_m"}) c.push_back(t.name + "_p" + std::to_string(k) + a);
  return c;
}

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
  }
  for (int i = 0; i < world_.num_robots(); ++i) {
    const RobotState r = world_.Robot(i);
    double tq = 0;
    for (double w : r.wheel_torque_N_m) tq += w / 4.0;
    row->insert(row->end(), {r.p_m.x(), r.p_m.y(), r.heading_rad, r.forward_speed_m_s, tq});
    if (control_) row->push_back(control_->command(i));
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

RunResult Simulation::Run(const RowSink& rows, const RowSink& links, const Progress& progress) {
  RunResult res;
  const double dt = world_.time_step_s();
  const long total = std::lround(scenario_.duration_s / dt);
  const long every = std::max<long>(1, std::lround(1.0 / (scenario_.output.rate_hz * dt)));
  res.metrics.tethers.resize(scenario_.tethers.size());
  for (std::size_t i = 0; i < scenario_.tethers.size(); ++i) res.metrics.tethers[i].name = scenario_.tethers[i].name;
  ControlMetrics& cm = res.metrics.control;
  cm.enabled = control_ != nullptr;
  ControlScorer scorer(scenario_, world_.Block());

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
  std::vector<TetherReading> readings(scenario_.tethers.size());
  std::vector<RobotState> robots(scenario_.robots.size());
  for (long step = 0; step < total; ++step) {
    if (control_ && control_->Due(step)) {
      const BlockState b = world_.Block();
      for (int i = 0; i < world_.num_tethers(); ++i) readings[static_cast<std::size_t>(i)] = world_.Tether(i);
      for (int i = 0; i < world_.num_robots(); ++i) robots[static_cast<std::size_t>(i)] = world_.Robot(i);
      for (const RobotCommand& c : control_->Update(world_.time_s(), b, world_.BlockGroundContacts(), readings, robots)) {
        if (c.wheel.torque) {
          world_.CommandWheelTorques(c.robot, c.wheel.left, c.wheel.right);
        } else {
          world_.CommandWheelSpeeds(c.robot, c.wheel.left, c.wheel.right);
        }
      }
      const GraspCommand& g = control_->last();
      if (g.status == AllocationStatus::kOk) ++cm.ok_steps;
      if (g.status == AllocationStatus::kInfeasible) ++cm.infeasible_steps;
      if (g.status == AllocationStatus::kFailed) ++cm.failed_steps;
      cm.max_residual_N = std::max(cm.max_residual_N, g.residual_N);
      cm.max_residual_N_m = std::max(cm.max_residual_N_m, g.residual_N_m);
      for (std::size_t k = 0; k < control_->tethers().size(); ++k) {
        const int t = control_->tethers()[k];
        res.metrics.tethers[static_cast<std::size_t>(t)].tracking_error_N.Add(
            readings[static_cast<std::size_t>(t)].tension_N - g.desired_N(static_cast<int>(k)));
      }
    }
    world_.Step();
    if (world_.fault()) {
      res.fault = world_.fault();
      break;
    }
    for (int i = 0; i < world_.num_tethers(); ++i) {
      const TetherReading& r = world_.Tether(i);
      TetherMetrics& m = res.metrics.tethers[static_cast<std::size_t>(i)];
      m.tension_N.Add(r.tension_N);
      m.block_end_N.Add(r.block_end_N);
      m.far_end_N.Add(r.far_end_N);
      m.stretch.Add(r.stretch);
      m.final_tension_N = r.tension_N;
    }
    if (control_ && control_->Due(step + 1)) {
      const BlockState b = world_.Block();
      scorer.Add(world_.time_s(), b, &cm);
      for (int i = 0; i < world_.num_robots(); ++i)
        for (double w : world_.Robot(i).wheel_torque_N_m) cm.max_wheel_torque_N_m = std::max(cm.max_wheel_torque_N_m, std::abs(w));
    }
    const double hold_s = scenario_.control.stop_after_settled_s;
    const bool settled = control_ && hold_s > 0 && cm.converged && world_.time_s() - cm.settle_time_s >= hold_s - 0.5 * dt;
    if ((step + 1) % every == 0 || settled) emit();
    if (settled) break;
    if (progress && (step + 1) % 1000 == 0) progress(world_.time_s(), step + 1);
  }
  if (control_) {
    const GraspController& g = control_->grasp();
    cm.waypoint_reached_s = g.mode().state().reached_s;
    cm.stall_s = g.progress().first_stall_s();
    cm.stall_reason = g.progress().reason();
    cm.stalled_steps = g.progress().stalled_steps();
  }
  res.steps = world_.steps();
  res.sim_s = world_.time_s();
  res.final_block = world_.Block();
  return res;
}

}  // namespace tethersim
