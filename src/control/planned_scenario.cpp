// The scenario with a set of attachment choices' tethers and robots
// (planned_scenario.h, WithAttachments in control/attachment_planner.h):
// names, places, headings and tether lengths. World frame W; metres, radians.
#include "control/planned_scenario.h"

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace tethersim {
namespace planning {

Scenario WithAttachmentsIn(const Scenario& s, const Geometry& g, const std::vector<AttachmentChoice>& choices) {
  Scenario out = s;
  std::vector<int> ends;   // the robot-end tethers, in order
  for (std::size_t i = 0; i < s.tethers.size(); ++i)
    if (s.tethers[i].end.type == TetherEndType::kRobot) ends.push_back(static_cast<int>(i));
  if (ends.empty()) throw std::invalid_argument("tethers: no tether has a robot end to take the robots' model from");
  std::set<int> replaced;
  for (int i : ends) replaced.insert(s.tethers[static_cast<std::size_t>(i)].end.robot_index);
  out.robots.clear();
  std::set<std::string> names;
  for (std::size_t r = 0; r < s.robots.size(); ++r)
    if (!replaced.count(static_cast<int>(r))) {
      out.robots.push_back(s.robots[r]);
      names.insert(s.robots[r].name);
    }
  std::vector<TetherSpec> kept;
  for (const TetherSpec& t : s.tethers)
    if (t.end.type != TetherEndType::kRobot) kept.push_back(t);
  // A kept tether on a robot (a winch's drum) follows its robot to its new index.
  for (TetherSpec& t : kept) {
    if (t.end.robot_index < 0) continue;
    for (std::size_t r = 0; r < out.robots.size(); ++r)
      if (out.robots[r].name == t.end.robot) t.end.robot_index = static_cast<int>(r);
  }
  std::set<std::string> tether_names;
  for (const TetherSpec& t : kept) tether_names.insert(t.name);
  auto unique = [](std::set<std::string>& taken, std::string name, const std::string& stem, std::size_t k) {
    if (name.empty() || taken.count(name)) {
      int n = static_cast<int>(k) + 1;
      do name = stem + std::to_string(n++);
      while (taken.count(name));
    }
    taken.insert(name);
    return name;
  };
  out.tethers = kept;
  for (std::size_t k = 0; k < choices.size(); ++k) {
    const bool has = k < ends.size();
    const TetherSpec& t0 = s.tethers[static_cast<std::size_t>(has ? ends[k] : ends.back())];
    const RobotSpec& r0 = s.robots[static_cast<std::size_t>(t0.end.robot_index)];
    const Placed p = Place(s, g, choices[k]);
    RobotSpec r = r0;
    r.name = unique(names, has ? r0.name : "", "robot", k);
    r.x_m = p.robot_xy.x();
    r.y_m = p.robot_xy.y();
    r.heading_rad = std::remainder(choices[k].azimuth_rad, kTwoPi);
    TetherSpec t = t0;
    t.name = unique(tether_names, has ? t0.name : "", "tether", k);
    t.block_point_m = choices[k].p_B;
    // The chain spans the straight distance (with the slack); a spring at the
    // block end adds its rest length.
    t.length_m = (p.hitch_W - p.attach_W).norm() * (1.0 + s.plan.slack) +
                 (s.tether.spring.enabled ? s.tether.spring.rest_length_m : 0.0);
    t.end.robot = r.name;
    t.end.robot_index = static_cast<int>(out.robots.size());
    out.robots.push_back(r);
    out.tethers.push_back(t);
  }
  return out;
}

}  // namespace planning

Scenario WithAttachments(const Scenario& s, const std::vector<AttachmentChoice>& choices) {
  return planning::WithAttachmentsIn(s, planning::GeometryOf(s), choices);
}

}  // namespace tethersim
