// The spatial grasp map: its x-z slice is the planar map of the thesis's
// Examples term by term, a few spatial columns derived by hand, the
// linearised friction cone's generators, and the support classification.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "tethersim/math/grasp_map.h"
#include "tethersim/math/spatial_grasp_map.h"
#include "tethersim/math/support_set.h"

namespace tethersim {
namespace {

constexpr double kTol = 1e-12;
constexpr double r = 0.15, d = 0.25;
const double kAngles[] = {-1.2, -0.5, -0.1, 0.0, 0.3, 0.7, 1.4};

// A planar contact as a spatial one: the plane's (x, y) is world (x, z).
SpatialContact Lift(const PlanarContact& c) {
  SpatialContact s;
  s.p_OC = Eigen::Vector3d(c.p_m.x(), 0.0, c.p_m.y());
  const double cs = std::cos(c.theta_rad), sn = std::sin(c.theta_rad);
  const Eigen::Vector2d ex(cs, sn), ey(-sn, cs);  // the planar contact frame's axes
  const auto lift = [](const Eigen::Vector2d& v) { return Eigen::Vector3d(v.x(), 0.0, v.y()); };
  switch (c.model) {
    case ContactModel::kTether: s.model = SpatialContactModel::kTether; s.n_O = lift(-ey); break;
    case ContactModel::kFrictionless: s.model = SpatialContactModel::kFrictionless; s.n_O = lift(ey); break;
    case ContactModel::kFrictional: s.model = SpatialContactModel::kFrictional; s.n_O = lift(ey); s.t_O = lift(ex); break;
    case ContactModel::kSliding:
      s.model = SpatialContactModel::kSliding; s.n_O = lift(ey); s.t_O = lift(ex); s.mu = c.mu; break;
  }
  return s;
}

// The planar rows of a spatial map: (f_x, f_z, -tau_y); the frictional
// contact's y column (out of the plane) dropped.
Eigen::MatrixXd PlanarSlice(const std::vector<PlanarContact>& contacts) {
  std::vector<SpatialContact> s;
  for (const PlanarContact& c : contacts) s.push_back(Lift(c));
  const Eigen::MatrixXd G = SpatialGraspMap(s);
  std::vector<int> keep;
  int at = 0;
  for (const PlanarContact& c : contacts) {
    if (c.model == ContactModel::kFrictional) {
      keep.insert(keep.end(), {at, at + 2});
      at += 3;
    } else {
      keep.push_back(at++);
    }
  }
  Eigen::MatrixXd P(3, static_cast<int>(keep.size()));
  for (std::size_t k = 0; k < keep.size(); ++k) {
    const int j = keep[k];
    P(0, static_cast<int>(k)) = G(0, j);
    P(1, static_cast<int>(k)) = G(2, j);
    P(2, static_cast<int>(k)) = -G(4, j);
    // Nothing leaves the plane.
    EXPECT_NEAR(G(1, j), 0.0, kTol);
    EXPECT_NEAR(G(3, j), 0.0, kTol);
    EXPECT_NEAR(G(5, j), 0.0, kTol);
  }
  return P;
}

void ExpectSame(const std::vector<PlanarContact>& contacts) {
  const Eigen::MatrixXd planar = GraspMap(contacts);
  const Eigen::MatrixXd slice = PlanarSlice(contacts);
  ASSERT_EQ(planar.cols(), slice.cols());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < planar.cols(); ++j) EXPECT_NEAR(slice(i, j), planar(i, j), kTol) << "term (" << i << ", " << j << ")";
}

TEST(SpatialGraspMap, ReducesToExample1) {
  for (double t1 : kAngles)
    for (double t2 : kAngles) ExpectSame({{{-r, 0}, t1, ContactModel::kTether}, {{r, 0}, t2, ContactModel::kTether}});
}

TEST(SpatialGraspMap, ReducesToExample2) { ExpectSame({{{r, 0}, M_PI / 2, ContactModel::kTether}}); }

TEST(SpatialGraspMap, ReducesToExample3) {
  for (double t1 : kAngles)
    for (double t3 : kAngles)
      ExpectSame({{{-r, d}, t1, ContactModel::kTether},
                  {{r, -d}, 0.5 * t1 - 0.2, ContactModel::kTether},
                  {{-r, -d}, t3, ContactModel::kFrictional}});
}

TEST(SpatialGraspMap, ReducesToExample4AndTheSlidingPivot) {
  for (double t1 : kAngles)
    for (double t3 : kAngles) {
      ExpectSame({{{-r, d}, t1, ContactModel::kTether},
                  {{r, -d}, -0.3 * t1 + 0.1, ContactModel::kTether},
                  {{-r, -d}, t3, ContactModel::kFrictionless}});
      ExpectSame({{{-r, -d}, t3, ContactModel::kSliding, 0.4}, {{-r, d}, t1, ContactModel::kTether}});
    }
}

TEST(SpatialGraspMap, TetherColumnIsForceAndMomentByHand) {
  // A tether at (0.15, 0.15, 0.25) pulling along +y: (0, 1, 0, p x e_y) = (0, 1, 0, -0.25, 0, 0.15).
  SpatialContact c;
  c.p_OC = Eigen::Vector3d(0.15, 0.15, 0.25);
  c.n_O = Eigen::Vector3d::UnitY();
  const Eigen::MatrixXd G = SpatialGraspMap({c});
  Wrench expect;
  expect << 0, 1, 0, -0.25, 0, 0.15;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(G(i, 0), expect(i), kTol);
  // Pulling down and out at 45 degrees in y-z from (0, -0.15, 0.25): u = (0, -1, -1)/sqrt 2.
  c.p_OC = Eigen::Vector3d(0.0, -0.15, 0.25);
  c.n_O = Eigen::Vector3d(0, -1, -1).normalized();
  const double s = std::sqrt(0.5);
  // p x u = (py uz - pz uy, pz ux - px uz, px uy - py ux) = (0.15 s + 0.25 s, 0, 0).
  expect << 0, -s, -s, 0.4 * s, 0, 0;
  const Eigen::MatrixXd G2 = SpatialGraspMap({c});
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(G2(i, 0), expect(i), kTol);
}

TEST(SpatialGraspMap, WrenchTransformIsAnAdjointTranspose) {
  // Composition: Ad^T(g_AB) Ad^T(g_BC) = Ad^T(g_AC), and the shift of a force.
  const Eigen::Matrix3d R1 = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d R2 = Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0, 1, -1).normalized()).toRotationMatrix();
  const Eigen::Vector3d p1(0.1, -0.2, 0.3), p2(-0.4, 0.05, 0.2);
  const Matrix6d lhs = WrenchTransform(R1, p1) * WrenchTransform(R2, p2);
  const Matrix6d rhs = WrenchTransform(R1 * R2, p1 + R1 * p2);
  EXPECT_LT((lhs - rhs).cwiseAbs().maxCoeff(), kTol);
  const Eigen::Vector3d f(0.3, -0.7, 1.1), p(0.2, 0.1, -0.3);
  const Wrench at_origin = ForceAt(f, p);
  const Wrench about_q = ShiftWrench(at_origin, -p);   // about p itself: no moment
  EXPECT_LT(about_q.tail<3>().norm(), kTol);
  EXPECT_LT((WrenchTransform(Eigen::Matrix3d::Identity(), p) * (Wrench() << f, 0, 0, 0).finished() - at_origin).norm(), kTol);
}

TEST(SpatialGraspMap, ConeGeneratorsLieOnTheCone) {
  SpatialContact c;
  c.model = SpatialContactModel::kFrictionCone;
  c.p_OC = Eigen::Vector3d(-0.15, 0.15, -0.25);
  c.n_O = Eigen::Vector3d(0.1, 0.2, 1.0).normalized();
  c.mu = 0.6;
  for (int facets : {3, 4, 8, 16}) {
    c.facets = facets;
    const Eigen::MatrixXd G = SpatialGraspMap({c});
    ASSERT_EQ(G.cols(), facets);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int k = 0; k < facets; ++k) {
      const Eigen::Vector3d f = G.col(k).head<3>();
      const double fn = f.dot(c.n_O), ft = (f - fn * c.n_O).norm();
      EXPECT_NEAR(fn, 1.0, kTol);
      EXPECT_NEAR(ft, c.mu, kTol);
      EXPECT_LT((G.col(k).tail<3>() - c.p_OC.cross(f)).norm(), kTol);
      sum += f;
    }
    EXPECT_LT((sum / facets - c.n_O).norm(), 1e-12);   // symmetric about the normal
  }
}

TEST(SupportSet, ClassifiesVertexEdgeAndFace) {
  const double m = 1e-3;
  EXPECT_EQ(ClassifySupport({}, m).type, SupportType::kNone);
  const SupportSet v = ClassifySupport({{0.1, 0.2, 0}, {0.1002, 0.2, 0}}, m);
  EXPECT_EQ(v.type, SupportType::kVertex);
  const SupportSet e = ClassifySupport({{-0.15, 0.15, 0}, {-0.15, -0.15, 0}, {-0.1503, 0.0, 0}}, m);
  ASSERT_EQ(e.type, SupportType::kEdge);
  EXPECT_NEAR(e.centroid_W.y(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(e.axis_W.y()), 1.0, 1e-12);
  EXPECT_NEAR(e.p_W[0].y(), -0.15, 1e-12);   // the ends ordered: lower y first at equal x
  const SupportSet f = ClassifySupport({{-0.15, 0.15, 0}, {0.15, 0.15, 0}, {0.15, -0.15, 0}, {-0.15, -0.15, 0}}, m);
  ASSERT_EQ(f.type, SupportType::kFace);
  EXPECT_EQ(f.p_W.size(), 4u);
  EXPECT_LT(f.centroid_W.norm(), 1e-12);
}

}  // namespace
}  // namespace tethersim
