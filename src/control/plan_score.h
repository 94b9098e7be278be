// Scoring a set of attachment choices (internal to the attachment planner;
// PlanScore, Better and ScoreOf are control/attachment_planner.h's): the
// needed motions' margins at the start and at each waystation along the task,
// in newtons (a moment's divided by the moment arm, metres). Pure computation.
#pragma once

#include <vector>

#include "control/planner_geometry.h"
#include "control/waystations.h"
#include "tethersim/control/attachment_planner.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim::planning {

// The needed motions' margins of base with the choices' tethers at the start,
// then (unless the start alone already scores below bar) at each of the
// stations: there a tether whose line would pass through the object counts as
// a motion no tension balances. s and g: the input scenario and its start's
// geometry, for the clearance of the tethers' lines; base: the scenario whose
// simplex code scores (the search's or the input's).
PlanScore ScoreOfSet(const Scenario& s, const Geometry& g, const std::vector<Waystation>& stations, double moment_arm_m,
                     const Scenario& base, const std::vector<AttachmentChoice>& choices, const PlanScore* bar = nullptr);

}  // namespace tethersim::planning
