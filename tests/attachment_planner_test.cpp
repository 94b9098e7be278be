// The pieces of `tethersim plan-attachments` (control/attachment_planner.h)
// without a run: the surface grid, the naive evenly spaced set, what makes a
// choice admissible, the scenario a set of choices builds, the score, and a
// small search. The whole search and the runs of what it plans are in
// plan_test.cpp (label `plan`).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "tethersim/control/attachment_planner.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/object_geometry.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim {
namespace {

std::string Src(const std::string& rel) { return std::string(TETHERSIM_SOURCE_DIR) + "/" + rel; }

// The naive scene: two robots at the middle of the -x and +x faces.
Scenario TurnTwo(const std::vector<std::string>& sets = {}) {
  return LoadScenario(Src("scenarios/plan/turn_two_velocity.yaml"), sets);
}

// On a box's surface: |p| reaches the half extent on one axis and no further.
double OffSurface(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
  return std::abs((p.cwiseAbs() - half).maxCoeff());
}

TEST(SurfacePoints, BoxGridCoversEveryFaceAtItsSpacing) {
  const Scenario s = TurnTwo();
  const Eigen::Vector3d half = 0.5 * s.block.size_m;   // 0.15, 0.15, 0.25
  const std::vector<Eigen::Vector3d> pts = SurfacePoints_B(s.block, 0.1);
  // A 0.3 x 0.3 x 0.5 box at 0.1 m: the grid has 4 x 4 x 6 points per axis
  // (the ends included), 4*4*6 - 2*2*4 = 80 on the surface.
  EXPECT_EQ(pts.size(), 80u);
  for (const Eigen::Vector3d& p : pts) {
    EXPECT_LT(OffSurface(p, half), 1e-12) << p.transpose();
    EXPECT_TRUE(ObjectContains_B(s.block, p, 1e-9));
  }
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) EXPECT_GE((pts[i] - pts[j]).norm(), 0.05 - 1e-12);
}

// The L is two boxes; the face where they meet is inside the solid.
TEST(SurfacePoints, LMeshLeavesOutTheFaceBetweenItsParts) {
  const Scenario s = LoadScenario(Src("scenarios/shapes/l_turn_torque.yaml"));
  const std::vector<Eigen::Vector3d> pts = SurfacePoints_B(s.block, 0.05);
  ASSERT_GT(pts.size(), 50u);
  for (const Eigen::Vector3d& p : pts) {
    EXPECT_TRUE(ObjectContains_B(s.block, p, 1e-9)) << p.transpose();
    // On the surface: some point 1 mm away is outside the solid.
    bool out = false;
    for (int a = 0; a < 3 && !out; ++a)
      for (double sgn : {-1.0, 1.0})
        if (!ObjectContains_B(s.block, p + sgn * 1e-3 * Eigen::Vector3d::Unit(a), 0.0)) out = true;
    EXPECT_TRUE(out) << "inside the solid: " << p.transpose();
  }
}

TEST(SurfacePoints, StandingCylinderPointsAreOnItsPrism) {
  const Scenario s = LoadScenario(Src("scenarios/shapes/cylinder_tip_velocity.yaml"));
  const double r = 0.5 * s.block.size_m.x(), h = 0.5 * s.block.size_m.z();
  const double apothem = r * std::cos(M_PI / s.block.cylinder_sides);
  const std::vector<Eigen::Vector3d> pts = SurfacePoints_B(s.block, 0.05);
  ASSERT_GT(pts.size(), 100u);   // 0.94 m of rim by 0.5 m, and two caps, at 0.05 m
  for (const Eigen::Vector3d& p : pts) {
    const double radial = p.head<2>().norm();
    const bool cap = std::abs(std::abs(p.z()) - h) < 1e-12 && radial <= r + 1e-12;
    const bool side = radial >= apothem - 1e-12 && radial <= r + 1e-12;
    EXPECT_TRUE(cap || side) << p.transpose();
  }
}

TEST(EvenlySpaced, TwoRobotsAtTheMiddlesOfOppositeFaces) {
  const Scenario s = TurnTwo();
  const std::vector<AttachmentChoice> even = EvenlySpaced(s, 2);
  ASSERT_EQ(even.size(), 2u);
  EXPECT_LT((even[0].p_B - Eigen::Vector3d(0.15, 0, 0)).norm(), 1e-12);
  EXPECT_LT((even[1].p_B - Eigen::Vector3d(-0.15, 0, 0)).norm(), 1e-12);
  EXPECT_NEAR(even[0].azimuth_rad, 0.0, 1e-15);
  EXPECT_NEAR(std::abs(even[1].azimuth_rad), M_PI, 1e-12);
  // Turned with the block's yaw, and three around it 120 degrees apart.
  const Scenario turned = TurnTwo({"block.yaw_rad=0.5", "tethers[0].length_m=0.7", "tethers[1].length_m=0.7"});
  const std::vector<AttachmentChoice> three = EvenlySpaced(turned, 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::remainder(three[k].azimuth_rad - 0.5 - 2 * M_PI * k / 3, 2 * M_PI), 0.0, 1e-12);
    EXPECT_TRUE(ObjectContains_B(turned.block, three[k].p_B, 1e-9));
    EXPECT_NEAR(three[k].p_B.z(), 0.0, 1e-12);   // at the height of the centre of mass
  }
}

TEST(Admissible, RefusesLowAttachmentsTethersThroughTheBodyAndRobotsOnIt) {
  const Scenario s = TurnTwo();
  std::string why;
  EXPECT_TRUE(Admissible(s, {Eigen::Vector3d(0.15, 0, 0), 0.0, 0.5}, &why)) << why;
  // On the bottom face: on the ground.
  EXPECT_FALSE(Admissible(s, {Eigen::Vector3d(0.15, 0, -0.25), 0.0, 0.5}, &why));
  EXPECT_NE(why.find("plan.min_height_m"), std::string::npos) << why;
  // From the +x face toward -x: through the block.
  EXPECT_FALSE(Admissible(s, {Eigen::Vector3d(0.15, 0, 0), M_PI, 0.5}, &why));
  EXPECT_NE(why.find("passes through the object"), std::string::npos) << why;
  // Along the face it is on, at a grazing angle: within the tether clearance.
  EXPECT_FALSE(Admissible(s, {Eigen::Vector3d(0.15, 0, 0), M_PI / 2, 0.5}, &why));
  EXPECT_NE(why.find("passes through the object"), std::string::npos) << why;
  // Low on the +x face, the robot's hitch 2 cm out: the tether leaves at 39
  // degrees from the face, but the robot's bounding circle (0.101 m, centred
  // 0.12 m out) is 0.02 m from the block, not 0.05.
  EXPECT_FALSE(Admissible(s, {Eigen::Vector3d(0.15, 0, -0.2), 0.0, 0.02}, &why));
  EXPECT_NE(why.find("plan.clearance_m"), std::string::npos) << why;
}

TEST(WithAttachments, BuildsTheTethersAndRobotsAndKeepsTheirNamesAndTrackers) {
  const Scenario s = TurnTwo({"robots[1].tracker.type=torque", "plan.slack=0.02"});
  const std::vector<AttachmentChoice> c = {{Eigen::Vector3d(0.15, -0.15, -0.15), M_PI / 4, 0.5},
                                           {Eigen::Vector3d(-0.15, 0.15, -0.15), -3 * M_PI / 4, 0.5},
                                           {Eigen::Vector3d(0.0, 0.15, 0.1), M_PI / 2, 0.6}};
  const Scenario w = WithAttachments(s, c);
  ASSERT_EQ(w.robots.size(), 3u);
  ASSERT_EQ(w.tethers.size(), 3u);
  EXPECT_EQ(w.robots[0].name, "robot1");
  EXPECT_EQ(w.robots[1].name, "robot2");
  EXPECT_EQ(w.robots[2].name, "robot3");
  EXPECT_EQ(w.tethers[2].name, "tether3");
  EXPECT_EQ(w.robots[1].tracker.type, TrackerType::kTorque);
  EXPECT_EQ(w.robots[2].tracker.type, TrackerType::kTorque);   // the last one's
  for (int k = 0; k < 3; ++k) {
    const TetherSpec& t = w.tethers[static_cast<std::size_t>(k)];
    EXPECT_EQ(t.end.robot_index, k);
    EXPECT_EQ(t.block_point_m, c[static_cast<std::size_t>(k)].p_B);
    const Eigen::Vector3d a = InitialBlockAttachment(w, k), h = InitialFarAttachment(w, k);
    EXPECT_NEAR(t.length_m, 1.02 * (h - a).norm(), 1e-12);
    // The hitch is the distance out along the azimuth, and the robot faces it.
    const Eigen::Vector2d out = h.head<2>() - a.head<2>();
    EXPECT_NEAR(out.norm(), c[static_cast<std::size_t>(k)].distance_m, 1e-12);
    EXPECT_NEAR(std::remainder(std::atan2(out.y(), out.x()) - c[static_cast<std::size_t>(k)].azimuth_rad, 2 * M_PI), 0.0, 1e-12);
    EXPECT_NEAR(std::remainder(w.robots[static_cast<std::size_t>(k)].heading_rad - c[static_cast<std::size_t>(k)].azimuth_rad, 2 * M_PI),
                0.0, 1e-12);
  }
}

TEST(PlanScore, CountsUnbalancedMotionsFirstThenTheWeakestMargin) {
  TaskFeasibility f;
  f.motions = {{Motion::kSlidePlusX, "slide +x", true, true, 0.8, "N", ""},
               {Motion::kTurnPlusZ, "turn +z", true, true, 0.1, "N m", ""},
               {Motion::kTipOver, "tip over -x edge", false, false, -5.0, "N m", ""}};
  const PlanScore a = ScoreOf(f, 0.5);
  EXPECT_EQ(a.unbalanced, 0);
  EXPECT_DOUBLE_EQ(a.margin_N, 0.2);   // 0.1 N m at 0.5 m; the unneeded motion does not count
  EXPECT_EQ(a.weakest, "turn +z");
  EXPECT_TRUE(a.feasible());
  f.motions[0].margin = -std::numeric_limits<double>::infinity();
  const PlanScore b = ScoreOf(f, 0.5);
  EXPECT_EQ(b.unbalanced, 1);
  EXPECT_FALSE(b.feasible());
  EXPECT_TRUE(Better(a, b));
  EXPECT_FALSE(Better(b, a));
  EXPECT_FALSE(Better(a, a));
  // The least margins equal: the next decides.
  f.motions[0].margin = 0.8;
  TaskFeasibility g = f;
  g.motions[0].margin = 0.9;
  EXPECT_TRUE(Better(ScoreOf(g, 0.5), ScoreOf(f, 0.5)));
  EXPECT_FALSE(Better(ScoreOf(f, 0.5), ScoreOf(g, 0.5)));
}

// A coarse search (0.1 m grid, 8 directions, one distance, no restarts) still
// finds a set that turns the block, where the evenly spaced one cannot, and
// gives the same set twice.
TEST(PlanAttachments, CoarseSearchTurnsTheBlockTheNaiveSetCannot) {
  const Scenario s = TurnTwo({"plan.surface_spacing_m=0.1", "plan.azimuths=8", "plan.robot_distance_steps=1",
                              "plan.restarts=0"});
  const PlanReport r = PlanAttachments(s);
  EXPECT_FALSE(r.evenly_spaced.feasibility.feasible);
  EXPECT_FALSE(r.evenly_spaced.score.feasible());
  EXPECT_TRUE(r.best.feasibility.feasible) << r.best.feasibility.reason;
  EXPECT_TRUE(r.best.score.feasible());
  EXPECT_TRUE(Better(r.best.score, r.evenly_spaced.score));
  EXPECT_FALSE(Better(r.evenly_spaced.score, r.best.score));
  EXPECT_EQ(r.surface_points, 80);
  const PlanReport again = PlanAttachments(s);
  ASSERT_EQ(again.best.choices.size(), r.best.choices.size());
  for (std::size_t k = 0; k < r.best.choices.size(); ++k) {
    EXPECT_EQ(again.best.choices[k].p_B, r.best.choices[k].p_B);
    EXPECT_EQ(again.best.choices[k].azimuth_rad, r.best.choices[k].azimuth_rad);
  }
}

// A spring at the block end adds its rest length to the chain's.
TEST(WithAttachments, ASpringAddsItsRestLength) {
  const Scenario s = TurnTwo({"tether.spring.enabled=true", "tether.spring.rest_length_m=0.05",
                              "tethers[0].length_m=0.7", "tethers[1].length_m=0.7"});
  const Scenario w = WithAttachments(s, {{Eigen::Vector3d(0.15, 0, 0), 0.0, 0.5}});
  ASSERT_EQ(w.tethers.size(), 1u);
  const double d = (InitialFarAttachment(w, 0) - InitialBlockAttachment(w, 0)).norm();
  EXPECT_NEAR(w.tethers[0].length_m, d * (1.0 + s.plan.slack) + 0.05, 1e-12);
  EXPECT_EQ(w.robots.size(), 1u);   // the second tether's robot is gone with it
}

const char* kWithIdleRobot = R"(name: idle
robots:
  - {name: robot1, x_m: 0.80, heading_rad: 0.0}
  - {name: robot2, x_m: -0.80, heading_rad: 3.141592653589793}
  - {name: idle, x_m: 0.55, y_m: 0.45}
tethers:
  - {name: tether1, length_m: 0.6, block_point_m: [0.15, 0.0, 0.0], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.6, block_point_m: [-0.15, 0.0, 0.0], end: {type: robot, robot: robot2}}
  - {name: anchor, length_m: 0.5, block_point_m: [0.0, 0.15, 0.2], end: {type: fixed, point_m: [0.0, 0.6, 0.3]}}
control: {enabled: true, x_reference: centre, target_yaw_rad: 0.7853981633974483}
plan: {surface_spacing_m: 0.1, azimuths: 8, robot_distance_steps: 1, restarts: 0}
)";

// A robot no planned tether ends at stays, and the planned robots keep clear of it;
// a fixed tether stays.
TEST(PlanAttachments, KeepsOtherRobotsAndTethersAndKeepsClearOfThem) {
  const Scenario s = LoadScenarioText(kWithIdleRobot, Src("scenarios/plan/idle.yaml"));
  const PlanReport r = PlanAttachments(s);
  ASSERT_TRUE(r.found);
  const Scenario& w = r.best.scenario;
  ASSERT_EQ(w.robots.size(), 3u);
  EXPECT_EQ(w.robots[0].name, "idle");
  EXPECT_EQ(w.tethers[0].name, "anchor");
  EXPECT_EQ(w.tethers[0].end.type, TetherEndType::kFixed);
  const double radius = 0.5 * std::hypot(0.14, 0.145);   // the default robot's bounding circle
  for (std::size_t k = 1; k < 3; ++k)
    EXPECT_GE(std::hypot(w.robots[k].x_m - 0.55, w.robots[k].y_m - 0.45), 2 * radius + s.plan.clearance_m - 1e-12)
        << w.robots[k].name;
}

// A robot carrying a winch is kept, and its drum's tether follows it to its
// new index among the robots (the planned robots come after the kept ones).
TEST(WithAttachments, AWinchOnAKeptRobotFollowsItsRobot) {
  const std::string text = R"(name: carrier
robots:
  - {name: robot1, x_m: 0.80, heading_rad: 0.0}
  - {name: carrier, x_m: -0.80, heading_rad: 3.141592653589793}
tethers:
  - {name: tether1, length_m: 0.6, block_point_m: [0.15, 0.0, 0.0], end: {type: robot, robot: robot1}}
  - {name: drum, length_m: 0.6, block_point_m: [-0.15, 0.0, 0.0], end: {type: winch, winch_robot: carrier}}
)";
  const Scenario s = LoadScenarioText(text, Src("scenarios/plan/carrier.yaml"));
  ASSERT_EQ(s.tethers[1].end.robot_index, 1);
  const Scenario w = WithAttachments(s, {{Eigen::Vector3d(0.15, 0, 0), 0.0, 0.5}});
  ASSERT_EQ(w.robots.size(), 2u);
  EXPECT_EQ(w.robots[0].name, "carrier");
  ASSERT_EQ(w.tethers[0].name, "drum");
  EXPECT_EQ(w.tethers[0].end.robot_index, 0);
  EXPECT_EQ(w.tethers[1].end.robot_index, 1);
  EXPECT_EQ(w.robots[1].name, "robot1");
}

// A standing cylinder tipped: its naive set can do it; the plan is then
// feasible and no worse.
TEST(PlanAttachments, NoWorseThanAFeasibleNaiveSet) {
  const Scenario s = LoadScenario(Src("scenarios/shapes/cylinder_tip_velocity.yaml"),
                                  {"plan.surface_spacing_m=0.1", "plan.azimuths=8", "plan.robot_distance_steps=1",
                                   "plan.restarts=0"});
  const PlanReport r = PlanAttachments(s);
  ASSERT_TRUE(r.evenly_spaced.score.feasible()) << r.evenly_spaced.score.weakest << " " << r.evenly_spaced.score.margin_N;
  EXPECT_TRUE(r.best.score.feasible()) << r.best.score.weakest;
  EXPECT_FALSE(Better(r.evenly_spaced.score, r.best.score));
}

// No admissible candidate: nothing is found (the command exits 4).
TEST(PlanAttachments, NoAdmissibleCandidateFindsNothing) {
  const PlanReport r = PlanAttachments(TurnTwo({"plan.min_height_m=10", "plan.surface_spacing_m=0.1"}));
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.candidates, 0);
}

TEST(PlanAttachments, RefusesAGridOfMoreThanTwentyThousandCandidates) {
  try {
    PlanAttachments(TurnTwo({"plan.surface_spacing_m=0.01"}));
    ADD_FAILURE() << "planned";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("plan.surface_spacing_m: gives "), std::string::npos) << e.what();
  }
}

TEST(PlanAttachments, RefusesAScenarioWithNoTask) {
  EXPECT_THROW(PlanAttachments(TurnTwo({"control.enabled=false"})), std::invalid_argument);
  EXPECT_THROW(PlanAttachments(LoadScenarioText("name: none\nrobots: []\ntethers: []\ncontrol: {enabled: true}\n", "none.yaml")),
               std::invalid_argument);
}

}  // namespace
}  // namespace tethersim
