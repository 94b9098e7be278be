// The attachment planner's candidates (internal; control/attachment_planner.h):
// the robots' distances from their attachments on the plan.* grid, and which
// candidates are neighbours for the search's moves of a pair. Body frame B,
// world frame W at the start; metres, radians.
#pragma once

#include <vector>

#include "tethersim/control/attachment_planner.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim::planning {

// plan.robot_distance_steps distances [m] from plan.robot_distance_min_m to
// plan.robot_distance_max_m, evenly spaced.
std::vector<double> Distances(const PlanConfig& p);

// Candidates close to each other: attachments within plan.neighbour_spacings
// grid spacings, the direction within one step and the distance within one step.
std::vector<std::vector<int>> Neighbours(const Scenario& s, const std::vector<AttachmentChoice>& cands);

}  // namespace tethersim::planning
