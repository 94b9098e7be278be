// scene.json: the target pose the replay draws as a ghost, and the geometry it carries.
#include "tethersim/app/scene_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim {
namespace {

TEST(SceneJson, TargetPoseTiltsOnThePivotEdgeAndMovesItsReferencePoint) {
  const Scenario s = LoadScenario("");   // -0.5 rad, 0.3 m, reference: the pivot edge
  const Eigen::Isometry3d X0 = InitialBlockPose(s), X = TargetBlockPose(s);
  const Eigen::Vector3d h = 0.5 * s.block.size_m;
  const Eigen::Vector3d pivot0 = X0 * Eigen::Vector3d(-h.x(), 0, -h.z());
  const Eigen::Vector3d pivot = X * Eigen::Vector3d(-h.x(), 0, -h.z());
  EXPECT_NEAR(pivot.x(), pivot0.x() + 0.3, 1e-12);
  EXPECT_NEAR(pivot.z(), 0.0, 1e-12);   // resting on the ground
  const Eigen::AngleAxisd aa(X.linear());
  EXPECT_NEAR(aa.angle(), 0.5, 1e-12);
  EXPECT_NEAR(aa.axis().dot(Eigen::Vector3d::UnitY()), -1.0, 1e-12);   // -0.5 rad about +y
  // With the centre as the reference, the centre moves by target_dx_m.
  const Scenario c = LoadScenario("", {"control.x_reference=centre"});
  EXPECT_NEAR(TargetBlockPose(c).translation().x(), InitialBlockPose(c).translation().x() + 0.3, 1e-12);
}

TEST(SceneJson, CarriesWhatTheReplayDraws) {
  const Scenario s = LoadScenario("", {"tether.links=7"});
  const nlohmann::json j = nlohmann::json::parse(SceneJson(s));
  EXPECT_EQ(j["scenario"], "thesis_default");
  EXPECT_EQ(j["block"]["size_m"][2], 0.5);
  ASSERT_EQ(j["robots"].size(), 2u);
  EXPECT_EQ(j["robots"][1]["name"], "robot2");
  ASSERT_EQ(j["tethers"].size(), 2u);
  EXPECT_EQ(j["tethers"][0]["links"], 7);
  EXPECT_EQ(j["tethers"][0]["end"]["type"], "robot");
  EXPECT_EQ(j["tethers"][0]["end"]["robot_index"], 0);
  EXPECT_EQ(j["robot"]["hitch_m"][0], -0.10);
  EXPECT_EQ(j["control"]["target"]["q_wxyz"].size(), 4u);
  EXPECT_TRUE(nlohmann::json::parse(SceneJson(LoadScenario("", {"control.enabled=false"})))["control"].is_null());
}

}  // namespace
}  // namespace tethersim
