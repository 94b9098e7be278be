// Which motions a scenario's tethers can produce from its starting pose,
// within their tension bounds (control.min_tension_N up to each robot's
// traction-limited pull): sliding along +-x and +-y, turning about +-z, and
// tipping over each bottom edge on the ground, each as the largest wrench
// beyond what holds the block (friction and gravity), as cable-robot tools
// report a wrench-feasible set; and whether the block can be held still at
// the target pose. The motions the control target needs are marked, so that
// an impossible task is refused before it runs. World frame W (+z up) at the
// start; newtons, newton metres (N m), radians. Pure computation.
#pragma once

#include <string>
#include <vector>

#include "tethersim/control/motion.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim {

struct MotionMargin {
  Motion kind = Motion::kSlidePlusX;   // what every comparison uses
  std::string motion;      // displayed: "slide +x", "turn -z", "tip over -x edge", "hold at target" (the planner prefixes a waystation's label)
  bool needed = false;     // the control target asks for it
  bool feasible = false;   // margin > 0 (hold: a solution exists)
  double margin = 0.0;     // the largest force [N] or moment [N m] beyond breakaway (-inf: none balances the rest)
  std::string unit;        // "N" or "N m"
  std::string limit;       // what binds at the optimum ("tether2 at its upper bound", ...)
};

struct TaskFeasibility {
  std::vector<MotionMargin> motions;
  bool feasible = true;    // every needed motion is feasible
  std::string reason;      // the first needed motion that is not, in one line
};

// needed_only: only the motions the target needs are computed and listed (a
// planner scoring many candidates).
TaskFeasibility AnalyzeTask(const Scenario& s, bool needed_only = false);

}  // namespace tethersim
