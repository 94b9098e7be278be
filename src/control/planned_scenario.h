// The scenario a set of attachment choices gives (internal to the attachment
// planner; WithAttachments, control/attachment_planner.h): its robot-end
// tethers and their robots replaced by one per choice. World frame W at the
// start; metres, radians.
#pragma once

#include <vector>

#include "control/planner_geometry.h"
#include "tethersim/control/attachment_planner.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim::planning {

// WithAttachments with the start's geometry computed once.
Scenario WithAttachmentsIn(const Scenario& s, const Geometry& g, const std::vector<AttachmentChoice>& choices);

}  // namespace tethersim::planning
