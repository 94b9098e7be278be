// The poses along the task the attachment planner also scores a set at, and
// the scenario from one of them (waystations.h). World frame W; metres, radians.
#include "control/waystations.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "control/planner_geometry.h"
#include "tethersim/control/repositioner.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/object_geometry.h"

namespace tethersim::planning {

void Apply(const Waystation& w, Scenario* v) {
  v->block.x_m = w.x_m;
  v->block.y_m = w.y_m;
  v->block.yaw_rad = w.yaw_rad;
  v->block.angle_rad = w.angle_rad;
  v->block.angle_y_rad = w.angle_y_rad;
  v->control.target_dx_m = w.target_dx_m;
  v->control.target_dy_m = w.target_dy_m;
  v->control.target_yaw_rad = w.target_yaw_rad;
  v->control.target_angle_rad = w.target_angle_rad;
  v->control.path = w.path;
  // The robots that reposition (a winch's carrier and a torque tracker keep their places).
  std::vector<bool> moves(v->robots.size(), false);
  for (const TetherSpec& t : v->tethers)
    if (EndRepositions(*v, t.end)) moves[static_cast<std::size_t>(t.end.robot_index)] = true;
  for (std::size_t i = 0; i < v->robots.size(); ++i) {
    RobotSpec& r = v->robots[i];
    if (v->control.reposition.enabled && moves[i] && w.turn_rad != 0.0) {
      // A repositioning robot keeps its bearing in the block's frame: it
      // turns with the block about the reference point.
      const Eigen::Vector2d d = Eigen::Rotation2Dd(w.turn_rad) * Eigen::Vector2d(r.x_m - w.ref0_x_m, r.y_m - w.ref0_y_m);
      r.x_m = w.ref0_x_m + d.x();
      r.y_m = w.ref0_y_m + d.y();
      r.heading_rad = std::remainder(r.heading_rad + w.turn_rad, kTwoPi);
    }
    r.x_m += w.shift_x_m;
    r.y_m += w.shift_y_m;
  }
}

std::vector<Waystation> Waystations(const Scenario& s) {
  std::vector<Waystation> out;
  const int n = s.plan.path_samples;
  const ControlConfig& c = s.control;
  if (n <= 0 || RollingRadius(s.block, TiltAxis_B(c.tilt_axis)) > 0) return out;
  std::vector<PoseTarget> path = c.path;
  if (path.empty()) path.push_back({c.target_dx_m, c.target_dy_m, c.target_yaw_rad, c.target_angle_rad, 0.0});
  const bool tilt_x = c.tilt_axis == TiltAxis::kX;
  const Eigen::Vector3d ref0 = InitialBlockPose(s) * ReferencePoint_B(s);
  PoseTarget prev;
  prev.tilt_rad = tilt_x ? s.block.angle_rad : s.block.angle_y_rad;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const PoseTarget& to = path[k];
    for (int j = 1; j <= n; ++j) {
      const double f = static_cast<double>(j) / (n + 1);
      PoseTarget at;
      at.dx_m = prev.dx_m + f * (to.dx_m - prev.dx_m);
      at.dy_m = prev.dy_m + f * (to.dy_m - prev.dy_m);
      at.yaw_rad = prev.yaw_rad + f * (to.yaw_rad - prev.yaw_rad);
      at.tilt_rad = prev.tilt_rad + f * (to.tilt_rad - prev.tilt_rad);
      if (std::abs(at.tilt_rad) > 1.5) continue;   // past what a start pose can be (block.angle_rad, angle_y_rad: +-pi/2)
      Waystation w;
      w.x_m = s.block.x_m;
      w.y_m = s.block.y_m;
      w.yaw_rad = s.block.yaw_rad + at.yaw_rad;
      w.angle_rad = tilt_x ? at.tilt_rad : s.block.angle_rad;
      w.angle_y_rad = tilt_x ? s.block.angle_y_rad : at.tilt_rad;
      w.shift_x_m = at.dx_m;
      w.shift_y_m = at.dy_m;
      w.turn_rad = at.yaw_rad;
      w.ref0_x_m = ref0.x();
      w.ref0_y_m = ref0.y();
      for (std::size_t r = k; r < path.size(); ++r) {
        PoseTarget rest = path[r];
        rest.dx_m -= at.dx_m;
        rest.dy_m -= at.dy_m;
        rest.yaw_rad -= at.yaw_rad;
        w.path.push_back(rest);
      }
      if (c.path.empty()) {
        w.target_dx_m = w.path.front().dx_m;
        w.target_dy_m = w.path.front().dy_m;
        w.target_yaw_rad = w.path.front().yaw_rad;
        w.target_angle_rad = w.path.front().tilt_rad;
        w.path.clear();
      } else {
        w.target_dx_m = c.target_dx_m;
        w.target_dy_m = c.target_dy_m;
        w.target_yaw_rad = c.target_yaw_rad;
        w.target_angle_rad = c.target_angle_rad;
      }
      // Move the block so that its reference point is where the leg has it.
      // The start's reference point: the remaining targets may name the
      // other pivot edge (a path that tilts back), the block's point does not change.
      Scenario v = s;
      Apply(w, &v);
      const Eigen::Vector3d ref = InitialBlockPose(v) * ReferencePoint_B(s);
      w.x_m += ref0.x() + at.dx_m - ref.x();
      w.y_m += ref0.y() + at.dy_m - ref.y();
      char label[96];
      std::snprintf(label, sizeof label, "%d/%d of the way to %s", j, n + 1,
                    c.path.empty() ? std::string("the target").c_str() : ("waypoint " + std::to_string(k)).c_str());
      w.label = label;
      out.push_back(w);
    }
    prev = to;
  }
  return out;
}

}  // namespace tethersim::planning
