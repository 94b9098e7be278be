#include "tethersim/app/scene_json.h"

#include <nlohmann/json.hpp>

#include "tethersim/control/pose_target.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/object_geometry.h"

namespace tethersim {
namespace {

using Json = nlohmann::ordered_json;

Json Vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json Pose(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return {{"p_m", Vec(X.translation())}, {"q_wxyz", Json::array({q.w(), q.x(), q.y(), q.z()})}};
}

const char* EndType(TetherEndType t) {
  switch (t) {
    case TetherEndType::kRobot: return "robot";
    case TetherEndType::kFixed: return "fixed";
    case TetherEndType::kPath: return "path";
    case TetherEndType::kForce: return "force";
    case TetherEndType::kWinch: return "winch";
  }
  return "unknown";
}

}  // namespace

Eigen::Isometry3d TargetBlockPose(const Scenario& s) {
  const Eigen::Vector3d ref0 = InitialBlockPose(s) * ReferencePoint_B(s);
  const TargetPose t = ControlTargets(s.control, s.block.yaw_rad, ref0.head<2>()).back();
  return TargetPlacement(t, ReferencePoint_B(s), ObjectVertices_B(s.block));
}

std::string SceneJson(const Scenario& s) {
  Json j;
  j["scenario"] = s.name;
  j["block"] = {{"shape", ToString(s.block.shape)}, {"size_m", Vec(s.block.size_m)}, {"initial", Pose(InitialBlockPose(s))}};
  if (s.block.shape == ObjectShape::kCylinder) {
    j["block"]["cylinder_axis"] = std::string(1, "xyz"[static_cast<int>(s.block.cylinder_axis)]);
    j["block"]["radius_m"] = 0.5 * s.block.size_m[(static_cast<int>(s.block.cylinder_axis) + 1) % 3];
  }
  // The solid's convex parts in the body frame, for drawing any shape.
  Json parts = Json::array();
  for (const Polyhedron& p : ObjectParts_B(s.block)) {
    Json v = Json::array(), f = Json::array();
    for (const Eigen::Vector3d& q : p.vertices) v.push_back(Vec(q));
    for (const Eigen::Vector3i& t : p.triangles) f.push_back({t[0], t[1], t[2]});
    parts.push_back({{"vertices_m", v}, {"triangles", f}});
  }
  j["block"]["parts"] = parts;
  const RobotModel& m = s.robot;
  j["robot"] = {{"chassis_size_m", Vec(m.chassis_size_m)},
                {"chassis_z_m", m.wheel_radius_m},
                {"wheel_radius_m", m.wheel_radius_m},
                {"wheel_width_m", m.wheel_width_m},
                {"wheelbase_m", m.wheelbase_m},
                {"track_m", m.track_m},
                {"hitch_m", Vec(m.hitch_m)}};
  Json robots = Json::array();
  for (const RobotSpec& r : s.robots) robots.push_back({{"name", r.name}});
  j["robots"] = robots;
  Json tethers = Json::array();
  for (const TetherSpec& t : s.tethers) {
    Json end = {{"type", EndType(t.end.type)}};
    if (t.end.type == TetherEndType::kRobot) {
      end["robot"] = t.end.robot;
      end["robot_index"] = t.end.robot_index;
    } else if (t.end.type == TetherEndType::kFixed) {
      end["point_m"] = Vec(t.end.point_m);
    } else if (t.end.type == TetherEndType::kWinch) {
      // A drum on a robot: its centre at the start (it rides at the hitch).
      end["point_m"] = Vec(InitialFarAttachment(s, static_cast<int>(&t - s.tethers.data())));
      end["drum_radius_m"] = t.end.winch.drum_radius_m;
      if (t.end.robot_index >= 0) {
        end["robot"] = t.end.robot;
        end["robot_index"] = t.end.robot_index;
      }
    } else if (t.end.type == TetherEndType::kPath) {
      Json path = Json::array();
      for (const Waypoint& w : t.end.path) path.push_back({w.t_s, w.p_m.x(), w.p_m.y(), w.p_m.z()});
      end["path_t_s_xyz_m"] = path;
    }
    tethers.push_back({{"name", t.name},
                       {"length_m", t.length_m},
                       {"links", s.tether.links},
                       {"radius_m", s.tether.radius_m},
                       {"block_point_m", Vec(t.block_point_m)},
                       {"end", end}});
  }
  j["tethers"] = tethers;
  j["output"] = {{"rate_hz", s.output.rate_hz}, {"tether_links", s.output.tether_links}};
  if (s.control.enabled) {
    const ControlConfig& c = s.control;
    j["control"] = {{"target", Pose(TargetBlockPose(s))},
                    {"target_angle_rad", c.target_angle_rad},
                    {"target_dx_m", c.target_dx_m},
                    {"x_reference", c.x_reference == XReference::kCentre ? "centre" : "pivot"},
                    {"angle_tolerance_rad", c.angle_tolerance_rad},
                    {"x_tolerance_m", c.x_tolerance_m},
                    {"max_tension_N", c.max_tension_N}};
  } else {
    j["control"] = nullptr;
  }
  return j.dump(2) + "\n";
}

}  // namespace tethersim
