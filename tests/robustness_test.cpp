// Issue 9, item 8: the report's headline task (-0.5 rad, 0.3 m) under
// perturbed parameters, with both trackers. A task the robots cannot do is
// refused up front (AnalyzeTask says why); none of these is, so each must be
// accepted and converge at the thesis's tolerances: enter them and stay
// inside to the end of the run, which ends 60 s after that (kHold,
// control.stop_after_settled_s) or at the paper scene's 200 s, whichever is
// first (the heavy block with the torque tracker settles at 161 s); the paper
// tests hold the unperturbed task for the whole 200 s. Label `robustness`;
// the measured table is in docs/control.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "sim_fixture.h"
#include "tethersim/control/task_feasibility.h"

namespace tethersim {
namespace {

using testing::RunAndRecord;

struct Perturbation {
  std::string name;
  std::vector<std::string> sets;   // scenario keys applied to the paper scenario
};

// Each perturbs one thing a user would. Without its integral the torque
// tracker stalled on two of them in the slide while the pins were iterated
// row by row (one is the 30 links with a 0.4 m target; a third, the
// grippy ground, stalled too while the block's ground friction was Bullet's
// rigid-body box), the robot standing 0.07-0.1 N short of its tether's
// desired tension; the integral, growing while the robot stands, made them
// converge (docs/control.md, "Robustness"). With the pins solved directly
// the PD tracker converges on all three.
const std::vector<Perturbation> kPerturbations = {
    {"heavy_block", {"block.mass_kg=0.13"}},
    {"light_block", {"block.mass_kg=0.07"}},
    {"slippery_ground", {"block.ground_mu=0.35"}},
    {"grippy_ground", {"block.ground_mu=0.65"}},
    {"low_wheel_grip", {"robot.wheel_ground_mu=0.7"}},
    {"long_links_far_target", {"tether.links=30", "control.target_dx_m=0.4"}},
    {"noisy_sensors", {"sensor.noise_std_N=0.02", "seed=7"}},
    {"other_target", {"control.target_angle_rad=-0.45", "control.target_dx_m=0.2"}},
    {"slack_start", {"tethers.0.length_m=0.80", "tethers.1.length_m=0.60"}},
};
// The PD tracker converges on the grippy ground since the block's friction is
// isotropic, and on the long links and the slack start since the pins are
// solved directly (before, it stalled there: docs/control.md, "Robustness").
const std::vector<std::string> kPdConverges = {"grippy_ground", "long_links_far_target", "slack_start"};

// Each run ends this long after the block settles (or at the scene's 200 s).
const std::string kHold = "control.stop_after_settled_s=60";

struct Case {
  Perturbation p;
  std::string tracker;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.p.name << " (" << c.tracker << ")"; }

class Robustness : public ::testing::TestWithParam<Case> {};

TEST_P(Robustness, IsAcceptedAndConvergesAndStays) {
  const Case& c = GetParam();
  const std::string file = "scenarios/paper/rotate_translate_05_" + c.tracker + ".yaml";
  const TaskFeasibility f = AnalyzeTask(LoadScenario(testing::SourcePath(file), c.p.sets));
  // None of these perturbations makes the task infeasible (docs/control.md): a
  // refusal here would be a wrong refusal, not a pass.
  ASSERT_TRUE(f.feasible) << "refused: " << f.reason;
  std::vector<std::string> sets = c.p.sets;
  sets.push_back(kHold);
  const auto r = RunAndRecord(file, sets);
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const ControlMetrics& m = r.result.metrics.control;
  EXPECT_TRUE(m.converged) << c.p.name << " (" << c.tracker << "): final angle error " << m.final_angle_error_rad
                           << " rad, x error " << m.final_x_error_m << " m; stall: " << m.stall_reason;
  EXPECT_LE(std::abs(m.final_angle_error_rad), r.scenario.control.angle_tolerance_rad);
  EXPECT_LE(std::abs(m.final_x_error_m), r.scenario.control.x_tolerance_m);
}

// Every perturbation with both trackers at their defaults, and the torque
// tracker without its integral (the PD tracker of control.tracker.ki_N_m_N_s:
// 0) where it converges.
std::vector<Case> Cases() {
  std::vector<Case> out;
  auto pd = [](Perturbation p) {
    p.name += "_pd_tracker";
    p.sets.push_back("control.tracker.ki_N_m_N_s=0");
    return p;
  };
  auto in = [&](const std::vector<std::string>& names, const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  for (const Perturbation& p : kPerturbations) {
    for (const char* t : {"velocity", "torque"}) out.push_back({p, t});
    if (in(kPdConverges, p.name)) out.push_back({pd(p), "torque"});
  }
  return out;
}
std::string Name(const ::testing::TestParamInfo<Case>& i) { return i.param.p.name + "_" + i.param.tracker; }
INSTANTIATE_TEST_SUITE_P(Perturbed, Robustness, ::testing::ValuesIn(Cases()), Name);

}  // namespace
}  // namespace tethersim
