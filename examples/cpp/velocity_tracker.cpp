// The report's velocity tension tracker (thesis ch. 3.2) written in C++ over
// the installed tethersim library: each robot that holds a tether drives its
// wheels from its tether's desired tension (the built-in grasp controller's)
// and its measured tension, steering to keep the tether in line behind it;
// the built-in trackers are switched off. Writes the run's timeseries CSV.
//
//   velocity_tracker [SCENARIO] [--set key=value ...] [--out FILE.csv]
//
// SCENARIO defaults to tethersim's embedded default. Prints whether the block
// converged and the settle time; exit status 0 when it did, 1 when not, 2 on
// bad input. World frame, SI units throughout.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <tethersim/app/simulation.h>
#include <tethersim/app/timeseries_writer.h>
#include <tethersim/scenario/input_error.h>
#include <tethersim/scenario/scenario_loader.h>
#include <tethersim/version.h>

namespace {

double Clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

// One robot's tracker: tension error -> chassis step -> wheel speed targets [rad/s].
class VelocityTracker {
 public:
  VelocityTracker(const tethersim::TrackerConfig& cfg, const tethersim::RobotModel& robot, double dt_s)
      : cfg_(cfg), r_(robot.wheel_radius_m), half_track_(0.5 * robot.track_m),
        max_speed_(robot.max_wheel_speed_rad_s), dt_s_(dt_s) {}

  // Left and right wheel speed targets [rad/s] for a desired and measured
  // tension [N] and the heading error [rad] of the tether behind the robot.
  std::pair<double, double> Update(double desired_N, double measured_N, double heading_error_rad) {
    if (!filtered_N_) {
      filtered_N_ = measured_N;
    } else {
      const double a = cfg_.error_filter_s > 0 ? dt_s_ / (cfg_.error_filter_s + dt_s_) : 1.0;
      *filtered_N_ += a * (measured_N - *filtered_N_);
    }
    const double e = desired_N - *filtered_N_;
    double step_m = std::abs(e) <= cfg_.tension_tolerance_N ? 0.0 : cfg_.step_gain_m_N * e;
    if (e < 0) step_m *= cfg_.overshoot_scale;
    const double value = Clamp(cfg_.position_gain_1_s * step_m / r_, -max_speed_, max_speed_);
    const double steer = cfg_.steer_gain_1_s * heading_error_rad * half_track_ / r_;
    return {Clamp(value - steer, -max_speed_, max_speed_), Clamp(value + steer, -max_speed_, max_speed_)};
  }

 private:
  tethersim::TrackerConfig cfg_;
  double r_, half_track_, max_speed_, dt_s_;
  std::optional<double> filtered_N_;   // low-passed measured tension [N]
};

// The heading from the block attachment to the hitch, minus the robot's, wrapped to [-pi, pi].
double HeadingError(double heading_rad, const Eigen::Vector3d& attach_W, const Eigen::Vector3d& hitch_W) {
  const double dx = hitch_W.x() - attach_W.x(), dy = hitch_W.y() - attach_W.y();
  if (std::hypot(dx, dy) < 1e-9) return 0.0;
  return std::remainder(std::atan2(dy, dx) - heading_rad, 2.0 * M_PI);
}

struct Pair {
  int tether;
  int robot;
  VelocityTracker tracker;
};

}  // namespace

int main(int argc, char** argv) {
  std::string path, out;
  std::vector<std::string> overrides;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--set" || a == "--out") && i + 1 < argc) {
      (a == "--set" ? overrides.emplace_back() : out) = argv[++i];
    } else if (a.rfind("--", 0) == 0 || !path.empty()) {
      std::fprintf(stderr, "usage: velocity_tracker [SCENARIO] [--set key=value ...] [--out FILE.csv]\n");
      return 2;
    } else {
      path = a;
    }
  }
  try {
    const tethersim::Scenario scenario = tethersim::LoadScenario(path, overrides);
    tethersim::Simulation sim(scenario);
    const double dt_s = static_cast<double>(sim.control_every()) * sim.world().time_step_s();
    std::vector<Pair> pairs;
    for (int r = 0; r < static_cast<int>(scenario.robots.size()); ++r) {
      const int t = sim.TetherOfRobot(r);
      if (t < 0) continue;
      pairs.push_back({t, r, VelocityTracker(scenario.robots[static_cast<std::size_t>(r)].tracker, scenario.robot, dt_s)});
      sim.UseBuiltin(r, false);
    }
    const bool block_end = scenario.control.track_block_end;
    auto control = [&]() {
      const tethersim::World& w = sim.world();
      for (Pair& p : pairs) {
        const tethersim::TetherReading& reading = w.Tether(p.tether);
        const tethersim::RobotState robot = w.Robot(p.robot);
        const double he = HeadingError(robot.heading_rad, reading.p_block_attach_m, robot.p_hitch_m);
        const auto [left, right] =
            p.tracker.Update(sim.desired_N(p.tether), block_end ? reading.block_end_N : reading.tension_N, he);
        sim.CommandWheelSpeeds(p.robot, left, right);
      }
    };
    std::optional<tethersim::TimeseriesWriter> csv;
    if (!out.empty()) csv.emplace(out, sim.columns());
    const tethersim::Simulation::RowSink rows = [&](const std::vector<double>& row) {
      if (csv) csv->Row(row);
    };
    const tethersim::RunResult r = sim.Run(rows, {}, {}, -1, control);
    if (r.fault) {
      std::fprintf(stderr, "velocity_tracker: the simulation broke a limit: %s\n", r.fault->ToString().c_str());
      return 1;
    }
    if (csv) csv->Commit();
    const tethersim::ControlMetrics& c = r.metrics.control;
    std::printf("tethersim %s, %s: ", TETHERSIM_VERSION_STRING, scenario.name.c_str());
    if (c.converged) {
      std::printf("converged: inside the tolerances from t = %.3f s (angle error %+.4f rad, x error %+.4f m)\n",
                  c.settle_time_s, c.final_angle_error_rad, c.final_x_error_m);
      return 0;
    }
    std::printf("NOT converged after %.1f s\n", r.sim_s);
    return 1;
  } catch (const tethersim::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
