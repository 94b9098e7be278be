// Scoring a set of attachment choices (plan_score.h, and PlanScore, Better
// and ScoreOf in control/attachment_planner.h): the needed motions' margins in
// a max-min order, in newtons (moments over the moment arm, metres).
#include "control/plan_score.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/planned_scenario.h"
#include "tethersim/control/task_feasibility.h"
#include "tethersim/scenario/initial_pose.h"

namespace tethersim {
namespace planning {

PlanScore ScoreOfSet(const Scenario& s, const Geometry& g, const std::vector<Waystation>& stations, double moment_arm_m,
                     const Scenario& base, const std::vector<AttachmentChoice>& choices, const PlanScore* bar) {
  const Scenario w = WithAttachmentsIn(base, g, choices);
  TaskFeasibility f = AnalyzeTask(w, true);
  const PlanScore start = ScoreOf(f, moment_arm_m);
  if (bar && (start.unbalanced > bar->unbalanced ||
              (start.unbalanced == bar->unbalanced && start.margin_N < bar->margin_N - 1e-9)))
    return start;   // the waystations can only lower it
  int wrapped = 0;
  for (const Waystation& st : stations) {
    Scenario v = w;
    Apply(st, &v);
    const Eigen::Isometry3d X = InitialBlockPose(v);
    for (std::size_t i = 0; i < v.tethers.size(); ++i)
      if (v.tethers[i].end.type == TetherEndType::kRobot &&
          !TetherClear(s, g, X, v.tethers[i].block_point_m, InitialFarAttachment(v, static_cast<int>(i))))
        ++wrapped;
    for (MotionMargin m : AnalyzeTask(v, true).motions) {
      // Holding is scored once, with the robots at their starts (as
      // tethersim analyze does), not again from each pose.
      if (m.kind == Motion::kHoldAtTarget) continue;
      m.motion = st.label + ": " + m.motion;
      f.motions.push_back(m);
    }
  }
  PlanScore sc = ScoreOf(f, moment_arm_m);
  sc.unbalanced += wrapped;
  sc.infeasible += wrapped;
  return sc;
}

}  // namespace planning

bool Better(const PlanScore& a, const PlanScore& b) {
  if (a.unbalanced != b.unbalanced) return a.unbalanced < b.unbalanced;
  for (std::size_t i = 0; i < std::min(a.margins_N.size(), b.margins_N.size()); ++i) {
    if (a.margins_N[i] > b.margins_N[i] + 1e-9) return true;
    if (a.margins_N[i] < b.margins_N[i] - 1e-9) return false;
  }
  return false;
}

PlanScore ScoreOf(const TaskFeasibility& f, double moment_arm_m) {
  PlanScore sc;
  sc.margin_N = std::numeric_limits<double>::infinity();
  for (const MotionMargin& m : f.motions) {
    if (!m.needed) continue;
    if (!m.feasible) ++sc.infeasible;
    // Unbalanced: a motion no tensions balance, or a hold that none can do
    // (its margin is an unmet force, blind to an unmet moment).
    if ((!std::isfinite(m.margin) && m.margin < 0) || (m.kind == Motion::kHoldAtTarget && !m.feasible)) {
      ++sc.unbalanced;
      continue;
    }
    const double as_force = m.unit == "N m" ? m.margin / moment_arm_m : m.margin;
    sc.margins_N.push_back(as_force);
    if (as_force < sc.margin_N) {
      sc.margin_N = as_force;
      sc.weakest = m.motion;
    }
  }
  if (sc.unbalanced > 0 && !std::isfinite(sc.margin_N)) sc.margin_N = -std::numeric_limits<double>::infinity();
  std::sort(sc.margins_N.begin(), sc.margins_N.end());
  return sc;
}

}  // namespace tethersim
