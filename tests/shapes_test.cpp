// Objects of other shapes (issue 14) through the code path of `tethersim run`:
// a standing cylinder, a lying one and an L-shaped mesh at rest carry their
// weight with the centre of pressure under the centre of mass and keep their
// pose; a lying cylinder pulled at its top rolls without slipping (x = r
// theta); and the shapes' scenes of scenarios/shapes/ converge (enter their
// tolerances and stay). Label `shapes`.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "converge_check.h"
#include "sim_fixture.h"
#include "tethersim/app/simulation.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/scenario_loader.h"
#include "validation_record.h"

namespace tethersim {
namespace {

using testing::RunAndRecord;
using testing::Sample;
using testing::SourcePath;

struct AtRest {
  double weight_error = 0;          // |sum of normal forces - m g| / m g, worst sample after settling
  double cop_error_m = 0;           // worst horizontal distance of the centre of pressure from the centre of mass
  double drift_m = 0, turn_rad = 0;  // the pose's largest change from its start
  double mean_weight_error = 0;     // |mean of the sums - m g| / m g after settling
  double mean_cop_error_m = 0;      // the force-weighted mean centre of pressure's distance from the mean centre of mass
};

// A body alone on the ground (no robots, no tethers) for `seconds`, its
// contacts iterated to convergence (testing::kConvergedRows) unless `solver` says otherwise.
AtRest RestOf(const std::string& block_yaml, double seconds,
              const std::vector<std::string>& solver = {testing::kConvergedRows}) {
  const std::string text = "name: rest\nduration_s: " + std::to_string(seconds) + "\n" + block_yaml +
                           "robots: []\ntethers: []\ncontrol: {enabled: false}\n";
  const Scenario s = LoadScenarioText(text, SourcePath("scenarios/shapes/rest.yaml"), solver);
  Simulation sim(s);
  World& w = sim.world();
  const BlockState b0 = w.Block();
  // The world reports the body frame's pose (not Bullet's principal frame).
  const Eigen::Isometry3d X0 = InitialBlockPose(s);
  EXPECT_LT((b0.p_WB_m - X0.translation()).norm(), 1e-12);
  EXPECT_LT(b0.R_WB.angularDistance(Eigen::Quaterniond(X0.linear())), 1e-9);
  const double mg = s.block.mass_kg * s.gravity_m_s2;
  AtRest out;
  double total_N = 0;
  Eigen::Vector3d total_moment = Eigen::Vector3d::Zero(), com_sum = Eigen::Vector3d::Zero();
  int samples = 0;
  sim.Run(
      [&](const std::vector<double>&) {
        const BlockState b = w.Block();
        out.drift_m = std::max(out.drift_m, (b.p_WB_m - b0.p_WB_m).norm());
        out.turn_rad = std::max(out.turn_rad, b.R_WB.angularDistance(b0.R_WB));
        if (w.time_s() < 0.2) return;
        double sum = 0;
        Eigen::Vector3d moment = Eigen::Vector3d::Zero();
        for (const GroundContact& c : w.BlockGroundContacts()) {
          sum += c.normal_force_N;
          moment += c.normal_force_N * c.p_W_m;
        }
        out.weight_error = std::max(out.weight_error, std::abs(sum - mg) / mg);
        total_N += sum;
        total_moment += moment;
        com_sum += b.p_WB_m;
        ++samples;
        if (sum > 0) out.cop_error_m = std::max(out.cop_error_m, (moment / sum - b.p_WB_m).head<2>().norm());
      },
      {}, {});
  if (samples > 0 && total_N > 0) {
    out.mean_weight_error = std::abs(total_N / samples - mg) / mg;
    out.mean_cop_error_m = (total_moment / total_N - com_sum / samples).head<2>().norm();
  }
  return out;
}

// Measured (2 s at rest, at the origin / off it / thinner and turned, 50
// iterations): the mean support force off the weight by 1.5e-6 / 1.9e-4 /
// 7.4e-5, the mean centre of pressure 2.1e-5 / 2.4e-4 / 1.7e-4 m from the
// axis; pose drift below 1e-6 m, turn below 4e-6 rad. Step by step the forces
// are noisy (see ShapesKnownFailing). At the default 10 iterations the
// thinner, turned one turns 1.6e-5 rad in the 2 s; at 20 the mean centre of
// pressure is 1.2 mm off the axis.
TEST(ShapesAtRest, StandingCylinderCarriesItsWeightUnderItsAxis) {
  for (const char* block : {"block: {shape: cylinder, size_m: [0.3, 0.3, 0.5]}\n",
                            "block: {shape: cylinder, size_m: [0.3, 0.3, 0.5], x_m: 0.2, y_m: -0.1}\n",
                            "block: {shape: cylinder, size_m: [0.2, 0.2, 0.6], yaw_rad: 1.0}\n"}) {
    const AtRest r = RestOf(block, 2.0);
    EXPECT_LT(r.mean_weight_error, 5e-4) << block;
    EXPECT_LT(r.mean_cop_error_m, 5e-4) << block;
    const std::string which = std::strstr(block, "x_m")   ? " (off the origin)"
                              : std::strstr(block, "yaw") ? " (0.2 x 0.6 m, turned)"
                                                          : "";
    testing::RecordBound("standing cylinder" + which + ": mean support force off m g", "m g", r.mean_weight_error, 5e-4,
                         "relative");
    testing::RecordBound("standing cylinder" + which + ": mean centre of pressure off the axis",
                         "under the centre of mass", r.mean_cop_error_m, 5e-4, "m");
    testing::RecordBound("standing cylinder" + which + ": largest drift", "at rest", r.drift_m, 1e-5, "m");
    testing::RecordBound("standing cylinder" + which + ": largest turn", "at rest", r.turn_rad, 1e-5, "rad");
    EXPECT_LT(r.drift_m, 1e-5) << block;
    EXPECT_LT(r.turn_rad, 1e-5) << block;
  }
}

// The L's inertia has a product of inertia, so Bullet holds it in its
// principal frame, 45 degrees from the body frame; the pose read back must be
// the body frame's, and the centre of pressure the L's centroid (not the
// middle of its bounding box, 0.048 m away). Measured (50 iterations): weight
// 4.5e-12, centre of pressure 3.5e-12 m, drift 5.5e-7 m, turn 2.8e-6 rad; the
// same at the default 10 iterations is known_failing below.
TEST(ShapesAtRest, LShapedMeshKeepsItsPoseAndCentroid) {
  const AtRest r = RestOf("block: {shape: mesh, mesh_file: ../meshes/l_block.obj, yaw_rad: 0.3}\n", 2.0);
  EXPECT_LT(r.weight_error, 1e-9);
  EXPECT_LT(r.cop_error_m, 1e-9);
  EXPECT_LT(r.drift_m, 1e-5);
  EXPECT_LT(r.turn_rad, 1e-5);
  testing::RecordBound("L mesh: support force off m g, worst step", "m g", r.weight_error, 1e-9, "relative");
  testing::RecordBound("L mesh: centre of pressure off the centroid, worst step", "under the centroid", r.cop_error_m,
                       1e-9, "m");
  testing::RecordBound("L mesh: largest drift", "at rest", r.drift_m, 1e-5, "m");
  testing::RecordBound("L mesh: largest turn", "at rest", r.turn_rad, 1e-5, "rad");
}

// Known failing (label known_failing): Bullet's cylinder-box contact.
// - A standing cylinder keeps its pose, but the contact forces it reports sum
//   to its weight only within 1.2-1.7 % and put the centre of pressure up to
//   0.04 m from its axis (the manifold's points come from successive GJK
//   queries, and their impulses do not balance the weight at each step).
// - A lying cylinder starts to roll by itself: 5.2 mrad and 0.77 mm in 2 s,
//   growing with t^2 (a constant torque, as if the contact normal were off
//   the vertical by 6e-5 rad).
TEST(ShapesKnownFailing, StandingCylinderReportsItsWeightUnderItsAxisAtEachStep) {
  for (const char* block : {"block: {shape: cylinder, size_m: [0.3, 0.3, 0.5]}\n",
                            "block: {shape: cylinder, size_m: [0.3, 0.3, 0.5], x_m: 0.2, y_m: -0.1}\n",
                            "block: {shape: cylinder, size_m: [0.2, 0.2, 0.6], yaw_rad: 1.0}\n"}) {
    const AtRest r = RestOf(block, 2.0);
    EXPECT_LT(r.weight_error, 1e-3) << block;
    EXPECT_LT(r.cop_error_m, 1e-3) << block;
    const std::string which = std::strstr(block, "x_m")   ? " (off the origin)"
                              : std::strstr(block, "yaw") ? " (0.2 x 0.6 m, turned)"
                                                          : "";
    testing::RecordBound("standing cylinder" + which + ": support force off m g, worst step", "m g", r.weight_error,
                         1e-3, "relative");
    testing::RecordBound("standing cylinder" + which + ": centre of pressure off the axis, worst step",
                         "under the centre of mass", r.cop_error_m, 1e-3, "m");
  }
}

// At the default 10 iterations the L's redundant contacts are not solved out:
// measured, the support force 2.2e-4 off its weight and the centre of
// pressure 0.75 mm off the centroid at the worst step.
TEST(ShapesKnownFailing, LShapedMeshKeepsItsCentroidAtTheDefaultIterations) {
  const AtRest r = RestOf("block: {shape: mesh, mesh_file: ../meshes/l_block.obj, yaw_rad: 0.3}\n", 2.0, {});
  EXPECT_LT(r.weight_error, 1e-9);
  EXPECT_LT(r.cop_error_m, 1e-9);
  testing::RecordBound("L mesh, 10 iterations: support force off m g, worst step", "m g", r.weight_error, 1e-9,
                       "relative");
  testing::RecordBound("L mesh, 10 iterations: centre of pressure off the centroid, worst step", "under the centroid",
                       r.cop_error_m, 1e-9, "m");
}

TEST(ShapesKnownFailing, LyingCylinderStaysPut) {
  const AtRest r = RestOf("block: {shape: cylinder, cylinder_axis: y, size_m: [0.3, 0.4, 0.3]}\n", 2.0);
  EXPECT_LT(r.weight_error, 1e-3);
  EXPECT_LT(r.cop_error_m, 1e-3);
  EXPECT_LT(r.drift_m, 1e-5);
  EXPECT_LT(r.turn_rad, 1e-5);
  testing::RecordBound("lying cylinder: support force off m g, worst step", "m g", r.weight_error, 1e-3, "relative");
  testing::RecordBound("lying cylinder: centre of pressure off the centre of mass, worst step",
                       "under the centre of mass", r.cop_error_m, 1e-3, "m");
  testing::RecordBound("lying cylinder: largest drift", "at rest", r.drift_m, 1e-5, "m");
  testing::RecordBound("lying cylinder: largest turn", "at rest", r.turn_rad, 1e-5, "rad");
}

// A lying cylinder towed by its top: its axis advances r theta.
TEST(ShapesRoll, LyingCylinderRollsWithoutSlipping) {
  const auto r = RunAndRecord("scenarios/shapes/cylinder_roll_velocity.yaml",
                              {"control.enabled=false", "robots[1].drive.wheel_speed_rad_s=1.0", "duration_s=10"});
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const double radius = 0.5 * r.scenario.block.size_m.x();
  const Sample& end = r.samples.back();
  const Eigen::AngleAxisd turned(end.block.R_WB);
  const double theta = turned.angle() * turned.axis().y();
  const double x = end.block.p_WB_m.x() - r.samples.front().block.p_WB_m.x();
  ASSERT_GT(theta, 0.3);   // it rolled forward, a good part of a turn
  EXPECT_NEAR(x / (radius * theta), 1.0, 2e-3) << "x " << x << " m, theta " << theta << " rad";
  testing::RecordRelativeError("axis's advance", "r theta (rolling without slip)", x, radius * theta, 2e-3, "m");
  EXPECT_NEAR(end.block.p_WB_m.z(), radius, 1e-4);   // the axis stays at its height
}

class ShapesConverge : public ::testing::TestWithParam<std::string> {};

TEST_P(ShapesConverge, AndStaysWithinItsTolerances) {
  const std::string file = "scenarios/shapes/" + GetParam() + ".yaml";
  testing::ExpectConvergesAndStays(RunAndRecord(file), file);
}

const std::vector<std::string> kScenes = {"cylinder_tip_velocity", "cylinder_roll_velocity"};
std::string Name(const ::testing::TestParamInfo<std::string>& i) { return i.param; }
INSTANTIATE_TEST_SUITE_P(Shapes, ShapesConverge, ::testing::ValuesIn(kScenes), Name);

// The L turned +45 degrees by torque trackers, at the defaults: at 4.9 s,
// with the tensions about 0.1 N, the block breaks away and spins up to 2
// rad/s in 0.15 s, past the target, and never comes back (final yaw error
// 0.49 rad). Seen since commit 4dffcdf (every multibody row warm-started
// from its whole last impulse); it converged with warmstarting_factor 0.85, 100
// iterations, pin_erp 0.2, Bullet's friction rows, a rigid block or no
// articulated warm starting, and with one build of the direct pins whose
// sums differed from this one's only in rounding: it is on an edge, not
// cured (docs/shapes.md).
TEST(ShapesKnownFailing, LTurnTorqueConvergesAndStays) {
  const std::string file = "scenarios/shapes/l_turn_torque.yaml";
  testing::ExpectConvergesAndStays(RunAndRecord(file), file);
}

}  // namespace
}  // namespace tethersim
