// The grasp map against the thesis's closed forms (ch. 3.1, Examples 1-4),
// term by term at several angles, and the solve's statuses.
#include <gtest/gtest.h>

#include <cmath>

#include "tethersim/math/grasp_map.h"

namespace tethersim {
namespace {

constexpr double kTol = 1e-12;
constexpr double r = 0.15, d = 0.25;
const double kAngles[] = {-1.2, -0.5, -0.1, 0.0, 0.3, 0.7, 1.4};

void ExpectMatrixNear(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j) EXPECT_NEAR(a(i, j), b(i, j), kTol) << "term (" << i << ", " << j << ")";
}

TEST(GraspMap, Example1TwoSuspendingTethers) {
  for (double t1 : kAngles) {
    for (double t2 : kAngles) {
      const Eigen::MatrixXd G = GraspMap({{{-r, 0}, t1, ContactModel::kTether}, {{r, 0}, t2, ContactModel::kTether}});
      Eigen::MatrixXd expect(3, 2);
      expect << std::sin(t1), std::sin(t2), -std::cos(t1), -std::cos(t2), r * std::cos(t1), -r * std::cos(t2);
      ExpectMatrixNear(G, expect);
    }
  }
}

TEST(GraspMap, Example2OneHorizontalTether) {
  // R = [[0 -1], [1 0]] (theta = 90 degrees), p = (r, 0).
  const Eigen::MatrixXd G = GraspMap({{{r, 0}, M_PI / 2, ContactModel::kTether}});
  ExpectMatrixNear(G, (Eigen::MatrixXd(3, 1) << 1, 0, 0).finished());
  // -F = G t: the tether resists friction M g mu exactly when t1 = M g mu.
  const ContactForces f = SolveContactForces(G, Eigen::Vector3d(0.1 * 9.81 * 0.5, 0, 0), 1e6, {0});
  EXPECT_NEAR(f.f(0), 0.1 * 9.81 * 0.5, kTol);
}

TEST(GraspMap, Example3TwoTethersAndAFrictionalPivot) {
  for (double t1 : kAngles) {
    for (double t3 : kAngles) {
      const double t2 = 0.5 * t1 - 0.2;
      const Eigen::MatrixXd G = GraspMap({{{-r, d}, t1, ContactModel::kTether},
                                          {{r, -d}, t2, ContactModel::kTether},
                                          {{-r, -d}, t3, ContactModel::kFrictional}});
      Eigen::MatrixXd expect(3, 4);
      expect << std::sin(t1), std::sin(t2), std::cos(t3), -std::sin(t3),  //
          -std::cos(t1), -std::cos(t2), std::sin(t3), std::cos(t3),        //
          -d * std::sin(t1) + r * std::cos(t1), d * std::sin(t2) - r * std::cos(t2),
          -r * std::sin(t3) + d * std::cos(t3), -r * std::cos(t3) - d * std::sin(t3);
      ExpectMatrixNear(G, expect);
    }
  }
}

TEST(GraspMap, Example4TwoTethersAndAFrictionlessPivot) {
  for (double t1 : kAngles) {
    for (double t3 : kAngles) {
      const double t2 = -0.3 * t1 + 0.1;
      const Eigen::MatrixXd G = GraspMap({{{-r, d}, t1, ContactModel::kTether},
                                          {{r, -d}, t2, ContactModel::kTether},
                                          {{-r, -d}, t3, ContactModel::kFrictionless}});
      Eigen::Matrix3d expect;
      expect << std::sin(t1), std::sin(t2), -std::sin(t3),  //
          -std::cos(t1), -std::cos(t2), std::cos(t3),        //
          -d * std::sin(t1) + r * std::cos(t1), d * std::sin(t2) - r * std::cos(t2),
          -d * std::sin(t3) - r * std::cos(t3);
      ExpectMatrixNear(G, expect);
    }
  }
}

TEST(GraspMap, Example4SolveReproducesTheWrench) {
  // Tether 1 pulls up-left from the top left, tether 2 right from the bottom right.
  const double t1 = TetherContactAngle(Eigen::Vector2d(-0.8, -0.6));
  const double t2 = TetherContactAngle(Eigen::Vector2d(1.0, 0.0));
  EXPECT_NEAR(t2, M_PI / 2, kTol);
  const Eigen::MatrixXd G = GraspMap({{{-r, d}, t1, ContactModel::kTether},
                                      {{r, -d}, t2, ContactModel::kTether},
                                      {{-r, -d}, 0.0, ContactModel::kFrictionless}});
  const Eigen::Vector3d W(0.01, 0.0, 0.05);
  const ContactForces f = SolveContactForces(G, W, 1e6, {0, 1});
  EXPECT_EQ(f.status, ForceStatus::kOk);
  EXPECT_LT((G * f.f - W).norm(), 1e-12);
  EXPECT_GT(f.condition, 1.0);
  EXPECT_TRUE(f.f.allFinite());
}

TEST(GraspMap, SingularAndInfeasibleAreReportedNeverNaN) {
  // Both tethers along the same line through the pivot: rank-deficient.
  const Eigen::MatrixXd G = GraspMap({{{0, 0.1}, 0.0, ContactModel::kTether},
                                      {{0, 0.2}, 0.0, ContactModel::kTether},
                                      {{0, 0}, 0.0, ContactModel::kFrictionless}});
  const ContactForces s = SolveContactForces(G, Eigen::Vector3d(1, 0, 0), 1e6, {0, 1});
  EXPECT_EQ(s.status, ForceStatus::kSingular);
  EXPECT_TRUE(s.f.allFinite());
  EXPECT_GT(s.condition, 1e6);
  // A wrench that needs a tether to push.
  const Eigen::MatrixXd G2 = GraspMap({{{-r, d}, TetherContactAngle({-1, 0}), ContactModel::kTether},
                                       {{r, -d}, TetherContactAngle({1, 0}), ContactModel::kTether},
                                       {{-r, -d}, 0.0, ContactModel::kFrictionless}});
  const ContactForces inf = SolveContactForces(G2, Eigen::Vector3d(0, 0, -1.0), 1e6, {0, 1});
  EXPECT_EQ(inf.status, ForceStatus::kInfeasible);
  // Non-finite input.
  const ContactForces nan = SolveContactForces(G2, Eigen::Vector3d(NAN, 0, 0), 1e6, {0, 1});
  EXPECT_EQ(nan.status, ForceStatus::kSingular);
  EXPECT_TRUE(nan.f.allFinite());
}

}  // namespace
}  // namespace tethersim
