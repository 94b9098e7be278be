// Bad input gets one clear line naming file, line, column and key.
#include <gtest/gtest.h>

#include <fstream>

#include "tethersim/scenario/embedded_config.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/object_geometry.h"
#include "tethersim/scenario/scenario_loader.h"
#include "tethersim/scenario/schema.h"

namespace tethersim {
namespace {

// The error message for text (or "" if it loads).
std::string ErrorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    LoadScenarioText(text, "test.yaml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kTwoRobots = R"(
robots:
  - {name: a, x_m: -0.75, heading_rad: 3.14159}
  - {name: b, x_m: 0.8}
tethers:
  - {name: t1, length_m: 0.7419, block_point_m: [-0.15, 0, 0.25], end: {type: robot, robot: a}}
  - {name: t2, length_m: 0.5527, block_point_m: [0.15, 0, -0.25], end: {type: robot, robot: b}}
)";

TEST(ScenarioLoader, EmbeddedDefaultIsTheHeadlineExperiment) {
  const Scenario s = LoadScenario("");
  EXPECT_TRUE(s.control.enabled);
  EXPECT_DOUBLE_EQ(s.control.target_angle_rad, -0.5);
  EXPECT_DOUBLE_EQ(s.control.target_dx_m, 0.3);
  EXPECT_DOUBLE_EQ(s.control.stop_after_settled_s, 5.0);
  // The paper scenario it stands for, but for stopping once held.
  const Scenario paper =
      LoadScenario(std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/paper/rotate_translate_05_velocity.yaml");
  EXPECT_DOUBLE_EQ(paper.control.stop_after_settled_s, 0.0);
  EXPECT_EQ(s.solver.iterations, paper.solver.iterations);
  EXPECT_DOUBLE_EQ(s.control.x_integral_N_m_s, paper.control.x_integral_N_m_s);
  EXPECT_DOUBLE_EQ(s.duration_s, paper.duration_s);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(s.robots[i].tracker.type, paper.robots[i].tracker.type);
    EXPECT_DOUBLE_EQ(s.robots[i].tracker.step_gain_m_N, paper.robots[i].tracker.step_gain_m_N);
    EXPECT_DOUBLE_EQ(s.robots[i].heading_rad, paper.robots[i].heading_rad);
  }
  ASSERT_EQ(s.robots.size(), 2u);
  ASSERT_EQ(s.tethers.size(), 2u);
  EXPECT_DOUBLE_EQ(s.robots[0].x_m, -0.75);
  EXPECT_DOUBLE_EQ(s.robots[1].x_m, 0.80);
  EXPECT_DOUBLE_EQ(s.tethers[0].length_m, 0.7419);
  EXPECT_DOUBLE_EQ(s.tethers[1].length_m, 0.5527);
  EXPECT_DOUBLE_EQ(s.block.mass_kg, 0.1);
  EXPECT_DOUBLE_EQ(s.robot.total_mass_kg(), 0.16);
  EXPECT_EQ(s.tether.links, 20);
}

TEST(ScenarioLoader, ScenarioOverridesDefaultsAndSetOverridesBoth) {
  const Scenario s = LoadScenarioText(kTwoRobots + "block: {mass_kg: 0.2}\n", "x.yaml", {"block.mass_kg=0.3", "tether.links=12"});
  EXPECT_DOUBLE_EQ(s.block.mass_kg, 0.3);
  EXPECT_EQ(s.tether.links, 12);
  EXPECT_DOUBLE_EQ(s.block.ground_mu, 0.5);  // untouched default
  const Scenario t = LoadScenarioText(kTwoRobots, "x.yaml", {"tethers[1].length_m=0.6", "robots.0.x_m=-0.8"});
  EXPECT_DOUBLE_EQ(t.tethers[1].length_m, 0.6);
  EXPECT_DOUBLE_EQ(t.robots[0].x_m, -0.8);
}

TEST(ScenarioLoader, UnknownKeyNamesFileLineColumnAndKey) {
  EXPECT_EQ(ErrorOf(kTwoRobots + "block:\n  mass_kgg: 0.2\n"), "test.yaml:9:3: block.mass_kgg: unknown key");
  EXPECT_EQ(ErrorOf("solvr: {}\n"), "test.yaml:1:1: solvr: unknown key");
  EXPECT_EQ(ErrorOf(kTwoRobots, {"tether.linkz=3"}), "--set tether.linkz=3: tether.linkz: unknown key");
}

TEST(ScenarioLoader, WrongTypes) {
  EXPECT_EQ(ErrorOf(kTwoRobots + "tether: {links: many}\n"),
            "test.yaml:8:17: tether.links: must be a number (got 'many')");
  EXPECT_EQ(ErrorOf(kTwoRobots + "tether: {links: 2.5}\n"),
            "test.yaml:8:17: tether.links: must be a whole number (got 2.5)");
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {size_m: [1, 2]}\n"),
            "test.yaml:8:17: block.size_m: must be a list of 3 numbers [x, y, z] (got [1, 2])");
  EXPECT_EQ(ErrorOf(kTwoRobots + "ground: {enabled: maybe}\n"),
            "test.yaml:8:19: ground.enabled: must be true or false (got maybe)");
  EXPECT_EQ(ErrorOf(kTwoRobots + "solver: {type: magic}\n"),
            "test.yaml:8:16: solver.type: must be one of sequential_impulse, nncg, dantzig, lemke, pgs (got 'magic')");
  EXPECT_EQ(ErrorOf("block: 3\n"), "test.yaml:1:8: block: must be a section (a map of keys)");
}

TEST(ScenarioLoader, OutOfRangeValues) {
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {mass_kg: -1}\n"), "test.yaml:8:18: block.mass_kg: must be > 0 (got -1)");
  EXPECT_EQ(ErrorOf(kTwoRobots + "tether: {links: 0}\n"), "test.yaml:8:17: tether.links: must be >= 1 (got 0)");
  EXPECT_EQ(ErrorOf(kTwoRobots + "solver: {time_step_s: 0}\n"),
            "test.yaml:8:23: solver.time_step_s: must be >= 1e-06 (got 0)");
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {mass_kg: .nan}\n"),
            "test.yaml:8:18: block.mass_kg: must be a finite number (got '.nan')");
  EXPECT_EQ(ErrorOf(kTwoRobots, {"block.mass_kg=nan"}), "--set block.mass_kg=nan: block.mass_kg: must be a number (got 'nan')");
  EXPECT_EQ(ErrorOf(kTwoRobots, {"solver.time_step_s=-0.001"}),
            "--set solver.time_step_s=-0.001: solver.time_step_s: must be >= 1e-06 (got -0.001)");
}

TEST(ScenarioLoader, TetherToMissingRobot) {
  std::string text = kTwoRobots;
  text.replace(text.find("robot: b"), 8, "robot: c");
  EXPECT_EQ(ErrorOf(text), "test.yaml:7:93: tethers[1].end.robot: no robot named 'c' (robots: a, b)");
}

TEST(ScenarioLoader, GeometryThatCannotBeBuilt) {
  EXPECT_EQ(ErrorOf(kTwoRobots, {"tethers.1.length_m=0.3"}),
            "--set tethers.1.length_m=0.3: tethers[1].length_m: is 0.3 m, but its ends start 0.5505678886 m apart "
            "(placed by block.*, its block_point_m and its end)");
  EXPECT_EQ(ErrorOf(kTwoRobots, {"tethers.0.block_point_m=[0,0,1]"}),
            "--set tethers.0.block_point_m=[0,0,1]: tethers[0].block_point_m: lies outside the block (half size 0.15, 0.15, 0.25 m)");
  EXPECT_EQ(ErrorOf(kTwoRobots, {"tethers.5.length_m=1"}),
            "--set tethers.5.length_m=1: tethers[5].length_m: index 5 is out of range (the list has 2 items)");
}

TEST(ScenarioLoader, InitialTiltMustRestOnThePivotEdge) {
  // The start pose puts the pivot edge on the ground; a tilt the other way would sink the other edge.
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {angle_rad: 0.2}\ncontrol: {enabled: true, target_angle_rad: -0.5}\n"),
            "test.yaml:8:20: block.angle_rad: rests the block on the other bottom edge than the one the control target tilts about");
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {angle_rad: -0.2}\ncontrol: {enabled: true, target_angle_rad: -0.5, tilt_axis: y}\n"),
            "test.yaml:8:20: block.angle_rad: tilts about the body y axis, but control.tilt_axis is y; start upright or use tilt_axis x");
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {angle_rad: -0.2}\ncontrol: {enabled: true, target_angle_rad: -0.5}\n",
                    {"tethers.1.length_m=0.6"}),
            "");
}

TEST(ScenarioLoader, AStartTiltAboutAYEdgeRestsOnThatEdge) {
  const std::string tilt_y = kTwoRobots + "block: {angle_y_rad: -0.3}\ncontrol: {enabled: true, target_angle_rad: -0.5, tilt_axis: y}\n";
  const std::vector<std::string> long_tethers = {"tethers.0.length_m=1.2", "tethers.1.length_m=1.2"};
  EXPECT_EQ(ErrorOf(tilt_y, long_tethers), "");
  // Its -y bottom edge on the ground, the block turned about the body -x axis (the top toward -y).
  const Scenario s = LoadScenarioText(tilt_y, "test.yaml", long_tethers);
  const Eigen::Isometry3d X = InitialBlockPose(s);
  double lowest = 1e9, highest_y_of_lowest = -1e9;
  for (const Eigen::Vector3d& v : ObjectVertices_B(s.block)) lowest = std::min(lowest, (X * v).z());
  for (const Eigen::Vector3d& v : ObjectVertices_B(s.block))
    if ((X * v).z() < lowest + 1e-12) highest_y_of_lowest = std::max(highest_y_of_lowest, v.y());
  EXPECT_NEAR(lowest, 0.0, 1e-12);
  EXPECT_NEAR(highest_y_of_lowest, -0.15, 1e-12);   // both lowest vertices on the body's -y edge
  EXPECT_LT((X * Eigen::Vector3d(0, 0, 0.25)).y(), -0.05);   // the top toward -y
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {angle_y_rad: -0.3}\ncontrol: {enabled: true, target_angle_rad: -0.5}\n", long_tethers),
            "test.yaml:8:22: block.angle_y_rad: tilts about the body -x axis onto a y bottom edge, but control.tilt_axis is "
            "x; start upright or set control.tilt_axis y");
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {angle_y_rad: 0.3}\ncontrol: {enabled: true, target_angle_rad: -0.5, tilt_axis: y}\n",
                    long_tethers),
            "test.yaml:8:22: block.angle_y_rad: rests the block on the other bottom edge than the one the control target tilts about");
}

TEST(ScenarioLoader, DuplicatesAndMissingRequiredKeys) {
  EXPECT_EQ(ErrorOf(kTwoRobots + "block: {mass_kg: 1, mass_kg: 2}\n"), "test.yaml:8:21: block.mass_kg: duplicate key");
  EXPECT_EQ(ErrorOf("robots:\n  - {x_m: 1}\n"), "test.yaml:2:5: robots[0].name: is required");
  EXPECT_EQ(ErrorOf("robots:\n  - {name: a, x_m: 1}\n  - {name: a, x_m: 2}\n"),
            "test.yaml:3:12: robots[1].name: duplicate robot name 'a'");
}

TEST(ScenarioLoader, InvalidYamlAndMissingFile) {
  EXPECT_EQ(ErrorOf("block: {mass_kg: [1\n"), "test.yaml:2:1: invalid YAML: end of sequence flow not found");
  try {
    LoadScenario("/nonexistent/x.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.yaml: cannot open: No such file or directory");
  }
}

TEST(ScenarioLoader, EveryShippedScenarioLoads) {
  for (const char* f : {"scenarios/default.yaml", "scenarios/passive.yaml", "scenarios/statics/suspended_symmetric.yaml",
                        "scenarios/statics/suspended_asymmetric.yaml", "scenarios/statics/hanging.yaml",
                        "scenarios/statics/friction_onset.yaml"}) {
    EXPECT_NO_THROW(LoadScenario(std::string(TETHERSIM_SOURCE_DIR) + "/" + f)) << f;
  }
}

TEST(Schema, DocumentedTableMatchesTheSchema) {
  std::ifstream in(std::string(TETHERSIM_SOURCE_DIR) + "/docs/scenario-schema.md");
  ASSERT_TRUE(in) << "docs/scenario-schema.md is missing";
  std::stringstream buf;
  buf << in.rdbuf();
  EXPECT_NE(buf.str().find(SchemaMarkdown()), std::string::npos)
      << "docs/scenario-schema.md is out of date: regenerate the table with `tethersim schema`";
}

}  // namespace
}  // namespace tethersim

namespace tethersim {
namespace {
TEST(ScenarioLoader, RobotTrackersFallBackToTheScenariosControlTracker) {
  const Scenario s = LoadScenarioText(kTwoRobots + "control: {tracker: {kp_N_m_N: 0.5}}\n", "x.yaml",
                                      {"control.tracker.tension_tolerance_N=0.01", "robots.1.tracker.kp_N_m_N=0.7"});
  EXPECT_DOUBLE_EQ(s.robots[0].tracker.kp_N_m_N, 0.5);
  EXPECT_DOUBLE_EQ(s.robots[1].tracker.kp_N_m_N, 0.7);
  EXPECT_DOUBLE_EQ(s.robots[0].tracker.tension_tolerance_N, 0.01);
  EXPECT_DOUBLE_EQ(s.robots[1].tracker.tension_tolerance_N, 0.01);
}
}  // namespace
}  // namespace tethersim
