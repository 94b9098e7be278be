// The motions' display names (control/motion.h): the exact text tethersim
// analyze, analysis.json, the Python module and the planner show.
#include "tethersim/control/motion.h"

namespace tethersim {

const char* MotionName(Motion m) {
  switch (m) {
    case Motion::kSlidePlusX: return "slide +x";
    case Motion::kSlideMinusX: return "slide -x";
    case Motion::kSlidePlusY: return "slide +y";
    case Motion::kSlideMinusY: return "slide -y";
    case Motion::kSlideTowardWaypoint: return "slide toward waypoint";
    case Motion::kTurnPlusZ: return "turn +z";
    case Motion::kTurnMinusZ: return "turn -z";
    case Motion::kTipOver: return "tip over";
    case Motion::kTipBack: return "tip back from";
    case Motion::kHoldAtTarget: return "hold at target";
    case Motion::kBringBack: return "bring back at target (past the balance angle)";
    case Motion::kBringBackFromBand: return "bring back from the tolerance's far edge (past the balance angle)";
  }
  return "";
}

}  // namespace tethersim
