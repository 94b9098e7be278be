#include "tethersim/app/simulation.h"

#include <algorithm>
#include <cmath>

#include "tethersim/control/controller_bank.h"

namespace tethersim {
namespace {

// Updates the control metrics with the block's state at time t.
class ControlScorer {
 public:
  ControlScorer(const Scenario& s, double angle0, double x0)
      : cfg_(s.control), angle0_(angle0), x0_(x0), x_target_(x0 + s.control.target_dx_m) {}

  void Add(double t, double angle, double x, ControlMetrics* m) {
    const double ea = cfg_.target_angle_rad - angle;
    const double ex = x_target_ - x;
    const bool inside = std::abs(ea) <= cfg_.angle_tolerance_rad && std::abs(ex) <= cfg_.x_tolerance_m;
    if (inside && !was_inside_) entered_ = t;
    was_inside_ = inside;
    // Overshoot: how far past the target, in the direction of travel.
    const double da = cfg_.target_angle_rad - angle0_;
    const double dx = x_target_ - x0_;
    if (std::abs(da) > 1e-12) m->angle_overshoot_rad = std::max(m->angle_overshoot_rad, -ea * (da > 0 ? 1 : -1));
    if (std::abs(dx) > 1e-12) m->x_overshoot_m = std::max(m->x_overshoot_m, -ex * (dx > 0 ? 1 : -1));
    m->final_angle_error_rad = ea;
    m->final_x_error_m = ex;
    m->converged = inside;
    m->settle_time_s = inside ? entered_ : -1.0;
  }

 private:
  ControlConfig cfg_;
  double angle0_, x0_, x_target_;
  bool was_inside_ = false;
  double entered_ = 0.0;
};

}  // namespace

Simulation::Simulation(const Scenario& s) : scenario_(s), world_(s) {
  if (s.control.enabled) control_ = std::make_unique<ControllerBank>(s, world_.Block());
  columns_ = {"time_s",          "block_x_m",           "block_y_m",  "block_z_m", "block_angle_rad",
              "block_vx_m_s",    "block_vz_m_s",        "block_omega_y_rad_s", "pivot_x_m"};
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
    columns_.push_back("control_holding");
    columns_.push_back("control_status");   // 0 ok, 1 clamped or infeasible, 2 singular
    columns_.push_back("control_condition");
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
  *row = {world_.time_s(), b.p_WB_m.x(), b.p_WB_m.y(), b.p_WB_m.z(), b.angle_rad,
          b.v_WB_m_s.x(),  b.v_WB_m_s.z(), b.w_WB_rad_s.y(), b.p_pivot_m.x()};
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
    const double status = g.status == ForceStatus::kSingular ? 2 : (g.clamped || g.status == ForceStatus::kInfeasible ? 1 : 0);
    row->insert(row->end(), {g.holding ? 1.0 : 0.0, status, std::min(g.condition, 1e300)});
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
  const BlockState start = world_.Block();
  ControlScorer scorer(scenario_, start.angle_rad, GraspController::ReferenceX(scenario_, start));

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
  std::vector<double> robot_speeds(scenario_.robots.size(), 0.0);
  for (long step = 0; step < total; ++step) {
    if (control_ && control_->Due(step)) {
      const BlockState b = world_.Block();
      for (int i = 0; i < world_.num_tethers(); ++i) readings[static_cast<std::size_t>(i)] = world_.Tether(i);
      for (int i = 0; i < world_.num_robots(); ++i)
        robot_speeds[static_cast<std::size_t>(i)] = world_.Robot(i).forward_speed_m_s;
      for (const RobotCommand& c : control_->Update(b, readings, robot_speeds)) {
        if (c.wheel.torque) {
          world_.CommandWheelTorques(c.robot, c.wheel.value, c.wheel.value);
        } else {
          world_.CommandWheelSpeeds(c.robot, c.wheel.value, c.wheel.value);
        }
      }
      const GraspCommand& g = control_->last();
      if (g.status == ForceStatus::kSingular) ++cm.singular_steps;
      if (g.status == ForceStatus::kInfeasible) ++cm.infeasible_steps;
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
      scorer.Add(world_.time_s(), b.angle_rad, GraspController::ReferenceX(scenario_, b), &cm);
      for (int i = 0; i < world_.num_robots(); ++i)
        for (double w : world_.Robot(i).wheel_torque_N_m) cm.max_wheel_torque_N_m = std::max(cm.max_wheel_torque_N_m, std::abs(w));
    }
    const double hold_s = scenario_.control.stop_after_settled_s;
    const bool settled = control_ && hold_s > 0 && cm.converged && world_.time_s() - cm.settle_time_s >= hold_s - 0.5 * dt;
    if ((step + 1) % every == 0 || settled) emit();
    if (settled) break;
    if (progress && (step + 1) % 1000 == 0) progress(world_.time_s(), step + 1);
  }
  res.steps = world_.steps();
  res.sim_s = world_.time_s();
  res.final_block = world_.Block();
  return res;
}

}  // namespace tethersim
