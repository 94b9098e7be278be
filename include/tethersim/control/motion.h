// The motions tethersim analyze checks a scenario's tethers can produce
// (control/task_feasibility.h): sliding, turning about the vertical, tipping
// over an edge and back, holding still at the target and bringing a block
// back from past its balance angle, at the target or at the far edge of
// its angle tolerance. Directions are in the world frame W (+z
// up) at the start. Compare motions by their kind; their display names are
// the text of tethersim analyze's table, analysis.json and the planner's
// reports.
#pragma once

namespace tethersim {

enum class Motion {
  kSlidePlusX,            // "slide +x"
  kSlideMinusX,           // "slide -x"
  kSlidePlusY,            // "slide +y"
  kSlideMinusY,           // "slide -y"
  kSlideTowardWaypoint,   // "slide toward waypoint 1 (+0.71, -0.71)": a waypoint's own direction
  kTurnPlusZ,             // "turn +z"
  kTurnMinusZ,            // "turn -z"
  kTipOver,               // "tip over -x edge"
  kTipBack,               // "tip back from -x edge"
  kHoldAtTarget,          // "hold at target"
  kBringBack,             // "bring back at target (past the balance angle)"
  kBringBackFromBand,     // "bring back from the tolerance's far edge (past the balance angle)"
};

// The display name: the whole text for a motion with no parameters; for a
// slide toward a waypoint and for tipping over or back, the stem the waypoint
// or the edge follows ("slide toward waypoint", "tip over", "tip back from").
const char* MotionName(Motion m);

}  // namespace tethersim
